#pragma once
// The linear marker rows of the Gauss-Newton system (paper Eq. 12, Appendix F): for a material
// point k, A_k = [w1 I3  w2 I3  w3 I3  w4 I3] S_k (3 x 3n), with S_k selecting its tet's
// vertices, so A_k x = material_point_position(point, tets, x) (core/geometry/material_point.h).
// Z = [sqrt(c_k) A_k] J stacks these rows, scaled by sqrt(c_k), over all markers.
#include "core/geometry/material_point.h"
#include "core/types/mesh.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

namespace pf {

// rows.middleRows(first_row, 3) += scale * A_k for a dense rows x 3n matrix. Throws
// std::invalid_argument when the tet or the rows are out of range.
void add_marker_rows(const MaterialPoint& point, const Tetrahedra& tets, double scale,
                     Eigen::Index first_row, Eigen::Ref<Eigen::MatrixXd> rows);

// The same 12 entries (row first_row + i, column 3 v + i, value scale * w_a) as triplets, for
// a sparse matrix or a sparse right-hand side.
void append_marker_row_triplets(const MaterialPoint& point, const Tetrahedra& tets, double scale,
                                int first_row, std::vector<Eigen::Triplet<double>>& triplets);

}  // namespace pf
