#pragma once
// A structured tet mesh of an axis-aligned box: a grid of cells, each split into 6 tets along
// its main diagonal (Kuhn / Freudenthal split, conforming across cells), every tet positively
// oriented, with the boundary triangles facing outwards. For tests and benchmarks that need a
// tet mesh without TetGen.
#include "core/types/mesh.h"

#include <Eigen/Core>

namespace pf {

// Throws std::invalid_argument unless every cell count is >= 1 and upper > lower.
Mesh box_tet_mesh(const Eigen::Vector3i& cells, const Eigen::Vector3d& lower,
                  const Eigen::Vector3d& upper);

}  // namespace pf
