#pragma once
// Overlapping muscles built in code for the separation tests, and an inside test of their own
// (ray parity) to check the result independently of the CGAL queries under test.
#include "core/types/mesh.h"

#include <Eigen/Core>

namespace pf::test {

// The benchmarks' spindle muscle (120 mm long, belly radius 15 mm, along x; see
// tests/bench/spindle_case.h) moved by `offset`.
Mesh spindle_at(const Eigen::Vector3d& offset, int length_cells, int cross_cells);

// Lateral distance between two spindle axes whose bellies overlap by `overlap` mm.
double overlapping_axis_distance(double overlap);

// True when p is inside the closed surface: the parity of the crossings of rays from p, taken
// as the majority of three rays in unrelated directions (a ray through an edge or a vertex
// miscounts; three do not all do so).
bool inside_by_ray_parity(const Vertices& vertices, const Triangles& triangles,
                          const Eigen::Vector3d& p);

// How many of A's surface vertices and triangle centroids lie inside B's surface (by ray parity).
int surface_points_inside(const Mesh& a, const Mesh& b);

}  // namespace pf::test
