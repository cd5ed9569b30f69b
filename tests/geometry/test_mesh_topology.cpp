#include "core/geometry/mesh_topology.h"

#include <gtest/gtest.h>

namespace {

pf::Mesh unit_tetrahedron_surface() {
  pf::Mesh m;
  m.vertices.resize(4, 3);
  m.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  m.triangles.resize(4, 3);
  m.triangles << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return m;
}

TEST(MeshTopology, ClosedTetrahedronIsOneGenusZeroShellWithPositiveVolume) {
  const auto m = unit_tetrahedron_surface();
  const auto topo = pf::analyze_surface(m.vertices, m.triangles);
  EXPECT_TRUE(topo.closed_manifold()) << topo.describe();
  EXPECT_EQ(topo.components, 1);
  EXPECT_EQ(topo.euler_characteristic, 2);
  EXPECT_NEAR(pf::enclosed_volume(m.vertices, m.triangles), 1.0 / 6.0, 1e-15);
}

TEST(MeshTopology, MissingTriangleIsReportedAsHole) {
  auto m = unit_tetrahedron_surface();
  m.triangles.conservativeResize(3, 3);
  const auto topo = pf::analyze_surface(m.vertices, m.triangles);
  EXPECT_FALSE(topo.closed_manifold());
  EXPECT_EQ(topo.boundary_edges, 3);
  EXPECT_NE(topo.describe().find("3 boundary edges"), std::string::npos) << topo.describe();
}

TEST(MeshTopology, FlippedTriangleIsReportedAsInconsistent) {
  auto m = unit_tetrahedron_surface();
  std::swap(m.triangles(3, 0), m.triangles(3, 1));
  const auto topo = pf::analyze_surface(m.vertices, m.triangles);
  EXPECT_EQ(topo.inconsistent_edges, 3);
  EXPECT_FALSE(topo.closed_manifold());
}

TEST(MeshTopology, TwoTetrahedraSharingOneVertexMakeANonManifoldVertex) {
  auto a = unit_tetrahedron_surface();
  pf::Mesh m;
  m.vertices.resize(7, 3);
  m.vertices.topRows(4) = a.vertices;
  m.vertices.bottomRows(3) << -1, 0, 0, 0, -1, 0, 0, 0, -1;
  m.triangles.resize(8, 3);
  m.triangles.topRows(4) = a.triangles;
  // Mirror image through the origin, sharing vertex 0.
  m.triangles.bottomRows(4) << 0, 5, 4, 0, 4, 6, 0, 6, 5, 4, 5, 6;
  const auto topo = pf::analyze_surface(m.vertices, m.triangles);
  EXPECT_EQ(topo.non_manifold_vertices, 1);
  EXPECT_EQ(topo.components, 2);
}

TEST(MeshValidation, OutOfRangeIndexNamesTheMesh) {
  auto m = unit_tetrahedron_surface();
  m.triangles(0, 0) = 9;
  try {
    pf::validate_mesh(m, "template.obj");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("template.obj"), std::string::npos) << e.what();
  }
}

}  // namespace
