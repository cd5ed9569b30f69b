// Matrix-free conjugate gradients, the baseline of the Woodbury solve (paper Table 1): it solves
// an SPD system to the tolerance asked, says when its iteration cap stopped it short, and
// refuses an operator that is not positive definite.
#include "core/numerics/conjugate_gradient.h"

#include "tests/support/random_matrix.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>

namespace pf {
namespace {

// A 40 x 40 SPD matrix with eigenvalues from 1 to ~1e3.
Eigen::MatrixXd spd_matrix() {
  const Eigen::MatrixXd q =
      Eigen::HouseholderQR<Eigen::MatrixXd>(test::gaussian_matrix(40, 40, 1)).householderQ();
  Eigen::VectorXd lambda(40);
  for (int i = 0; i < 40; ++i) lambda(i) = std::pow(10.0, 3.0 * i / 39.0);
  return q * lambda.asDiagonal() * q.transpose();
}

TEST(ConjugateGradient, SolvesAnSpdSystemToTheTolerance) {
  const Eigen::MatrixXd a = spd_matrix();
  const Eigen::VectorXd h = test::gaussian_matrix(40, 1, 2).col(0);
  const ConjugateGradientResult cg = conjugate_gradient(
      [&](const Eigen::VectorXd& y) { return Eigen::VectorXd(a * y); }, h, 1e-10, 1000);
  EXPECT_TRUE(cg.converged);
  EXPECT_LE(cg.relative_residual, 1e-10);
  EXPECT_GT(cg.iterations, 0);
  const Eigen::VectorXd exact = a.llt().solve(h);
  // The true residual agrees with the recursive one, and the error is within cond(A) of it.
  EXPECT_LT((h - a * cg.y).norm() / h.norm(), 1e-9);
  EXPECT_LT((cg.y - exact).norm() / exact.norm(), 1e-6);
}

TEST(ConjugateGradient, SaysWhenTheIterationCapStoppedIt) {
  const Eigen::MatrixXd a = spd_matrix();
  const Eigen::VectorXd h = test::gaussian_matrix(40, 1, 3).col(0);
  const ConjugateGradientResult cg = conjugate_gradient(
      [&](const Eigen::VectorXd& y) { return Eigen::VectorXd(a * y); }, h, 1e-12, 3);
  EXPECT_EQ(cg.iterations, 3);
  EXPECT_FALSE(cg.converged);
  EXPECT_GT(cg.relative_residual, 1e-12);
}

TEST(ConjugateGradient, AZeroRightHandSideIsSolvedByZero) {
  const ConjugateGradientResult cg =
      conjugate_gradient([](const Eigen::VectorXd& y) { return Eigen::VectorXd(2.0 * y); },
                         Eigen::VectorXd::Zero(5), 1e-10, 10);
  EXPECT_TRUE(cg.converged);
  EXPECT_EQ(cg.iterations, 0);
  EXPECT_EQ(cg.y, Eigen::VectorXd::Zero(5));
}

TEST(ConjugateGradient, RefusesAnIndefiniteOperator) {
  const Eigen::Vector3d d(1.0, -2.0, 3.0);
  EXPECT_THROW(conjugate_gradient(
                   [&](const Eigen::VectorXd& y) { return Eigen::VectorXd(d.asDiagonal() * y); },
                   Eigen::Vector3d(0.0, 1.0, 0.0), 1e-10, 10),
               std::runtime_error);
}

}  // namespace
}  // namespace pf
