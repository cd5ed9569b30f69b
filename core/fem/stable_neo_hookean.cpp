#include "core/fem/stable_neo_hookean.h"

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>
#include <string>

namespace pf {

namespace {
Eigen::Matrix3d cross_product_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

Vector9d vec(const Eigen::Matrix3d& m) { return Eigen::Map<const Vector9d>(m.data()); }
}  // namespace

StableNeoHookean StableNeoHookean::from_youngs_modulus(double youngs_modulus,
                                                       double poisson_ratio) {
  if (!(youngs_modulus > 0.0) || !(poisson_ratio > -1.0) || !(poisson_ratio < 0.5)) {
    throw std::invalid_argument(
        "stable neo-Hookean material: need Young's modulus > 0 and "
        "Poisson's ratio in (-1, 0.5), got E = " +
        std::to_string(youngs_modulus) + ", nu = " + std::to_string(poisson_ratio));
  }
  const double mu_lame = youngs_modulus / (2.0 * (1.0 + poisson_ratio));
  const double lambda_lame =
      youngs_modulus * poisson_ratio / ((1.0 + poisson_ratio) * (1.0 - 2.0 * poisson_ratio));
  StableNeoHookean material;
  material.youngs_modulus = youngs_modulus;
  material.poisson_ratio = poisson_ratio;
  material.mu = 4.0 / 3.0 * mu_lame;
  material.lambda = lambda_lame + 5.0 / 6.0 * mu_lame;
  material.alpha = 1.0 + 0.75 * material.mu / material.lambda;
  return material;
}

Eigen::Matrix3d determinant_gradient(const Eigen::Matrix3d& F) {
  Eigen::Matrix3d g;
  g.col(0) = F.col(1).cross(F.col(2));
  g.col(1) = F.col(2).cross(F.col(0));
  g.col(2) = F.col(0).cross(F.col(1));
  return g;
}

double StableNeoHookean::energy_density(const Eigen::Matrix3d& F) const {
  const double ic = F.squaredNorm();
  const double j_minus_alpha = F.determinant() - alpha;
  return 0.5 * mu * (ic - 3.0) + 0.5 * lambda * j_minus_alpha * j_minus_alpha -
         0.5 * mu * std::log(ic + 1.0);
}

Eigen::Matrix3d StableNeoHookean::first_piola(const Eigen::Matrix3d& F) const {
  const double ic = F.squaredNorm();
  return mu * (1.0 - 1.0 / (ic + 1.0)) * F +
         lambda * (F.determinant() - alpha) * determinant_gradient(F);
}

Matrix9d StableNeoHookean::first_piola_derivative(const Eigen::Matrix3d& F) const {
  const double ic = F.squaredNorm();
  const Vector9d f = vec(F);
  const Vector9d g = vec(determinant_gradient(F));
  // Hessian of det F: block (a, b) is d(dJ/df_a)/df_b for the columns f_a of F.
  Matrix9d det_hessian = Matrix9d::Zero();
  const Eigen::Matrix3d h0 = cross_product_matrix(F.col(0));
  const Eigen::Matrix3d h1 = cross_product_matrix(F.col(1));
  const Eigen::Matrix3d h2 = cross_product_matrix(F.col(2));
  det_hessian.block<3, 3>(0, 3) = -h2;
  det_hessian.block<3, 3>(3, 0) = h2;
  det_hessian.block<3, 3>(0, 6) = h1;
  det_hessian.block<3, 3>(6, 0) = -h1;
  det_hessian.block<3, 3>(3, 6) = -h0;
  det_hessian.block<3, 3>(6, 3) = h0;
  const double inv = 1.0 / (ic + 1.0);
  Matrix9d dP = mu * (1.0 - inv) * Matrix9d::Identity();
  dP.noalias() += (2.0 * mu * inv * inv) * f * f.transpose();
  dP.noalias() += lambda * g * g.transpose();
  dP.noalias() += (lambda * (F.determinant() - alpha)) * det_hessian;
  return dP;
}

}  // namespace pf
