#include "app/cli/mask_surface.h"
#include "core/geometry/mesh_topology.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

namespace {

// A ball of radius `radius` mm centred at `centre` (LPS) on an oblique, anisotropic grid.
pf::BinaryMask ball_on_oblique_grid(const Eigen::Vector3d& centre, double radius) {
  const Eigen::Matrix3d direction =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix() *
      Eigen::Vector3d(-1, 1, 1).asDiagonal();  // with a flip, as RAS-stored files have
  const Eigen::Vector3d spacing(1.0, 1.25, 1.5);
  pf::BinaryMask mask;
  mask.size = {60, 50, 42};
  const Eigen::Vector3d half_extent = spacing.cwiseProduct(Eigen::Vector3d(59, 49, 41)) / 2;
  mask.voxel_to_lps = pf::voxel_to_lps_matrix(centre - direction * half_extent, spacing, direction);
  mask.inside.resize(60 * 50 * 42);
  std::size_t v = 0;
  for (int k = 0; k < 42; ++k)
    for (int j = 0; j < 50; ++j)
      for (int i = 0; i < 60; ++i, ++v) {
        const Eigen::Vector3d p =
            mask.voxel_to_lps.topLeftCorner<3, 3>() * Eigen::Vector3d(i, j, k) +
            mask.voxel_to_lps.topRightCorner<3, 1>();
        mask.inside[v] = (p - centre).norm() < radius;
      }
  return mask;
}

TEST(MaskSurface, BallBecomesClosedOutwardShellAtTheRightPlaceAndSize) {
  const Eigen::Vector3d centre(12, -30, 45);
  const double radius = 20;
  pf::MaskSurfaceOptions options;
  options.smoothing_mm = 1.0;
  options.resample_mm = 1.5;
  options.target_vertices = 1500;
  const pf::Mesh mesh = pf::mask_surface(ball_on_oblique_grid(centre, radius), options);

  const auto topology = pf::analyze_surface(mesh.vertices, mesh.triangles);
  ASSERT_TRUE(topology.closed_manifold()) << topology.describe();
  EXPECT_EQ(topology.components, 1);
  EXPECT_EQ(topology.euler_characteristic, 2);
  EXPECT_NEAR(mesh.vertices.rows(), 1500, 300) << "about the requested vertex count";

  // Outward-facing, enclosing the ball's volume (within 5%), and centred where the ball is.
  const double volume = pf::enclosed_volume(mesh.vertices, mesh.triangles);
  EXPECT_NEAR(volume, 4.0 / 3.0 * M_PI * std::pow(radius, 3), 0.05 * 4.0 / 3.0 * M_PI * 8000);
  const Eigen::Vector3d mean = mesh.vertices.colwise().mean();
  EXPECT_LT((mean - centre).norm(), 0.5);
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
    const double r = (mesh.vertices.row(v).transpose() - centre).norm();
    EXPECT_NEAR(r, radius, 1.5) << "vertex " << v;
  }
}

TEST(MaskSurface, CavityIsFilled) {
  const Eigen::Vector3d centre(0, 0, 0);
  pf::BinaryMask mask = ball_on_oblique_grid(centre, 20);
  const pf::BinaryMask inner = ball_on_oblique_grid(centre, 10);
  for (std::size_t v = 0; v < mask.inside.size(); ++v) mask.inside[v] &= !inner.inside[v];
  pf::MaskSurfaceOptions options;
  options.target_vertices = 0;
  const pf::Mesh mesh = pf::mask_surface(mask, options);
  const auto topology = pf::analyze_surface(mesh.vertices, mesh.triangles);
  EXPECT_EQ(topology.components, 1) << "the inner wall of the cavity must be gone";
  EXPECT_GT(pf::enclosed_volume(mesh.vertices, mesh.triangles), 0.9 * 4.0 / 3.0 * M_PI * 8000);
}

TEST(MaskSurface, EmptyMaskIsAClearError) {
  pf::BinaryMask mask;
  mask.size = {4, 4, 4};
  mask.inside.assign(64, 0);
  try {
    pf::mask_surface(mask, {});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos) << e.what();
  }
}

}  // namespace
