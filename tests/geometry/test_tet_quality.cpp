#include "core/geometry/tet_quality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace pf {
namespace {

TEST(TetQuality, RegularTetHasTheKnownDihedralAngleAndVolume) {
  const Eigen::Vector3d a(1, 1, 1), b(1, -1, -1), c(-1, 1, -1), d(-1, -1, 1);
  // Edge length 2 sqrt 2: volume a^3 / (6 sqrt 2) = 8/3; dihedral acos(1/3).
  EXPECT_NEAR(std::abs(signed_volume(a, b, c, d)), 8.0 / 3.0, 1e-14);
  EXPECT_NEAR(min_dihedral_angle_degrees(a, b, c, d), std::acos(1.0 / 3.0) * 180.0 / M_PI, 1e-12);
}

TEST(TetQuality, SignedVolumeFollowsTheRightHandRule) {
  const Eigen::Vector3d o(0, 0, 0), x(2, 0, 0), y(0, 3, 0), z(0, 0, 4);
  EXPECT_DOUBLE_EQ(signed_volume(o, x, y, z), 4.0);
  EXPECT_DOUBLE_EQ(signed_volume(o, y, x, z), -4.0);
}

TEST(TetQuality, CornerTetAndFlatTet) {
  const Eigen::Vector3d o(0, 0, 0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  // The corner tet's smallest dihedral angle is at the slanted face: acos(1/sqrt 3).
  EXPECT_NEAR(min_dihedral_angle_degrees(o, x, y, z), std::acos(1.0 / std::sqrt(3.0)) * 180 / M_PI,
              1e-12);
  EXPECT_NEAR(min_dihedral_angle_degrees(o, x, y, Eigen::Vector3d(1, 1, 0)), 0.0, 1e-12);
}

TEST(TetQuality, SummaryOverAMeshCountsInvertedTets) {
  Vertices v(5, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1;
  Tetrahedra tets(2, 4);
  tets << 0, 1, 2, 3, 1, 3, 2, 4;  // the second is inverted
  const TetQuality quality = tet_quality(v, tets);
  EXPECT_EQ(quality.inverted, 1);
  EXPECT_NEAR(quality.min_volume, -1.0 / 3.0, 1e-15);
  EXPECT_NEAR(quality.max_volume, 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(quality.total_volume, 1.0 / 6.0 - 1.0 / 3.0, 1e-15);
  EXPECT_THROW(tet_quality(v, Tetrahedra()), std::invalid_argument);
}

}  // namespace
}  // namespace pf
