// Where two closed surfaces overlap: point-in-volume, closest points and normals on a sphere,
// and for a sphere pushed 5 mm into another exactly the vertices within the other sphere and
// every triangle they touch (the depth, spheres apart and open surfaces:
// test_contact_separation.cpp).
#include "core/contact/penetration_detection.h"

#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace pf {
namespace {

constexpr double kRadius = 10.0;

Mesh sphere_at(double x) {
  Mesh s = test::icosphere(3, kRadius);
  s.vertices.rowwise() += Eigen::RowVector3d(x, 0, 0);
  return s;
}

TEST(PenetrationDetection, InsideOutsideAndClosestPointsOfASphere) {
  const Mesh s = sphere_at(0.0);
  const ClosedSurface surface(s.vertices, s.triangles);
  EXPECT_TRUE(surface.contains({0, 0, 0}));
  EXPECT_TRUE(surface.contains({9.5, 0, 0}));
  EXPECT_FALSE(surface.contains({10.5, 0, 0}));
  EXPECT_FALSE(surface.contains({0, -20, 3}));
  const SurfaceProjection p = surface.closest({0, 0, 25});
  EXPECT_NEAR(p.distance, 15.0, 0.1);  // the polyhedron lies within 0.1 mm of the sphere
  EXPECT_NEAR(p.point.norm(), kRadius, 0.1);
  EXPECT_GT(surface.face_normal(p.face).z(), 0.99);  // outward at the top
  EXPECT_TRUE(surface.intersects({0, 0, 0}, {20, 0, 0}, {0, 20, 0}));
  EXPECT_FALSE(surface.intersects({20, 0, 0}, {30, 0, 0}, {20, 10, 0}));
}

TEST(PenetrationDetection, ListsTheVerticesInsideTheOtherSphereAndTheirTriangles) {
  const Mesh a = sphere_at(15.0);  // reaches x = 5, 5 mm into the sphere at the origin
  const Mesh b = sphere_at(0.0);
  const Penetration p =
      penetration_into(a.vertices, a.triangles, ClosedSurface(b.vertices, b.triangles));
  ASSERT_FALSE(p.vertices.empty());
  for (int v = 0; v < a.vertices.rows(); ++v) {
    const double r = a.vertices.row(v).norm();  // distance from b's centre
    const bool listed = std::binary_search(p.vertices.begin(), p.vertices.end(), v);
    if (r < kRadius - 0.2) {
      EXPECT_TRUE(listed) << v;
    }
    if (r > kRadius) {
      EXPECT_FALSE(listed) << v;  // b's polyhedron lies inside its sphere
    }
  }
  for (int t = 0; t < a.triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k)
      if (std::binary_search(p.vertices.begin(), p.vertices.end(), a.triangles(t, k))) {
        EXPECT_TRUE(std::binary_search(p.triangles.begin(), p.triangles.end(), t)) << t;
      }
}

}  // namespace
}  // namespace pf
