#pragma once
// Pairs of triangles of a closed manifold surface that intersect other than through the
// vertices and edges they share (computed with CGAL; kept out of headers others include).
#include "core/types/mesh.h"

#include <utility>
#include <vector>

namespace pf {

// Precondition: the triangles form an oriented manifold surface (check_surface_for_meshing
// verifies this first). Pairs are (smaller index, larger index), sorted.
std::vector<std::pair<int, int>> self_intersecting_triangle_pairs(const Vertices& vertices,
                                                                  const Triangles& triangles);

}  // namespace pf
