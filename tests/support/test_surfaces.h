#pragma once
// Closed test surfaces built in code, with outward triangles.
#include "core/types/mesh.h"

namespace pf::test {

// Subdivided icosahedron projected onto a sphere of the given radius around the origin.
Mesh icosphere(int subdivisions, double radius);

// Axis-aligned box [0, size] on a grid of `cells` per axis: each face split into rectangles,
// two triangles each, every diagonal from the grid's lower corner to its upper one (as in the
// boundary of core/meshing/box_tet_mesh).
Mesh box_surface(const Eigen::Vector3d& size, const Eigen::Vector3i& cells);

// The same with n x n rectangles on every face.
Mesh box_surface(const Eigen::Vector3d& size, int n);

// Torus around the z axis: `ring` segments around the axis, `tube` around the tube.
Mesh torus(double major_radius, double minor_radius, int ring, int tube);

}  // namespace pf::test
