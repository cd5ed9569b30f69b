// Label maps of closed surfaces: exact voxel sets where the answer is known, volumes of curved
// surfaces, oblique and anisotropic grids, rays through vertices and edges, open surfaces.
#include "core/geometry/mesh_topology.h"
#include "core/imaging/mask_boundary_surface.h"
#include "core/imaging/surface_voxelization.h"
#include "tests/support/test_surfaces.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using pf::BinaryMask;
using pf::Mesh;

// An oblique, anisotropic, left-handed grid: voxels of 0.7 x 0.5 x 0.9 mm, rotated about a
// skew axis; the centre of a 44 x 60 x 40 grid near the origin.
Eigen::Matrix4d oblique_grid() {
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Eigen::Matrix3d direction = rotation;
  direction.col(1) *= -1.0;
  const Eigen::Vector3d spacing(0.7, 0.5, 0.9);
  const Eigen::Vector3d half_extent = spacing.cwiseProduct(Eigen::Vector3d(43, 59, 39)) / 2;
  return pf::voxel_to_lps_matrix(Eigen::Vector3d(0.3, -0.2, 0.1) - direction * half_extent, spacing,
                                 direction);
}

Eigen::Vector3d voxel_centre(const Eigen::Matrix4d& voxel_to_lps, int i, int j, int k) {
  return (voxel_to_lps * Eigen::Vector4d(i, j, k, 1)).head<3>();
}

long inside_at(const BinaryMask& mask, int i, int j, int k) {
  return mask.inside[i + mask.size[0] * (j + static_cast<std::size_t>(mask.size[1]) * k)];
}

// The polyhedral sphere's inside is the ball minus thin caps under each flat triangle.
TEST(SurfaceVoxelization, SphereMatchesItsVolumeAndEveryClearVoxel) {
  const Mesh sphere = pf::test::icosphere(4, 10.0);
  const double volume = pf::enclosed_volume(sphere.vertices, sphere.triangles);
  EXPECT_NEAR(volume / (4.0 / 3.0 * M_PI * 1000.0), 1.0, 0.01);
  const Eigen::Matrix4d grid = oblique_grid();
  const std::array<int, 3> size{44, 60, 40};
  const BinaryMask mask = pf::voxelize_surface(sphere.vertices, sphere.triangles, size, grid);
  EXPECT_NEAR(mask.count() * mask.voxel_volume() / volume, 1.0, 0.005);
  // The flat triangles lie between radius 9.98 and 10: every centre clear of that shell is
  // inside exactly when it is nearer than it to the centre.
  long checked = 0;
  for (int k = 0; k < size[2]; ++k)
    for (int j = 0; j < size[1]; ++j)
      for (int i = 0; i < size[0]; ++i) {
        const double r = voxel_centre(grid, i, j, k).norm();
        if (r > 9.9 && r < 10.01) continue;
        EXPECT_EQ(inside_at(mask, i, j, k), r < 10.0 ? 1 : 0) << i << " " << j << " " << k;
        ++checked;
      }
  EXPECT_GT(checked, 90000);
}

// A box whose faces fall half-way between voxel centres, built in index space and mapped
// through the oblique grid: exactly the voxels of the index range, no more, no fewer.
TEST(SurfaceVoxelization, BoxBetweenVoxelCentresGivesExactlyItsVoxels) {
  Mesh box = pf::test::box_surface(Eigen::Vector3d(10, 6, 4), Eigen::Vector3i(5, 3, 2));
  const Eigen::Matrix4d grid = oblique_grid();
  for (Eigen::Index v = 0; v < box.vertices.rows(); ++v) {
    const Eigen::Vector3d ijk = box.vertices.row(v).transpose() + Eigen::Vector3d(2.5, 3.5, 4.5);
    box.vertices.row(v) = (grid * ijk.homogeneous()).head<3>().transpose();
  }
  if (grid.topLeftCorner<3, 3>().determinant() < 0) box.triangles.col(1).swap(box.triangles.col(2));
  const std::array<int, 3> size{16, 12, 12};
  const BinaryMask mask = pf::voxelize_surface(box.vertices, box.triangles, size, grid);
  EXPECT_EQ(mask.count(), 10 * 6 * 4);
  for (int k = 0; k < size[2]; ++k)
    for (int j = 0; j < size[1]; ++j)
      for (int i = 0; i < size[0]; ++i) {
        const bool expected = i >= 3 && i <= 12 && j >= 4 && j <= 9 && k >= 5 && k <= 8;
        EXPECT_EQ(inside_at(mask, i, j, k), expected ? 1 : 0) << i << " " << j << " " << k;
      }
}

