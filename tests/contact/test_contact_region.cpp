// The part of a muscle a contact solve may move: rings of tets grown from the contact vertices
// (each ring the tets sharing a vertex with the last), checked ring by ring against the
// definition, and the vertices free to move (all their tets in the region) rather than held by
// the rest of the mesh, on a bar whose answer is known (the spindle case and negative rings:
// test_contact_separation.cpp).
#include "core/contact/contact_region.h"

#include "core/meshing/box_tet_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>

namespace pf {
namespace {

// A bar of 6 cells of 10 mm along x.
Mesh bar() { return box_tet_mesh({6, 1, 1}, {0, 0, 0}, {60, 10, 10}); }

bool has_corner_in(const Mesh& mesh, int t, const std::set<int>& vertices) {
  for (int a = 0; a < 4; ++a)
    if (vertices.count(mesh.tets(t, a))) return true;
  return false;
}

// The definition, by brute force: ring 0 the tets at the seeds, then the tets at any vertex of
// the region so far.
std::vector<int> region_by_definition(const Mesh& mesh, std::set<int> vertices, int rings) {
  std::set<int> region;
  for (int ring = 0; ring <= rings; ++ring) {
    for (int t = 0; t < mesh.tets.rows(); ++t)
      if (has_corner_in(mesh, t, vertices)) region.insert(t);
    for (const int t : region)
      for (int a = 0; a < 4; ++a) vertices.insert(mesh.tets(t, a));
  }
  return {region.begin(), region.end()};
}

TEST(ContactRegion, RingsGrowOneVertexNeighbourhoodAtATime) {
  const Mesh mesh = bar();
  const TetNeighbourhoods neighbourhoods(mesh.tets, static_cast<int>(mesh.vertices.rows()));
  const int corner = 0;  // the vertex at the origin
  ASSERT_EQ(Eigen::Vector3d(mesh.vertices.row(corner)), Eigen::Vector3d::Zero());
  std::vector<int> previous;
  for (int rings = 0; rings <= 7; ++rings) {
    const std::vector<int> region = neighbourhoods.grown_region({corner}, rings);
    EXPECT_EQ(region, region_by_definition(mesh, {corner}, rings)) << rings << " rings";
    EXPECT_TRUE(std::includes(region.begin(), region.end(), previous.begin(), previous.end()));
    // A ring reaches one cell farther along the bar at most.
    for (const int t : region)
      for (int a = 0; a < 4; ++a) EXPECT_LE(mesh.vertices(mesh.tets(t, a), 0), 10.0 * (rings + 1));
    previous = region;
  }
  EXPECT_EQ(previous.size(), static_cast<std::size_t>(mesh.tets.rows()));
}

// The tets of the first three cells: the vertices up to x = 20 mm are free, those at x = 30 mm
// also belong to tets of the fourth cell and are held.
TEST(ContactRegion, FreeVerticesHaveAllTheirTetsInTheRegion) {
  const Mesh mesh = bar();
  const TetNeighbourhoods neighbourhoods(mesh.tets, static_cast<int>(mesh.vertices.rows()));
  std::vector<int> region;
  for (int t = 0; t < mesh.tets.rows(); ++t) {
    bool in_first_cells = true;
    for (int a = 0; a < 4; ++a) in_first_cells &= mesh.vertices(mesh.tets(t, a), 0) <= 30.0;
    if (in_first_cells) region.push_back(t);
  }
  ASSERT_EQ(region.size(), 18u);
  std::vector<int> expected;
  for (int v = 0; v < mesh.vertices.rows(); ++v)
    if (mesh.vertices(v, 0) <= 20.0) expected.push_back(v);
  EXPECT_EQ(neighbourhoods.free_vertices(region), expected);
}

TEST(ContactRegion, TriangleVerticesAreSortedAndUnique) {
  Triangles triangles(3, 3);
  triangles << 4, 2, 9, 2, 9, 7, 1, 0, 3;
  EXPECT_EQ(triangle_vertices(triangles, {0, 1}), (std::vector<int>{2, 4, 7, 9}));
  EXPECT_EQ(triangle_vertices(triangles, {}), std::vector<int>{});
}

TEST(ContactRegion, RefusesAnUnknownVertex) {
  const Mesh mesh = bar();
  const TetNeighbourhoods neighbourhoods(mesh.tets, static_cast<int>(mesh.vertices.rows()));
  EXPECT_THROW(neighbourhoods.grown_region({-1}, 1), std::invalid_argument);
  EXPECT_THROW(neighbourhoods.grown_region({static_cast<int>(mesh.vertices.rows())}, 1),
               std::invalid_argument);
}

}  // namespace
}  // namespace pf
