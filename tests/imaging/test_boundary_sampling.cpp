// Outlines of slices and clinician-like boundary points on them.
#include "core/imaging/boundary_sampling.h"
#include "core/imaging/slice_contours.h"
#include "core/imaging/surface_voxelization.h"
#include "tests/support/test_surfaces.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <stdexcept>

namespace {

using pf::BinaryMask;

TEST(SliceContours, PixelRingAndDiagonalNeighbours) {
  const std::vector<pf::Contour2d> single = pf::binary_contours({1}, 1, 1);
  ASSERT_EQ(single.size(), 1u);
  ASSERT_EQ(single[0].size(), 4u);
  for (const Eigen::Vector2d& p : single[0]) EXPECT_DOUBLE_EQ(p.cwiseAbs().maxCoeff(), 0.5);

  // A 3 x 3 ring: its outline and its hole's.
  const std::vector<pf::Contour2d> ring = pf::binary_contours({1, 1, 1, 1, 0, 1, 1, 1, 1}, 3, 3);
  ASSERT_EQ(ring.size(), 2u);
  EXPECT_EQ(ring[0].size() + ring[1].size(), 12u + 4u);

  // Pixels touching at a corner only are two outlines.
  EXPECT_EQ(pf::binary_contours({1, 0, 0, 1}, 2, 2).size(), 2u);
  EXPECT_TRUE(pf::binary_contours({0, 0, 0, 0}, 2, 2).empty());
  EXPECT_THROW(pf::binary_contours({1, 0, 0}, 2, 2), std::invalid_argument);
}

// A ball of radius 20 mm on an anisotropic grid stored like the demo subject (L, S, A: i along
// x, j along z, k along y).
BinaryMask ball_mask() {
  Eigen::Matrix3d direction;
  direction << 1, 0, 0, 0, 0, 1, 0, 1, 0;
  const Eigen::Matrix4d grid = pf::voxel_to_lps_matrix(Eigen::Vector3d(-30, -30, -31.5),
                                                       Eigen::Vector3d(1.5, 1.5, 2.5), direction);
  const pf::Mesh sphere = pf::test::icosphere(4, 20.0);
  return pf::voxelize_surface(sphere.vertices, sphere.triangles, {41, 42, 26}, grid);
}

TEST(BoundarySampling, PointsOnTheBoundarySpreadOverThreeOrientations) {
  const BinaryMask ball = ball_mask();
  const std::vector<pf::MarkerPoint> points = pf::sample_boundary_points(ball);
  ASSERT_EQ(points.size(), 300u);
  // On the outline of a voxelized sphere: within a voxel of the sphere.
  std::map<std::string, int> per_orientation;
  for (const pf::MarkerPoint& point : points) {
    EXPECT_NEAR(point.position.norm(), 20.0, 2.5) << point.label;
    per_orientation[point.label.substr(0, point.label.find('-'))] += 1;
  }
  ASSERT_EQ(per_orientation.size(), 3u);
  for (const auto& [name, count] : per_orientation) {
    EXPECT_TRUE(name == "axial" || name == "coronal" || name == "sagittal") << name;
    EXPECT_GT(count, 60) << name;
  }
  // Axial slices are the ones across j (along S) on this grid.
  EXPECT_EQ(points.front().label.rfind("sagittal-i", 0), 0u) << points.front().label;
  for (const pf::MarkerPoint& point : points) {
    if (point.label.rfind("axial", 0) == 0) {
      EXPECT_EQ(point.label.rfind("axial-j", 0), 0u) << point.label;
    }
  }
}

TEST(BoundarySampling, PointsLieOnTheMaskBoundaryAndAreEvenlySpaced) {
  const BinaryMask ball = ball_mask();
  pf::BoundarySamplingOptions options;
  options.max_points = 120;
  options.slices_per_orientation = 3;
  const std::vector<pf::MarkerPoint> points = pf::sample_boundary_points(ball, options);
  ASSERT_EQ(points.size(), 120u);
  // On the boundary: the 8 voxel centres around each point are neither all inside nor all
  // outside.
  const Eigen::Matrix4d lps_to_voxel = ball.voxel_to_lps.inverse();
  for (const pf::MarkerPoint& point : points) {
    const Eigen::Vector3d ijk = (lps_to_voxel * point.position.homogeneous()).head<3>();
    int inside = 0;
    for (int corner = 0; corner < 8; ++corner) {
      int index[3];
      for (int axis = 0; axis < 3; ++axis)
        index[axis] = static_cast<int>(corner & (1 << axis) ? std::ceil(ijk[axis] - 1e-9)
                                                            : std::floor(ijk[axis] + 1e-9));
      inside += ball.inside[index[0] + ball.size[0] * (index[1] + ball.size[1] * index[2])];
    }
    EXPECT_GT(inside, 0) << point.label;
    EXPECT_LT(inside, 8) << point.label;
  }
  // Neighbours on one outline are about one spacing apart: 9 outlines of about 2 pi 20 mm.
  int pairs = 0;
  for (std::size_t p = 1; p < points.size(); ++p) {
    const std::string& a = points[p - 1].label;
    const std::string& b = points[p].label;
    if (a.substr(0, a.rfind('-')) != b.substr(0, b.rfind('-'))) continue;
    const double gap = (points[p].position - points[p - 1].position).norm();
    EXPECT_GT(gap, 5.0) << a << " " << b;
    EXPECT_LT(gap, 14.0) << a << " " << b;
    ++pairs;
  }
  EXPECT_GT(pairs, 100);
}

TEST(BoundarySampling, DeterministicAndClearErrors) {
  const BinaryMask ball = ball_mask();
  const std::vector<pf::MarkerPoint> first = pf::sample_boundary_points(ball);
  const std::vector<pf::MarkerPoint> second = pf::sample_boundary_points(ball);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t p = 0; p < first.size(); ++p) {
    EXPECT_EQ(first[p].label, second[p].label);
    EXPECT_EQ(first[p].position, second[p].position);
  }
  BinaryMask empty = ball;
  std::fill(empty.inside.begin(), empty.inside.end(), 0);
  EXPECT_THROW(pf::sample_boundary_points(empty), std::invalid_argument);
  pf::BoundarySamplingOptions none;
  none.max_points = 0;
  EXPECT_THROW(pf::sample_boundary_points(ball, none), std::invalid_argument);
}

}  // namespace
