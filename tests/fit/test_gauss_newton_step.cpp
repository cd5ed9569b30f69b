// Finite-difference checks of the Gauss–Newton linearization (paper Eq. 10–12): J = dx/ds from
// re-solved equilibria, Z = R J, the objective gradient L² s + Zᵀ r̂, and that the Woodbury step
// is a descent direction of the objective along the equilibrium.
#include "core/fem/equilibrium_solver.h"
#include "core/fem/plastic_strain.h"
#include "core/fit/fit_markers.h"
#include "core/fit/gauss_newton_step.h"
#include "core/fit/plastic_laplacian.h"
#include "core/meshing/box_tet_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace pf {
namespace {

class GaussNewtonStepTest : public ::testing::Test {
 protected:
  GaussNewtonStepTest()
      : mesh_(box_tet_mesh({4, 2, 2}, Eigen::Vector3d(0, -5, -5), Eigen::Vector3d(40, 5, 5))),
        model_(mesh_.vertices, mesh_.tets, StableNeoHookean::from_youngs_modulus(1.0, 0.45)),
        laplacian_(plastic_strain_laplacian(mesh_.tets)),
        woodbury_(tet_adjacency_laplacian(mesh_.tets)) {
    std::vector<AttachmentSpring> springs;
    for (Eigen::Index v = 0; v < mesh_.vertices.rows(); ++v) {
      const Eigen::Vector3d p = mesh_.vertices.row(v);
      if (p.x() > 0 && p.x() < 40) continue;
      AttachmentSpring spring;
      spring.point.tet = tet_of_vertex(static_cast<int>(v), spring.point.weights);
      // The far end is pulled along and sideways: a bent, stretched equilibrium.
      spring.target = p + (p.x() > 0 ? Eigen::Vector3d(4, 0, 3) : Eigen::Vector3d::Zero());
      spring.stiffness = 10.0;
      springs.push_back(spring);
    }
    EquilibriumSettings tight;
    tight.relative_tolerance = 1e-13;
    solver_ = std::make_unique<EquilibriumSolver>(model_, springs, std::vector<int>{}, tight);
    s_ = identity_plastic_strains(model_.tet_count());
    for (int t = 0; t < model_.tet_count(); ++t) {
      const double c = centroid(t).x() / 40.0;
      s_(6 * t + 0) += 0.2 * std::sin(M_PI * c);
      s_(6 * t + 1) += 0.05 * c;
      s_(6 * t + 3) -= 0.1 * c;
    }
    x_ = equilibrium(s_);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    direction_ = Eigen::VectorXd::NullaryExpr(s_.size(), [&] { return unit(random); });
    std::uniform_int_distribution<int> tet(0, model_.tet_count() - 1);
    for (int k = 0; k < 8; ++k) {
      MarkerTerm term;
      term.point.tet = tet(random);
      term.point.weights = Eigen::Vector4d(0.1, 0.2, 0.3, 0.4);
      term.target = material_point_position(term.point, mesh_.tets, x_) +
                    Eigen::Vector3d(unit(random), unit(random), unit(random));
      term.weight = 1e3;
      // Half of them like ICP markers: only the distance along a fixed direction counts.
      if (k % 2) term.normal = Eigen::Vector3d(unit(random), unit(random), 1.0).normalized();
      terms_.push_back(term);
    }
  }

  Eigen::Vector3d centroid(int t) const {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int a = 0; a < 4; ++a) c += 0.25 * mesh_.vertices.row(mesh_.tets(t, a)).transpose();
    return c;
  }

  int tet_of_vertex(int v, Eigen::Vector4d& weights) const {
    for (Eigen::Index t = 0; t < mesh_.tets.rows(); ++t)
      for (int a = 0; a < 4; ++a)
        if (mesh_.tets(t, a) == v) {
          weights = Eigen::Vector4d::Unit(a);
          return static_cast<int>(t);
        }
    return -1;
  }

