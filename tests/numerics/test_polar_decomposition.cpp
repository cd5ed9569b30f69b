// Polar decomposition F = R S, its analytic first/second derivatives against central finite
// differences, and the 3-equation rotation constraint of un-attached fits.
#include "core/numerics/polar_decomposition.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using pf::polar_decomposition;
using pf::polar_derivatives;
using pf::polar_rotation_constraint;

Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  const Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q.normalized().toRotationMatrix();
}

Eigen::Matrix3d with_stretches(std::mt19937& rng, const Eigen::Vector3d& stretches) {
  return random_rotation(rng) * stretches.asDiagonal() * random_rotation(rng);
}

// General, near-rotation, exact rotation (repeated singular values) and strongly anisotropic.
std::vector<Eigen::Matrix3d> test_matrices() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<Eigen::Matrix3d> matrices;
  for (int k = 0; k < 4; ++k) {
    Eigen::Matrix3d F = Eigen::Matrix3d::NullaryExpr([&] { return uniform(rng); });
    if (F.determinant() < 0.0) F.col(0) *= -1.0;
    matrices.push_back(F);
  }
  const Eigen::Matrix3d small = Eigen::Matrix3d::NullaryExpr([&] { return 1e-4 * uniform(rng); });
  matrices.push_back(random_rotation(rng) * (Eigen::Matrix3d::Identity() + small));
  matrices.push_back(random_rotation(rng));
  matrices.push_back(with_stretches(rng, Eigen::Vector3d(0.2, 1.0, 6.0)));
  matrices.push_back(with_stretches(rng, Eigen::Vector3d(40.0, 40.0, 0.5)));  // mm-sized covariance
  return matrices;
}

Eigen::Matrix3d perturbed(const Eigen::Matrix3d& F, int i, double h) {
  Eigen::Matrix3d G = F;
  G(i / 3, i % 3) += h;
  return G;
}

double relative_error(const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& numeric) {
  return (analytic - numeric).norm() / std::max(1.0, numeric.norm());
}

// Central-difference step scaled to F, so cases of different sizes see the same relative step.
double step_for(const Eigen::Matrix3d& F) { return 1e-5 * F.norm(); }

