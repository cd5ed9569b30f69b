#pragma once
// Isotropic stable neo-Hookean elasticity (Smith, de Goes, Kim 2018, "Stable Neo-Hookean Flesh
// Simulation", Eq. 14 with the rest-stability log term):
//   psi(F) = mu/2 (I_C - 3) + lambda/2 (J - alpha)^2 - mu/2 log(I_C + 1),
//   I_C = |F|^2, J = det F, alpha = 1 + 3 mu / (4 lambda)   (so that P(I) = 0).
// mu, lambda here are the model's parameters, obtained from the Lame parameters of Young's
// modulus and Poisson's ratio by mu = 4/3 mu_L, lambda = lambda_L + 5/6 mu_L (Smith et al.
// Sec. 3.4), which makes the linearisation at rest equal to linear elasticity with (E, nu).
// Matrices are 3x3; 9-vectors are column-major vec(F), as Eigen stores them.
#include <Eigen/Core>

namespace pf {

using Matrix9d = Eigen::Matrix<double, 9, 9>;
using Vector9d = Eigen::Matrix<double, 9, 1>;

struct StableNeoHookean {
  double youngs_modulus = 1.0;
  double poisson_ratio = 0.45;
  double mu = 0.0;
  double lambda = 0.0;
  double alpha = 1.0;

  // Throws std::invalid_argument unless E > 0 and -1 < nu < 0.5.
  static StableNeoHookean from_youngs_modulus(double youngs_modulus, double poisson_ratio);

  double energy_density(const Eigen::Matrix3d& F) const;
  // First Piola-Kirchhoff stress dpsi/dF.
  Eigen::Matrix3d first_piola(const Eigen::Matrix3d& F) const;
  // d vec(P) / d vec(F): symmetric and exact (indefinite away from rest).
  Matrix9d first_piola_derivative(const Eigen::Matrix3d& F) const;
};

// Columns of dJ/dF: [f1 x f2 ... ] i.e. cof(F) = J F^{-T}, valid also for singular F.
Eigen::Matrix3d determinant_gradient(const Eigen::Matrix3d& F);

}  // namespace pf
