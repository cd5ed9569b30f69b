#pragma once
// Closed test surfaces built in code (outward oriented), for the meshing tests.
#include "core/mesh.h"

namespace pf::test {

// Subdivided icosahedron projected onto a sphere of the given radius around the origin.
Mesh icosphere(int subdivisions, double radius);

// Axis-aligned box [0, size] with each face split into n x n squares, two triangles each.
Mesh box_surface(const Eigen::Vector3d& size, int n);

// Torus around the z axis: `ring` segments around the axis, `tube` around the tube.
Mesh torus(double major_radius, double minor_radius, int ring, int tube);

}  // namespace pf::test
