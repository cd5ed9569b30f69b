#include "core/types/volume.h"

#include <gtest/gtest.h>

namespace {

TEST(VolumeGeometry, MatrixRoundTripsOriginSpacingDirection) {
  Eigen::Matrix3d direction;
  direction << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // an L,S,A-like permutation with flips
  const Eigen::Vector3d origin(10, -20, 30), spacing(2, 2, 3);
  pf::Volume v;
  v.voxel_to_lps = pf::voxel_to_lps_matrix(origin, spacing, direction);
  EXPECT_TRUE(v.origin().isApprox(origin));
  EXPECT_TRUE(v.spacing().isApprox(spacing));
  EXPECT_TRUE(v.direction().isApprox(direction));
  const Eigen::Vector3d ijk(3, 4, 5);
  const Eigen::Vector3d lps = v.lps_of_voxel(ijk);
  EXPECT_TRUE(lps.isApprox(origin + direction * spacing.cwiseProduct(ijk)));
  EXPECT_TRUE(v.voxel_of_lps(lps).isApprox(ijk));
}

TEST(VolumeGeometry, TrilinearSampleInterpolatesAndReportsOutside) {
  pf::Volume v;
  v.size = {2, 2, 2};
  v.voxels = {0, 1, 2, 3, 4, 5, 6, 7};  // value = i + 2j + 4k
  EXPECT_FLOAT_EQ(v.sample(Eigen::Vector3d(0.5, 0.5, 0.5)), 3.5f);
  EXPECT_FLOAT_EQ(v.sample(Eigen::Vector3d(1, 1, 1)), 7.0f);
  EXPECT_FLOAT_EQ(v.sample(Eigen::Vector3d(1.5, 0, 0), -1.0f), -1.0f);
  EXPECT_EQ(v.value_range()[1], 7.0f);
}

}  // namespace
