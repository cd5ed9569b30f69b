// The gauge of un-attached fits (paper §3.6, Eq. 19–20, Singular Lemma (ii), Nullspace Lemma):
// finite-difference checks of the constraint Jacobian, the nullspace of K at an equilibrium,
// the bordered system against a dense solve, J in the gauge against re-solved equilibria, and
// the closed-form rigid motions (into the gauge, and the (R, t) step).
#include "core/fem/equilibrium_solver.h"
#include "core/fem/plastic_strain.h"
#include "core/fem/rigid_pin.h"
#include "core/fit/fit_markers.h"
#include "core/fit/gauss_newton_step.h"
#include "core/fit/rigid_gauge.h"
#include "core/geometry/rigid_motion.h"
#include "core/meshing/box_tet_mesh.h"

#include <Eigen/Geometry>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace pf {
namespace {

Eigen::Matrix3d rotation_about(const Eigen::Vector3d& axis, double degrees) {
  return Eigen::AngleAxisd(degrees * M_PI / 180.0, axis.normalized()).toRotationMatrix();
}

class RigidGaugeTest : public ::testing::Test {
 protected:
  RigidGaugeTest()
      : mesh_(box_tet_mesh({4, 2, 2}, Eigen::Vector3d(0, -5, -5), Eigen::Vector3d(40, 5, 5))),
        model_(mesh_.vertices, mesh_.tets, StableNeoHookean::from_youngs_modulus(1.0, 0.45)) {
    EquilibriumSettings tight;
    tight.relative_tolerance = 1e-13;
    solver_ = std::make_unique<EquilibriumSolver>(model_, std::vector<AttachmentSpring>{},
                                                  three_two_one_pinned_coordinates(mesh_.vertices),
                                                  tight);
    // A non-uniform plastic strain: the free equilibrium is bent and twisted.
    s_ = identity_plastic_strains(model_.tet_count());
    for (int t = 0; t < model_.tet_count(); ++t) {
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (int a = 0; a < 4; ++a) c += 0.25 * mesh_.vertices.row(mesh_.tets(t, a)).transpose();
      const double u = c.x() / 40.0;
      s_(6 * t + 0) += 0.3 * std::sin(M_PI * u) + 0.02 * c.y();
      s_(6 * t + 1) += 0.1 * u;
      s_(6 * t + 5) -= 0.15 * u * u;
    }
    std::mt19937 random(7);
    std::uniform_int_distribution<int> tet(0, model_.tet_count() - 1);
    std::uniform_real_distribution<double> unit(0.05, 1.0);
    for (int k = 0; k < 12; ++k) {
      MaterialPoint p;
      p.tet = tet(random);
      p.weights = Eigen::Vector4d(unit(random), unit(random), unit(random), unit(random));
      p.weights /= p.weights.sum();
      points_.push_back(p);
    }
    gauge_ = std::make_unique<RigidGauge>(points_, mesh_.tets, model_.rest_positions());
    frame_.rotation = rotation_about({1, 2, 3}, 25);
    frame_.translation = Eigen::Vector3d(5, -3, 1);
    x_ = equilibrium(s_);
    std::uniform_real_distribution<double> symmetric(-1.0, 1.0);
    direction_ = Eigen::VectorXd::NullaryExpr(s_.size(), [&] { return 0.1 * symmetric(random); });
  }

  Eigen::VectorXd equilibrium(const Eigen::VectorXd& s) const {
    const EquilibriumResult r = solver_->solve(s, model_.rest_positions());
    EXPECT_TRUE(r.converged) << r.reason;
    return gauge_->motion_into(r.x, frame_).apply(r.x);
  }