TEST(PolarDecomposition, RotationTimesSymmetricPositiveDefiniteReproducesF) {
  for (const Eigen::Matrix3d& F : test_matrices()) {
    const pf::PolarDecomposition p = polar_decomposition(F);
    EXPECT_LT((p.R.transpose() * p.R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(p.R.determinant(), 1.0, 1e-12);
    EXPECT_LT((p.R * p.S - F).norm(), 1e-12 * F.norm());
    EXPECT_LT((p.S - p.S.transpose()).norm(), 1e-12 * F.norm());
    const Eigen::Vector3d eigenvalues =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(p.S).eigenvalues();
    EXPECT_GT(eigenvalues.minCoeff(), 0.0);
  }
}

TEST(PolarDecomposition, MatchesTheSingularValueDecomposition) {
  for (const Eigen::Matrix3d& F : test_matrices()) {
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
    EXPECT_LT((polar_decomposition(F).R - R).norm(), 1e-11);
  }
}

TEST(PolarDecomposition, FirstDerivativesMatchCentralDifferences) {
  for (const Eigen::Matrix3d& F : test_matrices()) {
    const pf::PolarDerivatives d = polar_derivatives(F);
    const double h = step_for(F);
    for (int i = 0; i < 9; ++i) {
      const Eigen::Matrix3d numeric =
          (polar_decomposition(perturbed(F, i, h)).R - polar_decomposition(perturbed(F, i, -h)).R) /
          (2.0 * h);
      EXPECT_LT(relative_error(d.dR[i], numeric), 1e-6) << "entry " << i << " of\n" << F;
    }
  }
}

TEST(PolarDecomposition, SecondDerivativesMatchCentralDifferencesOfFirst) {
  for (const Eigen::Matrix3d& F : test_matrices()) {
    const pf::PolarDerivatives d = polar_derivatives(F);
    const double h = step_for(F);
    for (int j = 0; j < 9; ++j) {
      const pf::PolarDerivatives plus = polar_derivatives(perturbed(F, j, h));
      const pf::PolarDerivatives minus = polar_derivatives(perturbed(F, j, -h));
      for (int i = 0; i < 9; ++i) {
        const Eigen::Matrix3d numeric = (plus.dR[i] - minus.dR[i]) / (2.0 * h);
        EXPECT_LT(relative_error(d.d2R[9 * i + j], numeric), 1e-6)
            << "entries " << i << ", " << j << " of\n"
            << F;
      }
    }
  }
}

TEST(PolarDecomposition, EntriesAreNumberedRowMajor) {
  const Eigen::Matrix3d F = test_matrices().front();
  const pf::PolarDerivatives d = polar_derivatives(F);
  const double h = step_for(F);
  Eigen::Matrix3d G = F;
  G(0, 1) += h;  // row 0, column 1
  const Eigen::Matrix3d forward = (polar_decomposition(G).R - d.polar.R) / h;
  EXPECT_EQ(pf::polar_entry_index(0, 1), 1);
  EXPECT_LT(relative_error(d.dR[1], forward), 1e-3);
  EXPECT_GT(relative_error(d.dR[3], forward), 1e-2);
}

TEST(PolarRotationConstraint, JacobianAndHessianMatchCentralDifferences) {
  std::mt19937 rng(7);
  for (const Eigen::Matrix3d& F : test_matrices()) {
    const Eigen::Matrix3d R_bar = random_rotation(rng);
    const pf::PolarRotationConstraint c = polar_rotation_constraint(F, R_bar);
    const double h = step_for(F);
    for (int j = 0; j < 9; ++j) {
      const pf::PolarRotationConstraint plus = polar_rotation_constraint(perturbed(F, j, h), R_bar);
      const pf::PolarRotationConstraint minus =
          polar_rotation_constraint(perturbed(F, j, -h), R_bar);
      const Eigen::Vector3d numeric_gradient = (plus.value - minus.value) / (2.0 * h);
      EXPECT_LT(relative_error(c.jacobian.col(j), numeric_gradient), 1e-6) << "entry " << j;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Matrix<double, 1, 9> numeric_row =
            (plus.jacobian.row(k) - minus.jacobian.row(k)) / (2.0 * h);
        EXPECT_LT(relative_error(c.hessian[k].col(j).transpose(), numeric_row), 1e-6)
            << "c_" << k << ", entry " << j;
      }
    }
    for (int k = 0; k < 3; ++k)
      EXPECT_LT((c.hessian[k] - c.hessian[k].transpose()).norm(), 1e-12 * c.hessian[k].norm());
  }
}

TEST(PolarRotationConstraint, VanishesWithFullRankJacobianWhenPolarIsTheTarget) {
  for (const Eigen::Matrix3d& F : test_matrices()) {
    const Eigen::Matrix3d R_bar = polar_decomposition(F).R;
    const pf::PolarRotationConstraint c = polar_rotation_constraint(F, R_bar);
    EXPECT_LT(c.value.norm(), 1e-12);
    const Eigen::Vector3d singular_values =
        Eigen::JacobiSVD<Eigen::Matrix<double, 3, 9>>(c.jacobian).singularValues();
    EXPECT_GT(singular_values(2), 1e-3 * singular_values(0)) << "Jacobian rank < 3 at\n" << F;
    Eigen::FullPivLU<Eigen::Matrix<double, 3, 9>> lu(c.jacobian);
    EXPECT_EQ(lu.rank(), 3);
  }
}

TEST(PolarRotationConstraint, IsNonZeroWhenPolarDiffersFromTheTarget) {
  const Eigen::Matrix3d F = test_matrices().front();
  const Eigen::Matrix3d tilt =
      Eigen::AngleAxisd(0.1, Eigen::Vector3d(1.0, 2.0, 2.0).normalized()).toRotationMatrix();
  const pf::PolarRotationConstraint c =
      polar_rotation_constraint(F, polar_decomposition(F).R * tilt);
  // R_bar^T R = tilt^T: its axial vector is -sin(0.1) times the tilt axis.
  EXPECT_LT((c.value + std::sin(0.1) * Eigen::Vector3d(1.0, 2.0, 2.0).normalized()).norm(), 1e-12);
}

std::string error_of(const Eigen::Matrix3d& F) {
  try {
    polar_decomposition(F);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(PolarDecomposition, MirroredCovarianceIsAClearError) {
  const Eigen::Matrix3d mirrored = Eigen::Vector3d(-1.0, 2.0, 3.0).asDiagonal();
  const std::string message = error_of(mirrored);
  EXPECT_NE(message.find("reflection (det < 0): is the scan mirrored?"), std::string::npos)
      << message;
  EXPECT_THROW(polar_derivatives(mirrored), std::invalid_argument);
  EXPECT_THROW(polar_rotation_constraint(mirrored, Eigen::Matrix3d::Identity()),
               std::invalid_argument);
}

TEST(PolarDecomposition, SingularOrNonFiniteMatrixIsAClearError) {
  Eigen::Matrix3d coplanar = Eigen::Vector3d(4.0, 2.0, 0.0).asDiagonal();
  EXPECT_NE(error_of(coplanar).find("singular"), std::string::npos) << error_of(coplanar);
  EXPECT_NE(error_of(Eigen::Matrix3d::Zero()).find("singular"), std::string::npos);
  Eigen::Matrix3d not_finite = Eigen::Matrix3d::Identity();
  not_finite(1, 2) = std::nan("");
  EXPECT_NE(error_of(not_finite).find("non-finite"), std::string::npos) << error_of(not_finite);
}

TEST(PolarRotationConstraint, TargetThatIsNotARotationIsAClearError) {
  const Eigen::Matrix3d F = test_matrices().front();
  EXPECT_THROW(polar_rotation_constraint(F, 2.0 * Eigen::Matrix3d::Identity()),
               std::invalid_argument);
  EXPECT_THROW(polar_rotation_constraint(F, -Eigen::Matrix3d::Identity()), std::invalid_argument);
}

}  // namespace
