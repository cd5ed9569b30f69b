#include "core/geometry/surface_check.h"
#include "core/meshing/tet_mesher.h"
#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace pf {
namespace {

// The message check_surface_for_meshing gives, or "" when the surface passes.
std::string problem_of(const Mesh& surface) {
  try {
    check_surface_for_meshing(surface.vertices, surface.triangles);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

Mesh without_triangle(const Mesh& mesh, int drop) {
  Mesh result = mesh;
  result.triangles.resize(mesh.triangles.rows() - 1, 3);
  for (Eigen::Index t = 0, r = 0; t < mesh.triangles.rows(); ++t) {
    if (t != drop) result.triangles.row(r++) = mesh.triangles.row(t);
  }
  return result;
}

// Two copies of a surface side by side, the second shifted by `offset`.
Mesh two_copies(const Mesh& mesh, const Eigen::Vector3d& offset) {
  Mesh both;
  const Eigen::Index nv = mesh.vertices.rows(), nt = mesh.triangles.rows();
  both.vertices.resize(2 * nv, 3);
  both.vertices.topRows(nv) = mesh.vertices;
  both.vertices.bottomRows(nv) = mesh.vertices.rowwise() + offset.transpose();
  both.triangles.resize(2 * nt, 3);
  both.triangles.topRows(nt) = mesh.triangles;
  both.triangles.bottomRows(nt) = mesh.triangles.array() + static_cast<int>(nv);
  return both;
}

// Merges vertices at the same position (keeping the first) and drops the unused ones.
Mesh welded(const Mesh& mesh) {
  Mesh result;
  result.triangles = mesh.triangles;
  std::vector<int> new_index(mesh.vertices.rows(), -1);
  std::vector<Eigen::RowVector3d> kept;
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
    Eigen::Index w = 0;
    while (mesh.vertices.row(w) != mesh.vertices.row(v)) ++w;
    if (new_index[w] < 0) {
      new_index[w] = static_cast<int>(kept.size());
      kept.push_back(mesh.vertices.row(w));
    }
    new_index[v] = new_index[w];
  }
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    for (int k = 0; k < 3; ++k) result.triangles(t, k) = new_index[mesh.triangles(t, k)];
  }
  result.vertices.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t i = 0; i < kept.size(); ++i) result.vertices.row(i) = kept[i];
  return result;
}

TEST(SurfaceCheck, ClosedSurfacesPass) {
  EXPECT_EQ(problem_of(test::icosphere(2, 5.0)), "");
  EXPECT_EQ(problem_of(test::box_surface({1.0, 2.0, 3.0}, 3)), "");
  EXPECT_EQ(problem_of(test::torus(3.0, 1.0, 24, 10)), "");
  // Two disjoint shells are a valid (two-part) domain.
  EXPECT_EQ(problem_of(two_copies(test::icosphere(1, 1.0), {5.0, 0.0, 0.0})), "");
}

TEST(SurfaceCheck, OpenSurfaceNamesTheHoleAndItsTriangles) {
  const std::string message = problem_of(without_triangle(test::icosphere(1, 5.0), 7));
  EXPECT_TRUE(contains(message, "3 boundary edges (holes)")) << message;
  EXPECT_TRUE(contains(message, "Triangles on a hole: 3 (first:")) << message;
}

TEST(SurfaceCheck, NonManifoldEdgeIsReported) {
  // Two cubes sharing one edge: that edge has four triangles.
  const Mesh cube = test::box_surface({1.0, 1.0, 1.0}, 1);
  const Mesh glued = welded(two_copies(cube, {1.0, 1.0, 0.0}));
  ASSERT_EQ(glued.vertices.rows(), 14);
  const std::string message = problem_of(glued);
  EXPECT_TRUE(contains(message, "non-manifold edges")) << message;
  EXPECT_TRUE(contains(message, "Triangles on a non-manifold edge: 4 (first:")) << message;
}

TEST(SurfaceCheck, NonManifoldVertexIsReported) {
  // Two octahedra touching at one vertex.
  Mesh octahedron;
  octahedron.vertices.resize(6, 3);
  octahedron.vertices << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  octahedron.triangles.resize(8, 3);
  octahedron.triangles << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
  ASSERT_EQ(problem_of(octahedron), "");
  const Mesh pinched = welded(two_copies(octahedron, {2.0, 0.0, 0.0}));
  ASSERT_EQ(pinched.vertices.rows(), 11);
  const std::string message = problem_of(pinched);
  EXPECT_TRUE(contains(message, "1 non-manifold vertices")) << message;
  EXPECT_TRUE(contains(message, "Non-manifold vertices: 1 (first: 0)")) << message;
}

TEST(SurfaceCheck, InconsistentOrientationNamesTheFlippedTriangle) {
  Mesh sphere = test::icosphere(1, 5.0);
  std::swap(sphere.triangles(12, 1), sphere.triangles(12, 2));
  const std::string message = problem_of(sphere);
  EXPECT_TRUE(contains(message, "3 edges with inconsistent triangle orientation")) << message;
  EXPECT_TRUE(contains(message, "Triangles oriented against a neighbour: 4 (first:")) << message;
  EXPECT_TRUE(contains(message, "12")) << message;
}

TEST(SurfaceCheck, InwardSurfaceIsRefusedAndCanBeFlipped) {
  Mesh sphere = test::icosphere(1, 5.0);
  sphere.triangles = flipped_orientation(sphere.triangles);
  const std::string message = problem_of(sphere);
  EXPECT_TRUE(contains(message, "face inwards")) << message;
  sphere.triangles = flipped_orientation(sphere.triangles);
  EXPECT_EQ(problem_of(sphere), "");
}

TEST(SurfaceCheck, SelfIntersectionListsTheTrianglePairs) {
  const Mesh overlapping = two_copies(test::icosphere(1, 1.0), {1.0, 0.0, 0.0});
  const std::string message = problem_of(overlapping);
  EXPECT_TRUE(contains(message, "intersects itself")) << message;
  EXPECT_TRUE(contains(message, "intersecting triangle pairs (first:")) << message;
  // The mesher refuses it up front rather than passing it to TetGen.
  EXPECT_THROW(tetrahedralize_surface(overlapping.vertices, overlapping.triangles),
               std::invalid_argument);
}

TEST(SurfaceCheck, DegenerateTriangleAndBadIndicesAreReported) {
  Mesh sphere = test::icosphere(1, 5.0);
  // Move a corner of triangle 0 onto another: the triangle becomes flat.
  Mesh collapsed = sphere;
  collapsed.vertices.row(sphere.triangles(0, 0)) = collapsed.vertices.row(sphere.triangles(0, 1));
  EXPECT_TRUE(contains(problem_of(collapsed), "degenerate triangles")) << problem_of(collapsed);

  Mesh out_of_range = sphere;
  out_of_range.triangles(3, 1) = 1000;
  EXPECT_NE(problem_of(out_of_range), "");

  Mesh empty;
  EXPECT_TRUE(contains(problem_of(empty), "no triangles"));
}

TEST(SurfaceCheck, UnusedVertexIsReported) {
  Mesh sphere = test::icosphere(1, 5.0);
  sphere.vertices.conservativeResize(sphere.vertices.rows() + 1, 3);
  sphere.vertices.row(sphere.vertices.rows() - 1) << 0.0, 0.0, 0.0;
  const std::string message = problem_of(sphere);
  EXPECT_TRUE(contains(message, "vertices used by no triangle: 1 (first: 42)")) << message;
}

}  // namespace
}  // namespace pf