  Mesh mesh_;
  ElasticModel model_;
  std::unique_ptr<EquilibriumSolver> solver_;
  std::vector<MaterialPoint> points_;
  std::unique_ptr<RigidGauge> gauge_;
  RigidFrame frame_;
  Eigen::VectorXd s_, x_, direction_;
};

TEST_F(RigidGaugeTest, EquilibriaAreInTheGaugeOfTheFrame) {
  EXPECT_LT(gauge_->constraints(x_, frame_).norm(), 1e-12 * model_.size());
  const RigidFrame f = gauge_->frame_of(x_);
  EXPECT_LT((f.rotation - frame_.rotation).norm(), 1e-12);
  EXPECT_LT((f.translation - frame_.translation).norm(), 1e-12 * model_.size());
  // Any rigid motion of the shape goes back to the same point of the gauge.
  RigidMotion m;
  m.rotation = rotation_about({-2, 1, 0.5}, 70);
  m.translation = Eigen::Vector3d(-40, 12, 3);
  const Eigen::VectorXd moved = m.apply(x_);
  const Eigen::VectorXd back = gauge_->motion_into(moved, frame_).apply(moved);
  EXPECT_LT((back - x_).cwiseAbs().maxCoeff(), 1e-12 * model_.size());
}

TEST_F(RigidGaugeTest, ConstraintJacobianMatchesFiniteDifferences) {
  // Away from the gauge (a rotated, perturbed shape), where c and its Jacobian are general.
  RigidMotion m;
  m.rotation = rotation_about({0, 1, 1}, 15);
  Eigen::VectorXd x = m.apply(x_);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-0.5, 0.5);
  for (Eigen::Index i = 0; i < x.size(); ++i) x(i) += unit(random);
  const Eigen::MatrixXd G = Eigen::MatrixXd(gauge_->constraint_jacobian(x, frame_));
  const double h = 1e-5;
  Eigen::MatrixXd fd(6, x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    Eigen::VectorXd plus = x, minus = x;
    plus(i) += h;
    minus(i) -= h;
    fd.col(i) = (gauge_->constraints(plus, frame_) - gauge_->constraints(minus, frame_)) / (2 * h);
  }
  const double error = (G - fd).norm() / fd.norm();
  std::printf("constraint Jacobian relative error against finite differences %.2e\n", error);
  EXPECT_LT(error, 1e-7);
}

TEST_F(RigidGaugeTest, NullspaceIsTheKernelOfTheStiffnessAtEquilibrium) {
  const Eigen::MatrixXd K = Eigen::MatrixXd(solver_->total_hessian(x_, s_));
  const Eigen::MatrixXd N = gauge_->nullspace(x_);
  const double relative = (K * N).norm() / (K.norm() * N.norm());
  std::printf("|K N| / (|K| |N|) = %.2e\n", relative);
  EXPECT_LT(relative, 1e-10);
  // Exactly 6: the seventh smallest eigenvalue is far from zero.
  const Eigen::VectorXd lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K).eigenvalues();
  EXPECT_LT(std::abs(lambda(5)), 1e-9 * lambda.cwiseAbs().maxCoeff());
  EXPECT_GT(lambda(6), 1e-6 * lambda.cwiseAbs().maxCoeff());
}

TEST_F(RigidGaugeTest, GaugeProjectionSolvesTheBorderedSystem) {
  EquilibriumLinearization linearization(*solver_);
  ASSERT_TRUE(linearization.linearize(x_, s_));
  const GaugeProjection projection(gauge_->constraint_jacobian(x_, frame_), gauge_->nullspace(x_));
  const Eigen::VectorXd ours = projection.apply(linearization.shape_change(direction_));

  // The bordered system of the Singular Lemma (ii) with G in place of Ψᵀ, solved densely:
  // [K Gᵀ; G 0] [dx; λ] = [−D ds; 0].
  const Eigen::Index n = x_.size();
  const Eigen::MatrixXd K = Eigen::MatrixXd(solver_->total_hessian(x_, s_));
  const Eigen::MatrixXd G = Eigen::MatrixXd(projection.constraint_jacobian());
  Eigen::MatrixXd bordered = Eigen::MatrixXd::Zero(n + 6, n + 6);
  bordered.topLeftCorner(n, n) = K;
  bordered.topRightCorner(n, 6) = G.transpose();
  bordered.bottomLeftCorner(6, n) = G;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + 6);
  rhs.head(n) = -(model_.gradient_plastic_derivative(x_, s_) * direction_);
  const Eigen::VectorXd dense = bordered.fullPivLu().solve(rhs);
  const double error = (ours - dense.head(n)).norm() / dense.head(n).norm();
  std::printf("bordered solve: relative difference to the dense solve %.2e, |lambda| %.2e\n", error,
              dense.tail(6).norm());
  EXPECT_LT(error, 1e-8);
  EXPECT_LT(dense.tail(6).norm(), 1e-8 * rhs.norm());  // the right-hand side is in R(K)
  EXPECT_LT((G * ours).norm(), 1e-12 * ours.norm());
}

