// The markers' own frame (core/fit/marker_frame.h): it moves with rigidly moved points, so their
// snapped coordinates in it are the same bit for bit, whatever the motion.
#include "core/fit/marker_frame.h"
#include "core/geometry/rigid_motion.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace pf {
namespace {

// Points on an egg-like, lopsided surface (distinct principal axes and third moments), in mm.
std::vector<Eigen::Vector3d> lopsided_points(int count) {
  std::mt19937 random(17);
  std::normal_distribution<double> normal;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) {
    Eigen::Vector3d u(normal(random), normal(random), normal(random));
    u.normalize();
    points.emplace_back(60 * u.x() + 8 * u.x() * u.x(), 35 * u.y() + 5 * u.y() * u.y(),
                        20 * u.z() + 4 * u.z() * u.z());
    points.back() += Eigen::Vector3d(120, -40, 75);
  }
  return points;
}

RigidMotion motion(double radians, const Eigen::Vector3d& axis, const Eigen::Vector3d& t) {
  return {Eigen::AngleAxisd(radians, axis.normalized()).toRotationMatrix(), t};
}

std::vector<Eigen::Vector3d> snapped_in_frame(const std::vector<Eigen::Vector3d>& points) {
  const RigidMotion to_frame = principal_frame(points).inverse();
  std::vector<Eigen::Vector3d> snapped;
  for (const Eigen::Vector3d& p : points)
    snapped.push_back(snapped_to_marker_grid(to_frame.apply(p)));
  return snapped;
}

TEST(MarkerFrame, MovesWithThePointsAndGivesTheSameSnappedCoordinates) {
  const std::vector<Eigen::Vector3d> points = lopsided_points(400);
  const RigidMotion frame = principal_frame(points);
  EXPECT_NEAR(frame.rotation.determinant(), 1.0, 1e-12);
  EXPECT_LT((frame.rotation.transpose() * frame.rotation - Eigen::Matrix3d::Identity()).norm(),
            1e-12);
  const std::vector<Eigen::Vector3d> reference = snapped_in_frame(points);
  for (const RigidMotion& m :
       {motion(1.1, {-1, 3, 2}, {-250, 80, 35}), motion(3.0, {0, 0, 1}, {0.5, 0, 0}),
        motion(2.2, {1, 1, -4}, {1e3, -2e3, 7})}) {
    std::vector<Eigen::Vector3d> moved;
    for (const Eigen::Vector3d& p : points) moved.push_back(m.apply(p));
    const RigidMotion moved_frame = principal_frame(moved);
    EXPECT_LT((moved_frame.rotation - m.rotation * frame.rotation).norm(), 1e-12);
    EXPECT_LT((moved_frame.translation - m.apply(frame.translation)).norm(), 1e-10);
    const std::vector<Eigen::Vector3d> snapped = snapped_in_frame(moved);
    int differing = 0;
    for (std::size_t i = 0; i < points.size(); ++i) differing += snapped[i] != reference[i];
    EXPECT_EQ(differing, 0);
  }
}

TEST(MarkerFrame, SnapsToTheGridAndOnlyByHalfItsSpacing) {
  const Eigen::Vector3d p(12.3456789012345, -0.000000123, 250.0 / 3.0);
  const Eigen::Vector3d q = snapped_to_marker_grid(p);
  EXPECT_LE((q - p).cwiseAbs().maxCoeff(), 0.5 * kMarkerFrameGrid);
  EXPECT_EQ(snapped_to_marker_grid(q), q);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(std::fmod(q(i), kMarkerFrameGrid), 0.0);
}

TEST(MarkerFrame, RefusesNoPointsOrNonFiniteOnes) {
  EXPECT_THROW(principal_frame({}), std::invalid_argument);
  EXPECT_THROW(principal_frame({Eigen::Vector3d(1, 2, NAN)}), std::invalid_argument);
}

}  // namespace
}  // namespace pf
