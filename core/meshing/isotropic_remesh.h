#pragma once
// Isotropic remeshing of a closed surface (CGAL): near-equilateral triangles of one edge length.
// Templates made from segmentations need it: iso-surfaces and decimation leave thin triangles,
// and TetGen keeps the surface as given, so thin boundary triangles become sliver tets.
#include "core/types/mesh.h"

namespace pf {

// The remeshed surface (new vertices, orientation kept). Throws std::invalid_argument for a
// non-positive edge length or a surface that is not a closed oriented manifold.
Mesh remesh_isotropic(const Vertices& vertices, const Triangles& triangles, double edge_length,
                      int iterations = 5);

// The edge length of equilateral triangles that tile `area` with about `vertex_count` vertices
// (a closed surface has about twice as many triangles as vertices).
double edge_length_for_vertex_count(double area, int vertex_count);

double surface_area(const Vertices& vertices, const Triangles& triangles);

}  // namespace pf
