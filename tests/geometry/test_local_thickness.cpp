// The inward thickness of a solid at its vertices: a box's faces see the box's extent across,
// a sphere its diameter; quantiles skip the infinite values of rays that leave an open surface.
#include "core/geometry/local_thickness.h"
#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace pf {
namespace {

TEST(LocalThickness, ABoxFaceSeesTheBoxAcross) {
  const Mesh box = test::box_surface({30.0, 20.0, 4.0}, 6);
  const Eigen::VectorXd thickness = inward_local_thickness(box.vertices, box.triangles);
  ASSERT_EQ(thickness.size(), box.vertices.rows());
  int face_interior = 0;
  for (Eigen::Index v = 0; v < box.vertices.rows(); ++v) {
    const Eigen::Vector3d p = box.vertices.row(v);
    const bool on_top = p.z() == 4.0 && p.x() > 0 && p.x() < 30 && p.y() > 0 && p.y() < 20;
    if (!on_top) continue;
    ++face_interior;
    EXPECT_NEAR(thickness[v], 4.0, 1e-9) << "vertex " << v;
  }
  EXPECT_EQ(face_interior, 25);
  EXPECT_NEAR(finite_quantile(thickness, 0.05), 4.0, 1e-9);
}

TEST(LocalThickness, ASphereSeesItsDiameter) {
  const Mesh sphere = test::icosphere(3, 10.0);
  const Eigen::VectorXd thickness = inward_local_thickness(sphere.vertices, sphere.triangles);
  EXPECT_NEAR(thickness.minCoeff(), 20.0, 0.05);
  EXPECT_NEAR(thickness.maxCoeff(), 20.0, 0.05);
}

TEST(LocalThickness, RaysLeavingAnOpenSurfaceAreInfiniteAndQuantilesSkipThem) {
  Mesh half = test::icosphere(2, 10.0);
  Triangles kept(0, 3);
  for (Eigen::Index t = 0; t < half.triangles.rows(); ++t) {
    double z = 0.0;
    for (int k = 0; k < 3; ++k) z += half.vertices(half.triangles(t, k), 2);
    if (z > 0.0) continue;
    kept.conservativeResize(kept.rows() + 1, 3);
    kept.row(kept.rows() - 1) = half.triangles.row(t);
  }
  const Eigen::VectorXd thickness = inward_local_thickness(half.vertices, kept);
  EXPECT_TRUE(std::isinf(thickness.maxCoeff()));
  const double low = finite_quantile(thickness, 0.0);
  EXPECT_TRUE(std::isfinite(low));
  EXPECT_GT(low, 0.0);

  Eigen::VectorXd values(5);
  values << 3, std::numeric_limits<double>::infinity(), 1, 2, 4;
  EXPECT_EQ(finite_quantile(values, 0.0), 1.0);
  EXPECT_EQ(finite_quantile(values, 0.5), 2.0);
  EXPECT_EQ(finite_quantile(values, 1.0), 4.0);
  EXPECT_TRUE(std::isinf(
      finite_quantile(Eigen::VectorXd::Constant(2, std::numeric_limits<double>::infinity()), 0.5)));
}

TEST(LocalThickness, RefusesASurfaceWithoutTriangles) {
  EXPECT_THROW(inward_local_thickness(Vertices::Zero(3, 3), Triangles(0, 3)),
               std::invalid_argument);
}

}  // namespace
}  // namespace pf
