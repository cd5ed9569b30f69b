#include "core/imaging/binary_mask.h"

#include <gtest/gtest.h>

namespace {

// A 12^3 grid holding a hollow 6^3 cube shell (a cavity inside) and one stray voxel.
pf::BinaryMask hollow_cube_with_stray_voxel() {
  pf::BinaryMask mask;
  mask.size = {12, 12, 12};
  mask.inside.assign(12 * 12 * 12, 0);
  mask.voxel_to_lps = pf::voxel_to_lps_matrix(Eigen::Vector3d(-10, 5, 2), Eigen::Vector3d(2, 2, 3),
                                              Eigen::Matrix3d::Identity());
  auto at = [&](int i, int j, int k) -> std::uint8_t& {
    return mask.inside[i + 12 * (j + 12 * k)];
  };
  for (int k = 3; k < 9; ++k)
    for (int j = 3; j < 9; ++j)
      for (int i = 3; i < 9; ++i)
        at(i, j, k) = (i == 3 || i == 8 || j == 3 || j == 8 || k == 3 || k == 8);
  at(0, 0, 0) = 1;
  return mask;
}

TEST(BinaryMask, LargestComponentDropsStrayVoxel) {
  const auto mask = pf::largest_component(hollow_cube_with_stray_voxel());
  EXPECT_EQ(mask.count(), 6 * 6 * 6 - 4 * 4 * 4);
  EXPECT_EQ(mask.inside[0], 0);
}

TEST(BinaryMask, FillCavitiesFillsTheInsideOfTheShell) {
  const auto filled = pf::fill_cavities(pf::largest_component(hollow_cube_with_stray_voxel()));
  EXPECT_EQ(filled.count(), 6 * 6 * 6);
}

TEST(BinaryMask, CentroidAndVoxelVolumeAreInLpsMillimetres) {
  const auto filled = pf::fill_cavities(pf::largest_component(hollow_cube_with_stray_voxel()));
  EXPECT_DOUBLE_EQ(filled.voxel_volume(), 12.0);
  // Voxel indices 3..8 have centre 5.5 along each axis.
  const Eigen::Vector3d expected(-10 + 2 * 5.5, 5 + 2 * 5.5, 2 + 3 * 5.5);
  EXPECT_TRUE(filled.centroid_lps().isApprox(expected, 1e-12)) << filled.centroid_lps();
}

TEST(BinaryMask, ThresholdIsStrict) {
  pf::Volume v;
  v.size = {3, 1, 1};
  v.voxels = {0.1f, 0.2f, 0.3f};
  const auto mask = pf::threshold_above(v, 0.2f);
  EXPECT_EQ(mask.count(), 1);
  EXPECT_EQ(mask.inside[2], 1);
}

TEST(BinaryMask, EmptyMaskHasNoCentroid) {
  pf::BinaryMask mask;
  mask.size = {2, 2, 2};
  mask.inside.assign(8, 0);
  EXPECT_THROW(mask.centroid_lps(), std::invalid_argument);
}

}  // namespace
