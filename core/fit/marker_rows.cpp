#include "core/fit/marker_rows.h"

#include <stdexcept>
#include <string>

namespace pf {

namespace {

void check_tet(const MaterialPoint& point, const Tetrahedra& tets) {
  if (point.tet < 0 || point.tet >= tets.rows()) {
    throw std::invalid_argument("marker row: tet " + std::to_string(point.tet) +
                                " is not in the mesh of " + std::to_string(tets.rows()) + " tets");
  }
}

}  // namespace

void append_marker_row_triplets(const MaterialPoint& point, const Tetrahedra& tets, double scale,
                                int first_row, std::vector<Eigen::Triplet<double>>& triplets) {
  check_tet(point, tets);
  for (int a = 0; a < 4; ++a)
    for (int i = 0; i < 3; ++i)
      triplets.emplace_back(first_row + i, 3 * tets(point.tet, a) + i, scale * point.weights[a]);
}

void add_marker_rows(const MaterialPoint& point, const Tetrahedra& tets, double scale,
                     Eigen::Index first_row, Eigen::Ref<Eigen::MatrixXd> rows) {
  check_tet(point, tets);
  if (first_row < 0 || first_row + 3 > rows.rows())
    throw std::invalid_argument("marker row: rows " + std::to_string(first_row) +
                                "..+2 are outside the matrix");
  for (int a = 0; a < 4; ++a) {
    const Eigen::Index column = 3 * static_cast<Eigen::Index>(tets(point.tet, a));
    if (column + 3 > rows.cols())
      throw std::invalid_argument("marker row: vertex " + std::to_string(tets(point.tet, a)) +
                                  " is outside the matrix");
    for (int i = 0; i < 3; ++i) rows(first_row + i, column + i) += scale * point.weights[a];
  }
}

}  // namespace pf
