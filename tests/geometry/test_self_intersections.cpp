// Self-intersections of a closed surface (what keeps a template from being meshed): none on a
// sphere or on two spheres apart; two overlapping spheres in one surface intersect exactly
// where their surfaces cross, and every pair found has one triangle of each.
#include "core/geometry/self_intersections.h"

#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace pf {
namespace {

// Two icospheres of radius 10 mm in one surface, the second moved by `offset` along x.
Mesh two_spheres(double offset) {
  const Mesh sphere = test::icosphere(2, 10.0);
  const Eigen::Index n = sphere.vertices.rows(), f = sphere.triangles.rows();
  Mesh both;
  both.vertices.resize(2 * n, 3);
  both.vertices.topRows(n) = sphere.vertices;
  both.vertices.bottomRows(n) = sphere.vertices.rowwise() + Eigen::RowVector3d(offset, 0, 0);
  both.triangles.resize(2 * f, 3);
  both.triangles.topRows(f) = sphere.triangles;
  both.triangles.bottomRows(f) = sphere.triangles.array() + static_cast<int>(n);
  return both;
}

TEST(SelfIntersections, NoneOnASphereOrOnTwoSpheresApart) {
  const Mesh sphere = test::icosphere(3, 10.0);
  EXPECT_TRUE(self_intersecting_triangle_pairs(sphere.vertices, sphere.triangles).empty());
  const Mesh apart = two_spheres(25.0);
  EXPECT_TRUE(self_intersecting_triangle_pairs(apart.vertices, apart.triangles).empty());
}

TEST(SelfIntersections, OverlappingSpheresCrossWhereTheirSurfacesMeet) {
  const Mesh both = two_spheres(12.0);
  const int f = static_cast<int>(both.triangles.rows()) / 2;
  const std::vector<std::pair<int, int>> pairs =
      self_intersecting_triangle_pairs(both.vertices, both.triangles);
  ASSERT_FALSE(pairs.empty());
  EXPECT_TRUE(std::is_sorted(pairs.begin(), pairs.end()));
  for (const auto& [a, b] : pairs) {
    EXPECT_LT(a, f);  // one triangle of each sphere
    EXPECT_GE(b, f);
    // Both near the circle where the spheres cross: x = 6 mm, radius 8 mm around the x axis.
    for (const int t : {a, b}) {
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) centroid += both.vertices.row(both.triangles(t, k)).transpose();
      centroid /= 3;
      EXPECT_NEAR(centroid.x(), 6.0, 3.0);
      EXPECT_NEAR(std::hypot(centroid.y(), centroid.z()), 8.0, 3.0);
    }
  }
}

}  // namespace
}  // namespace pf
