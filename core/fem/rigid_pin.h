#pragma once
// A 3-2-1 pin: six coordinates on three vertices that remove the rigid motions of an
// un-attached object (3 on a first vertex, 2 on a second, 1 on a third), without constraining
// its shape, so its free equilibrium is still reached with zero reaction forces.
#include "core/types/mesh.h"

#include <vector>

namespace pf {

// Sorted coordinate indices (3 v + i). The vertices are spread far apart (an extreme vertex,
// the one farthest from it, the one farthest from the line through both) and each coordinate is
// chosen so the six constraints are independent. Throws std::invalid_argument when all vertices
// are (nearly) collinear.
std::vector<int> three_two_one_pinned_coordinates(const Vertices& vertices);

}  // namespace pf
