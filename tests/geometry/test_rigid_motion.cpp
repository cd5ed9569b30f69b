// Rigid motions and their weighted least-squares fit (Kabsch), the (R, t) step of un-attached
// fits: known motions are recovered to round-off in mm, zero weights ignore outliers, mirrored
// points still give a proper rotation, and with noise no nearby motion fits better.
#include "core/geometry/rigid_motion.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace pf {
namespace {

RigidMotion scan_motion() {
  RigidMotion m;
  m.rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  m.translation = Eigen::Vector3d(12.0, -40.0, 7.5);
  return m;
}

// Points of a 60 x 40 x 30 mm organ-sized cloud (not coplanar, so the rotation is fixed).
std::vector<Eigen::Vector3d> cloud(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-0.5, 0.5);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i)
    points.emplace_back(60.0 * unit(rng) + 100.0, 40.0 * unit(rng) - 20.0, 30.0 * unit(rng));
  return points;
}

std::vector<Eigen::Vector3d> moved(const RigidMotion& m, const std::vector<Eigen::Vector3d>& p) {
  std::vector<Eigen::Vector3d> q;
  for (const Eigen::Vector3d& v : p) q.push_back(m.apply(v));
  return q;
}

double weighted_misfit(const RigidMotion& m, const std::vector<Eigen::Vector3d>& from,
                       const std::vector<Eigen::Vector3d>& to, const std::vector<double>& w) {
  double sum = 0.0;
  for (std::size_t i = 0; i < from.size(); ++i)
    sum += w[i] * (m.apply(from[i]) - to[i]).squaredNorm();
  return sum;
}

void expect_same_motion(const RigidMotion& a, const RigidMotion& b, double tolerance) {
  EXPECT_LT((a.rotation - b.rotation).norm(), tolerance);
  EXPECT_LT((a.translation - b.translation).norm(), tolerance);
}

TEST(RigidMotion, AppliesRotationThenTranslationInMillimetres) {
  RigidMotion m;
  m.rotation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  m.translation = Eigen::Vector3d(10.0, 0.0, -5.0);
  // (20, 0, 3) turns to (0, 20, 3), then moves to (10, 20, -2).
  EXPECT_LT((m.apply(Eigen::Vector3d(20, 0, 3)) - Eigen::Vector3d(10, 20, -2)).norm(), 1e-12);
  EXPECT_NEAR(m.angle(), M_PI / 2, 1e-12);
  EXPECT_NEAR(RigidMotion{}.angle(), 0.0, 1e-15);
}

TEST(RigidMotion, PositionVectorMovesEveryVertexLikeThePointForm) {
  const RigidMotion m = scan_motion();
  const std::vector<Eigen::Vector3d> p = cloud(7, 1);
  Eigen::VectorXd x(3 * p.size());
  for (std::size_t v = 0; v < p.size(); ++v) x.segment<3>(3 * v) = p[v];
  const Eigen::VectorXd y = m.apply(x);
  ASSERT_EQ(y.size(), x.size());
  for (std::size_t v = 0; v < p.size(); ++v)
    EXPECT_LT((y.segment<3>(3 * v) - m.apply(p[v])).norm(), 1e-12);
}

TEST(RigidMotion, InverseAndCompositionUndoAndChainMotions) {
  const RigidMotion m = scan_motion();
  RigidMotion second;
  second.rotation = Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitX()).toRotationMatrix();
  second.translation = Eigen::Vector3d(-3.0, 8.0, 1.0);
  for (const Eigen::Vector3d& p : cloud(20, 2)) {
    EXPECT_LT((m.inverse().apply(m.apply(p)) - p).norm(), 1e-11);
    EXPECT_LT((m.apply(m.inverse().apply(p)) - p).norm(), 1e-11);
    EXPECT_LT((second.after(m).apply(p) - second.apply(m.apply(p))).norm(), 1e-11);
  }
  expect_same_motion(m.after(m.inverse()), RigidMotion{}, 1e-12);
}

TEST(BestRigidMotion, RecoversAKnownMotion) {
  const std::vector<Eigen::Vector3d> from = cloud(30, 3);
  const RigidMotion truth = scan_motion();
  const RigidMotion fitted =
      best_rigid_motion(from, moved(truth, from), std::vector<double>(from.size(), 1.0));
  expect_same_motion(fitted, truth, 1e-10);
  EXPECT_NEAR(fitted.rotation.determinant(), 1.0, 1e-12);
}

