#include "core/numerics/polar_decomposition.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace pf {
namespace {

// Below this ratio of smallest to largest eigenvalue of F^T F, the smallest singular value of F
// is lost in rounding (F^T F squares the condition number), so S and R would be meaningless.
constexpr double kMinEigenvalueRatio = 1e-14;

// S = V diag(sigma) V^T: S's eigenbasis, kept because every Sylvester solve happens in it.
struct SymmetricSqrt {
  Eigen::Matrix3d V;
  Eigen::Vector3d sigma;
};

std::string matrix_text(const Eigen::Matrix3d& F) {
  std::ostringstream out;
  out.precision(6);
  out << "[" << F.row(0) << "; " << F.row(1) << "; " << F.row(2) << "]";
  return out.str();
}

SymmetricSqrt checked_sqrt_of_gram(const Eigen::Matrix3d& F) {
  if (!F.allFinite())
    throw std::invalid_argument("polar decomposition: the matrix has a non-finite entry " +
                                matrix_text(F));
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(F.transpose() * F);
  const Eigen::Vector3d lambda = eigen.eigenvalues();  // ascending
  if (!(lambda(2) > 0.0) || lambda(0) <= kMinEigenvalueRatio * lambda(2))
    throw std::invalid_argument(
        "polar decomposition: the matrix is singular or nearly so (condition number above 1e7), "
        "so it defines no rotation: are the points coplanar or too few? " +
        matrix_text(F));
  if (F.determinant() < 0.0)
    throw std::invalid_argument(
        "polar decomposition: the covariance is a reflection (det < 0): is the scan mirrored? " +
        matrix_text(F));
  return {eigen.eigenvectors(), lambda.cwiseSqrt()};
}

// The solution X of S X + X S = C (Eq. 22-24). In S's eigenbasis the Kronecker sum S (+) S is
// diagonal with entries sigma_a + sigma_b > 0, so the solve is exact and needs no 9x9 system.
Eigen::Matrix3d solve_sylvester(const SymmetricSqrt& s, const Eigen::Matrix3d& C) {
  Eigen::Matrix3d X = s.V.transpose() * C * s.V;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) X(a, b) /= s.sigma(a) + s.sigma(b);
  return s.V * X * s.V.transpose();
}

Eigen::Matrix3d entry_unit(int i) {
  Eigen::Matrix3d E = Eigen::Matrix3d::Zero();
  E(i / 3, i % 3) = 1.0;
  return E;
}

PolarDecomposition decomposition_from(const Eigen::Matrix3d& F, const SymmetricSqrt& s) {
  const Eigen::Matrix3d S = s.V * s.sigma.asDiagonal() * s.V.transpose();
  const Eigen::Matrix3d S_inverse = s.V * s.sigma.cwiseInverse().asDiagonal() * s.V.transpose();
  return {F * S_inverse, S};
}

Eigen::Vector3d axial_of_skew(const Eigen::Matrix3d& A) {
  return 0.5 * Eigen::Vector3d(A(2, 1) - A(1, 2), A(0, 2) - A(2, 0), A(1, 0) - A(0, 1));
}

}  // namespace

PolarDecomposition polar_decomposition(const Eigen::Matrix3d& F) {
  return decomposition_from(F, checked_sqrt_of_gram(F));
}

PolarDerivatives polar_derivatives(const Eigen::Matrix3d& F) {
  const SymmetricSqrt s = checked_sqrt_of_gram(F);
  PolarDerivatives d;
  d.polar = decomposition_from(F, s);
  const Eigen::Matrix3d& R = d.polar.R;
  const Eigen::Matrix3d S_inverse = s.V * s.sigma.cwiseInverse().asDiagonal() * s.V.transpose();

  std::array<Eigen::Matrix3d, 9> E;
  for (int i = 0; i < 9; ++i) E[i] = entry_unit(i);

  // Eq. 21-24: S dS_i + dS_i S = d(F^T F)/dF_i, then dR_i = (E_i - R dS_i) S^-1.
  for (int i = 0; i < 9; ++i) {
    const Eigen::Matrix3d C = E[i].transpose() * F + F.transpose() * E[i];
    d.dS[i] = solve_sylvester(s, C);
    d.dR[i] = (E[i] - R * d.dS[i]) * S_inverse;
  }

  // Eq. 47-52: differentiating the Sylvester equation once more gives one for d^2S with the
  // right-hand side below; differentiating F = R S twice (F is linear in its entries) gives
  // 0 = R_ij S + R_i S_j + R_j S_i + R S_ij.
  for (int i = 0; i < 9; ++i) {
    for (int j = i; j < 9; ++j) {
      const Eigen::Matrix3d C =
          E[i].transpose() * E[j] + E[j].transpose() * E[i] - d.dS[i] * d.dS[j] - d.dS[j] * d.dS[i];
      const Eigen::Matrix3d d2S = solve_sylvester(s, C);
      const Eigen::Matrix3d d2R = -(d.dR[i] * d.dS[j] + d.dR[j] * d.dS[i] + R * d2S) * S_inverse;
      d.d2R[9 * i + j] = d2R;
      d.d2R[9 * j + i] = d2R;
    }
  }
  return d;
}

PolarRotationConstraint polar_rotation_constraint(const Eigen::Matrix3d& F,
                                                  const Eigen::Matrix3d& R_bar) {
  if (!R_bar.allFinite() ||
      !(R_bar.transpose() * R_bar).isApprox(Eigen::Matrix3d::Identity(), 1e-6) ||
      R_bar.determinant() <= 0.0)
    throw std::invalid_argument("polar rotation constraint: the target is not a rotation " +
                                matrix_text(R_bar));
  const PolarDerivatives d = polar_derivatives(F);
  const Eigen::Matrix3d R_bar_t = R_bar.transpose();

  // c is linear in R, so its derivatives are those of R mapped through the same linear map.
  PolarRotationConstraint c;
  c.value = axial_of_skew(R_bar_t * d.polar.R);
  for (int i = 0; i < 9; ++i) c.jacobian.col(i) = axial_of_skew(R_bar_t * d.dR[i]);
  for (int i = 0; i < 9; ++i) {
    for (int j = 0; j < 9; ++j) {
      const Eigen::Vector3d h = axial_of_skew(R_bar_t * d.d2R[9 * i + j]);
      for (int k = 0; k < 3; ++k) c.hessian[k](i, j) = h(k);
    }
  }
  return c;
}

}  // namespace pf
