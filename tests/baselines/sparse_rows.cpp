#include "tests/baselines/sparse_rows.h"

#include <vector>

namespace pf::baselines {

Eigen::SparseMatrix<double> barycentric_rows(const MarkerRows& rows, const Triangles& triangles,
                                             Eigen::Index vertex_count) {
  std::vector<Eigen::Triplet<double>> entries;
  for (std::size_t k = 0; k < rows.points.size(); ++k) {
    for (int c = 0; c < 3; ++c) {
      entries.emplace_back(static_cast<int>(k), triangles(rows.points[k].face, c),
                           rows.points[k].barycentric[c]);
    }
  }
  Eigen::SparseMatrix<double> b(static_cast<Eigen::Index>(rows.points.size()), vertex_count);
  b.setFromTriplets(entries.begin(), entries.end());
  return b;
}

Eigen::MatrixXd target_matrix(const MarkerRows& rows) {
  Eigen::MatrixXd z(static_cast<Eigen::Index>(rows.targets.size()), 3);
  for (std::size_t k = 0; k < rows.targets.size(); ++k)
    z.row(static_cast<Eigen::Index>(k)) = rows.targets[k].transpose();
  return z;
}

}  // namespace pf::baselines
