// The boundary of a tet mesh: on a box of 2 x 2 x 2 cells every boundary face is found once,
// faces outwards and tiles the box's surface; the stored surface triangles map to the tet faces
// that carry them, and a triangle inside the mesh is refused by its number.
#include "core/geometry/tet_boundary.h"

#include "core/meshing/box_tet_mesh.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <set>
#include <stdexcept>
#include <string>

namespace pf {
namespace {

Mesh box() { return box_tet_mesh({2, 2, 2}, {0, 0, 0}, {20, 20, 20}); }

std::array<int, 3> sorted(const Eigen::Vector3i& v) {
  std::array<int, 3> s{v[0], v[1], v[2]};
  std::sort(s.begin(), s.end());
  return s;
}

TEST(TetBoundary, BoundaryFacesTileTheBoxAndFaceOutwards) {
  const Mesh mesh = box();
  const std::vector<TetFace> faces = tet_boundary_faces(mesh.tets);
  ASSERT_EQ(faces.size(), 48u);  // 6 sides x 4 squares x 2 triangles
  const Eigen::Vector3d centre(10, 10, 10);
  double area = 0.0;
  std::set<std::array<int, 3>> distinct;
  for (const TetFace& face : faces) {
    const Eigen::Vector3i v = tet_face_vertices(mesh.tets, face);
    const Eigen::Vector3d a = mesh.vertices.row(v[0]), b = mesh.vertices.row(v[1]),
                          c = mesh.vertices.row(v[2]);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    area += 0.5 * n.norm();
    EXPECT_GT(n.dot((a + b + c) / 3 - centre), 0.0);  // outwards
    distinct.insert(sorted(v));
  }
  EXPECT_EQ(distinct.size(), faces.size());
  EXPECT_NEAR(area, 6 * 400.0, 1e-9);  // mm²
  const Triangles triangles = boundary_triangles(mesh.tets);
  ASSERT_EQ(triangles.rows(), 48);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
    EXPECT_EQ(Eigen::Vector3i(triangles.row(f)), tet_face_vertices(mesh.tets, faces[f]));
}

TEST(TetBoundary, SurfaceTrianglesMapToTheTetFacesThatCarryThem) {
  const Mesh mesh = box();
  const std::vector<TetFace> carriers = boundary_face_tets(mesh);
  ASSERT_EQ(carriers.size(), static_cast<std::size_t>(mesh.triangles.rows()));
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f)
    EXPECT_EQ(sorted(tet_face_vertices(mesh.tets, carriers[f])),
              sorted(Eigen::Vector3i(mesh.triangles.row(f))));
}

TEST(TetBoundary, RefusesATriangleInsideTheMesh) {
  Mesh mesh = box();
  // A face of tet 0 that is not on the boundary (each tet of a cell's split has inner faces).
  const std::vector<TetFace> outside = tet_boundary_faces(mesh.tets);
  TetFace inner{0, -1};
  for (int k = 0; k < 4 && inner.face < 0; ++k)
    if (std::none_of(outside.begin(), outside.end(),
                     [&](const TetFace& f) { return f.tet == 0 && f.face == k; }))
      inner.face = k;
  ASSERT_GE(inner.face, 0);
  mesh.triangles.row(5) = tet_face_vertices(mesh.tets, inner);
  try {
    boundary_face_tets(mesh);
    ADD_FAILURE() << "an interior triangle was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("surface triangle 5 is not a boundary face"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pf
