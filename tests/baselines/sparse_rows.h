#pragma once
// Marker rows as matrices: B with the barycentric weights of each row's surface point (rows x
// vertices) and the targets (rows x 3), so that B x - Z are the markers' residuals.
#include "tests/baselines/surface_markers.h"

#include <Eigen/SparseCore>

namespace pf::baselines {

Eigen::SparseMatrix<double> barycentric_rows(const MarkerRows& rows, const Triangles& triangles,
                                             Eigen::Index vertex_count);
Eigen::MatrixXd target_matrix(const MarkerRows& rows);

}  // namespace pf::baselines