TEST(BestRigidMotion, ZeroWeightsIgnoreOutliers) {
  std::vector<Eigen::Vector3d> from = cloud(12, 4);
  const RigidMotion truth = scan_motion();
  std::vector<Eigen::Vector3d> to = moved(truth, from);
  std::vector<double> weights(from.size(), 2.5);
  to[0] += Eigen::Vector3d(50.0, -30.0, 80.0);  // a mis-clicked marker, switched off
  weights[0] = 0.0;
  expect_same_motion(best_rigid_motion(from, to, weights), truth, 1e-10);
  // With its weight it pulls the fit away.
  weights[0] = 2.5;
  EXPECT_GT((best_rigid_motion(from, to, weights).translation - truth.translation).norm(), 1.0);
}

TEST(BestRigidMotion, MirroredPointsStillGiveAProperRotation) {
  const std::vector<Eigen::Vector3d> from = cloud(15, 5);
  std::vector<Eigen::Vector3d> to = from;
  for (Eigen::Vector3d& p : to) p.x() = -p.x();  // a left-right flip no rotation reproduces
  const std::vector<double> weights(from.size(), 1.0);
  const RigidMotion fitted = best_rigid_motion(from, to, weights);
  EXPECT_NEAR(fitted.rotation.determinant(), 1.0, 1e-12);
  EXPECT_LT((fitted.rotation.transpose() * fitted.rotation - Eigen::Matrix3d::Identity()).norm(),
            1e-12);
  EXPECT_GT(weighted_misfit(fitted, from, to, weights), 1.0);
}

// With noise there is no exact answer: every small rotation or translation of the fitted motion
// raises the weighted misfit.
TEST(BestRigidMotion, NoNearbyMotionFitsNoisyPointsBetter) {
  const std::vector<Eigen::Vector3d> from = cloud(40, 6);
  std::vector<Eigen::Vector3d> to = moved(scan_motion(), from);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.5);  // mm
  std::uniform_real_distribution<double> weight(0.2, 3.0);
  std::vector<double> weights;
  for (Eigen::Vector3d& p : to) {
    p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    weights.push_back(weight(rng));
  }
  const RigidMotion fitted = best_rigid_motion(from, to, weights);
  const double best = weighted_misfit(fitted, from, to, weights);
  for (int axis = 0; axis < 3; ++axis) {
    for (const double step : {-1e-3, 1e-3}) {
      RigidMotion turned = fitted;
      turned.rotation =
          Eigen::AngleAxisd(step, Eigen::Vector3d::Unit(axis)).toRotationMatrix() * fitted.rotation;
      // Turn about the targets' weighted centroid, so the translation need not follow.
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      double total = 0.0;
      for (std::size_t i = 0; i < to.size(); ++i) {
        centroid += weights[i] * to[i];
        total += weights[i];
      }
      centroid /= total;
      turned.translation = centroid + (turned.rotation * fitted.rotation.transpose()) *
                                          (fitted.translation - centroid);
      EXPECT_GT(weighted_misfit(turned, from, to, weights), best);
      RigidMotion shifted = fitted;
      shifted.translation(axis) += 10.0 * step;
      EXPECT_GT(weighted_misfit(shifted, from, to, weights), best);
    }
  }
}

TEST(BestRigidMotion, RejectsInputThatDefinesNoFit) {
  const std::vector<Eigen::Vector3d> p = cloud(4, 8);
  const std::vector<double> ones(4, 1.0);
  EXPECT_THROW(best_rigid_motion(p, cloud(3, 9), ones), std::invalid_argument);
  EXPECT_THROW(best_rigid_motion(p, p, std::vector<double>(3, 1.0)), std::invalid_argument);
  EXPECT_THROW(best_rigid_motion(p, p, std::vector<double>(4, 0.0)), std::invalid_argument);
  EXPECT_THROW(best_rigid_motion(p, p, {1.0, -1.0, 1.0, 1.0}), std::invalid_argument);
  std::vector<Eigen::Vector3d> bad = p;
  bad[2].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(best_rigid_motion(p, bad, ones), std::invalid_argument);
  EXPECT_THROW(best_rigid_motion(p, p, {1.0, std::numeric_limits<double>::infinity(), 1.0, 1.0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace pf
