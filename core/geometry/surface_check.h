#pragma once
// What a surface must be before TetGen sees it, checked up front so that a user is told what is
// wrong with a template (and where) instead of getting a TetGen error code or a broken mesh.
#include "core/types/mesh.h"

namespace pf {

// Throws std::invalid_argument unless the triangles form a closed, edge- and vertex-manifold,
// consistently and outwards oriented surface without degenerate triangles, unused vertices or
// self-intersections. The message names the problem, how often it occurs and the first few
// offending triangles (or vertices).
void check_surface_for_meshing(const Vertices& vertices, const Triangles& triangles);

// The same triangles with every triangle's corner order reversed (normals flipped).
Triangles flipped_orientation(const Triangles& triangles);

}  // namespace pf