// An octahedron |i - 10.5| + |j - 5| + |k - 5| < 3 in index space: the rays of row (5, 5) run
// through two vertices, those of (5, 5 +- m) and (5 +- m, 5) along edges, yet no voxel centre
// lies on the surface, so the answer is exact: 6 + 4 x 4 + 8 x 2 = 38 voxels.
TEST(SurfaceVoxelization, RaysThroughVerticesAndEdgesCountOnce) {
  Mesh octahedron;
  octahedron.vertices.resize(6, 3);
  octahedron.vertices << 7.5, 5, 5, 13.5, 5, 5, 10.5, 2, 5, 10.5, 8, 5, 10.5, 5, 2, 10.5, 5, 8;
  octahedron.triangles.resize(8, 3);
  octahedron.triangles << 1, 3, 5, 3, 0, 5, 0, 2, 5, 2, 1, 5, 3, 1, 4, 0, 3, 4, 2, 0, 4, 1, 2, 4;
  ASSERT_GT(pf::enclosed_volume(octahedron.vertices, octahedron.triangles), 0.0);
  const BinaryMask mask = pf::voxelize_surface(octahedron.vertices, octahedron.triangles,
                                               {20, 11, 11}, Eigen::Matrix4d::Identity());
  EXPECT_EQ(mask.count(), 38);
  for (int k = 0; k < 11; ++k)
    for (int j = 0; j < 11; ++j)
      for (int i = 0; i < 20; ++i) {
        const bool expected = std::abs(i - 10.5) + std::abs(j - 5) + std::abs(k - 5) < 3;
        EXPECT_EQ(inside_at(mask, i, j, k), expected ? 1 : 0) << i << " " << j << " " << k;
      }
}

// A mask's own voxel-face boundary (non-manifold where voxels touch along an edge only) gives
// the mask back, also on a left-handed oblique grid.
TEST(SurfaceVoxelization, MaskBoundaryGivesTheMaskBack) {
  BinaryMask mask;
  mask.size = {9, 8, 7};
  mask.voxel_to_lps = oblique_grid();
  mask.inside.assign(9 * 8 * 7, 0);
  for (std::size_t v = 0; v < mask.inside.size(); ++v) mask.inside[v] = (v * 7919 % 13) < 5;
  const Mesh boundary = pf::mask_boundary_surface(mask);
  const BinaryMask again =
      pf::voxelize_surface(boundary.vertices, boundary.triangles, mask.size, mask.voxel_to_lps);
  EXPECT_EQ(again.inside, mask.inside);
  EXPECT_GT(mask.count(), 100);
}

TEST(SurfaceVoxelization, OpenOrFlippedSurfaceIsAClearError) {
  Mesh sphere = pf::test::icosphere(2, 5.0);
  Mesh open = sphere;
  open.triangles.conservativeResize(sphere.triangles.rows() - 1, 3);
  Mesh flipped = sphere;
  std::swap(flipped.triangles(3, 1), flipped.triangles(3, 2));
  for (const Mesh& bad : {open, flipped}) {
    try {
      pf::voxelize_surface(bad.vertices, bad.triangles, {10, 10, 10}, Eigen::Matrix4d::Identity());
      ADD_FAILURE() << "no error";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
    }
  }
  Eigen::Matrix4d singular = Eigen::Matrix4d::Identity();
  singular(2, 2) = 0.0;
  EXPECT_THROW(pf::voxelize_surface(sphere.vertices, sphere.triangles, {4, 4, 4}, singular),
               std::invalid_argument);
}

}  // namespace