TEST_F(RigidGaugeTest, JacobianInTheGaugeMatchesReSolvedEquilibria) {
  EquilibriumLinearization linearization(*solver_);
  ASSERT_TRUE(linearization.linearize(x_, s_));
  const GaugeProjection projection(gauge_->constraint_jacobian(x_, frame_), gauge_->nullspace(x_));
  const double eps = 1e-4;
  const Eigen::VectorXd fd =
      (equilibrium(s_ + eps * direction_) - equilibrium(s_ - eps * direction_)) / (2 * eps);
  const Eigen::VectorXd pinned = linearization.shape_change(direction_);
  const Eigen::VectorXd gauged = projection.apply(pinned);
  const double error = (gauged - fd).norm() / fd.norm();
  const double drift = (pinned - fd).norm() / fd.norm();
  std::printf("J ds in the gauge: relative error %.2e; without the projection %.2e\n", error,
              drift);
  EXPECT_LT(error, 1e-6);
  EXPECT_GT(drift, 1e-2);  // the pinned solution is another one, rigidly off

  // Z = R J in the gauge from the pinned solves plus G J_pinned (the fit's path).
  std::vector<MarkerTerm> terms;
  for (std::size_t k = 0; k < points_.size(); ++k) {
    MarkerTerm term;
    term.point = points_[k];
    term.weight = 100.0;
    if (k % 2) term.normal = Eigen::Vector3d(1, -1, 2).normalized();
    terms.push_back(term);
  }
  const SparseMatrixd rows = scaled_marker_rows(terms, mesh_.tets, model_.vertex_count());
  Eigen::MatrixXd z = linearization.marker_jacobian(rows);
  projection.correct_rows(rows, linearization.marker_jacobian(projection.constraint_jacobian()), z);
  const double z_error = (z * direction_ - rows * fd).norm() / (rows * fd).norm();
  std::printf("Z ds in the gauge: relative error %.2e\n", z_error);
  EXPECT_LT(z_error, 1e-6);
  Eigen::MatrixXd zu = linearization.uniform_marker_jacobian(rows);
  projection.correct_rows(
      rows, linearization.uniform_marker_jacobian(projection.constraint_jacobian()), zu);
  Eigen::MatrixXd uniform = Eigen::MatrixXd::Zero(s_.size(), 6);
  for (int t = 0; t < model_.tet_count(); ++t) uniform.block<6, 6>(6 * t, 0).setIdentity();
  EXPECT_LT((zu - z * uniform).norm(), 1e-10 * (z * uniform).norm());
}

TEST(RigidGauge, RefusesTooFewOrCoplanarPoints) {
  const Mesh mesh = box_tet_mesh({2, 2, 2}, Eigen::Vector3d::Zero(), Eigen::Vector3d(10, 10, 10));
  const Eigen::VectorXd rest = as_position_vector(mesh.vertices);
  const auto vertex_point = [&](int v) {
    for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
      for (int a = 0; a < 4; ++a)
        if (mesh.tets(t, a) == v)
          return MaterialPoint{static_cast<int>(t), Eigen::Vector4d::Unit(a)};
    return MaterialPoint{};
  };
  std::vector<MaterialPoint> bottom;  // every vertex with z = 0
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v)
    if (mesh.vertices(v, 2) == 0.0) bottom.push_back(vertex_point(static_cast<int>(v)));
  try {
    RigidGauge(bottom, mesh.tets, rest);
    FAIL() << "coplanar points accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lie on one plane"), std::string::npos) << e.what();
  }
  const std::vector<MaterialPoint> three(bottom.begin(), bottom.begin() + 3);
  try {
    RigidGauge(three, mesh.tets, rest);
    FAIL() << "three points accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("too few"), std::string::npos) << e.what();
  }
  std::vector<MaterialPoint> off_plane = bottom;
  off_plane.push_back(vertex_point(static_cast<int>(mesh.vertices.rows()) - 1));
  EXPECT_NO_THROW(RigidGauge(off_plane, mesh.tets, rest));
}

TEST(RigidMotion, RecoversAKnownMotionWithWeights) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(-10.0, 10.0);
  RigidMotion truth;
  truth.rotation = rotation_about({3, -1, 2}, 130);
  truth.translation = Eigen::Vector3d(4, 50, -7);
  std::vector<Eigen::Vector3d> from, to;
  std::vector<double> weights;
  for (int i = 0; i < 20; ++i) {
    from.emplace_back(unit(random), unit(random), unit(random));
    to.push_back(truth.apply(from.back()));
    weights.push_back(1.0 + i);
  }
  // An outlier with zero weight changes nothing.
  from.emplace_back(0, 0, 0);
  to.emplace_back(1000, 0, 0);
  weights.push_back(0.0);
  const RigidMotion fit = best_rigid_motion(from, to, weights);
  EXPECT_LT((fit.rotation - truth.rotation).norm(), 1e-12);
  EXPECT_LT((fit.translation - truth.translation).norm(), 1e-10);
  EXPECT_NEAR(fit.angle(), 130.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(fit.rotation.determinant(), 1.0, 1e-12);
  EXPECT_THROW(best_rigid_motion(from, to, std::vector<double>(from.size(), 0.0)),
               std::invalid_argument);
}

}  // namespace
}  // namespace pf