  Eigen::VectorXd equilibrium(const Eigen::VectorXd& s) const {
    const EquilibriumResult r = solver_->solve(s, x_.size() ? x_ : model_.rest_positions());
    EXPECT_TRUE(r.converged) << r.reason;
    return r.x;
  }

  double objective(const Eigen::VectorXd& s) const {
    return 0.5 * (laplacian_ * s).squaredNorm() + marker_energy(terms_, mesh_.tets, equilibrium(s));
  }

  Mesh mesh_;
  ElasticModel model_;
  SparseMatrixd laplacian_;
  WoodburySolver woodbury_;
  std::unique_ptr<EquilibriumSolver> solver_;
  Eigen::VectorXd s_, x_, direction_;
  std::vector<MarkerTerm> terms_;
};

TEST_F(GaussNewtonStepTest, JacobianAndMarkerRowsMatchReSolvedEquilibria) {
  EquilibriumLinearization linearization(*solver_);
  ASSERT_TRUE(linearization.linearize(x_, s_));
  const double eps = 1e-4;
  const Eigen::VectorXd fd =
      (equilibrium(s_ + eps * direction_) - equilibrium(s_ - eps * direction_)) / (2 * eps);
  const Eigen::VectorXd jd = linearization.shape_change(direction_);
  const double j_error = (jd - fd).norm() / fd.norm();
  std::printf("|J ds| = %.3g mm, relative error against re-solved equilibria %.2e\n", fd.norm(),
              j_error);
  EXPECT_LT(j_error, 1e-6);

  const SparseMatrixd rows = scaled_marker_rows(terms_, mesh_.tets, model_.vertex_count());
  const Eigen::MatrixXd z = linearization.marker_jacobian(rows);
  const Eigen::VectorXd z_fd = rows * fd;
  const double z_error = (z * direction_ - z_fd).norm() / z_fd.norm();
  std::printf("Z ds relative error %.2e\n", z_error);
  EXPECT_LT(z_error, 1e-6);

  // Z U: the same rows for the six uniform fields.
  Eigen::MatrixXd uniform = Eigen::MatrixXd::Zero(s_.size(), 6);
  for (int t = 0; t < model_.tet_count(); ++t) uniform.block<6, 6>(6 * t, 0).setIdentity();
  EXPECT_LT((linearization.uniform_marker_jacobian(rows) - z * uniform).norm(),
            1e-10 * (z * uniform).norm());
}

TEST_F(GaussNewtonStepTest, GradientMatchesFiniteDifferencesAndTheStepDescends) {
  EquilibriumLinearization linearization(*solver_);
  ASSERT_TRUE(linearization.linearize(x_, s_));
  const SparseMatrixd rows = scaled_marker_rows(terms_, mesh_.tets, model_.vertex_count());
  const Eigen::VectorXd residuals = scaled_marker_residuals(terms_, mesh_.tets, x_);
  Eigen::MatrixXd z = linearization.marker_jacobian(rows);
  const Eigen::VectorXd gradient = objective_gradient(woodbury_, z, s_, residuals);
  const double eps = 1e-4;
  const double slope_fd =
      (objective(s_ + eps * direction_) - objective(s_ - eps * direction_)) / (2 * eps);
  const double slope = gradient.dot(direction_);
  std::printf("directional derivative %.6g, finite differences %.6g\n", slope, slope_fd);
  EXPECT_NEAR(slope, slope_fd, 1e-6 * std::abs(slope_fd));

  const GaussNewtonDirection step = gauss_newton_direction(woodbury_, std::move(z), s_, residuals);
  EXPECT_LT(step.relative_residual, 1e-8);
  EXPECT_LT(gradient.dot(step.ds), 0.0);
  const double f0 = objective(s_);
  EXPECT_LT(objective(s_ + 1e-3 * step.ds), f0);
  const double f1 = objective(s_ + 0.1 * step.ds);
  std::printf("objective %.6g -> %.6g after a tenth of the step\n", f0, f1);
  EXPECT_LT(f1, f0);
}

}  // namespace
}  // namespace pf
