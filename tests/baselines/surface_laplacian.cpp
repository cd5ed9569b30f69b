#include "tests/baselines/surface_laplacian.h"

#include <Eigen/Geometry>

#include <vector>

namespace pf::baselines {

Eigen::SparseMatrix<double> cotangent_laplacian(const Vertices& vertices,
                                                const Triangles& triangles) {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(triangles.rows()) * 12);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    for (int corner = 0; corner < 3; ++corner) {
      // The angle at `corner` is opposite the edge (i, j).
      const int o = triangles(t, corner);
      const int i = triangles(t, (corner + 1) % 3), j = triangles(t, (corner + 2) % 3);
      const Eigen::Vector3d u = (vertices.row(i) - vertices.row(o)).transpose();
      const Eigen::Vector3d v = (vertices.row(j) - vertices.row(o)).transpose();
      const double half_cot = 0.5 * u.dot(v) / u.cross(v).norm();
      entries.emplace_back(i, j, -half_cot);
      entries.emplace_back(j, i, -half_cot);
      entries.emplace_back(i, i, half_cot);
      entries.emplace_back(j, j, half_cot);
    }
  }
  Eigen::SparseMatrix<double> laplacian(vertices.rows(), vertices.rows());
  laplacian.setFromTriplets(entries.begin(), entries.end());
  return laplacian;
}

Eigen::VectorXd vertex_areas(const Vertices& vertices, const Triangles& triangles) {
  Eigen::VectorXd areas = Eigen::VectorXd::Zero(vertices.rows());
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    const Eigen::Vector3d a = vertices.row(triangles(t, 0)).transpose();
    const Eigen::Vector3d b = vertices.row(triangles(t, 1)).transpose();
    const Eigen::Vector3d c = vertices.row(triangles(t, 2)).transpose();
    const double third = (b - a).cross(c - a).norm() / 6.0;
    for (int corner = 0; corner < 3; ++corner) areas[triangles(t, corner)] += third;
  }
  return areas;
}

}  // namespace pf::baselines
