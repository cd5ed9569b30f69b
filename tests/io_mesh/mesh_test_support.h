#pragma once
// Small meshes with known geometry shared by the mesh I/O tests; scratch files and the expected
// pf::FileError come from tests/support.
#include "core/geometry/tet_boundary.h"
#include "core/types/mesh.h"
#include "tests/support/file_errors.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>

namespace pf::test {

// Octahedron around (10.1, -20.3, 30.7) with radius 1/3: coordinates that are not exact floats.
inline Mesh octahedron() {
  Mesh mesh;
  const double r = 1.0 / 3.0;
  mesh.vertices.resize(6, 3);
  mesh.vertices << r, 0, 0, -r, 0, 0, 0, r, 0, 0, -r, 0, 0, 0, r, 0, 0, -r;
  mesh.vertices.rowwise() += Eigen::RowVector3d(10.1, -20.3, 30.7);
  mesh.triangles.resize(8, 3);
  mesh.triangles << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
  return mesh;
}

// A cube of edge 1.7 mm at (-3.3, 0.1, 7.9) cut into 5 tets, with its 12 boundary triangles.
// Vertex i is corner (i & 1, i >> 1 & 1, i >> 2 & 1).
inline Mesh cube_of_five_tets() {
  Mesh mesh;
  mesh.vertices.resize(8, 3);
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.row(i) = Eigen::RowVector3d(-3.3, 0.1, 7.9) +
                           1.7 * Eigen::RowVector3d(i & 1, i >> 1 & 1, i >> 2 & 1);
  }
  mesh.tets.resize(5, 4);
  mesh.tets << 1, 2, 4, 7, 0, 1, 2, 4, 3, 2, 1, 7, 5, 1, 4, 7, 6, 4, 2, 7;
  mesh.triangles = boundary_triangles(mesh.tets);
  return mesh;
}

}  // namespace pf::test
