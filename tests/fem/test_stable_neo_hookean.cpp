// The stable neo-Hookean material: stress and stress derivative against finite differences,
// zero stress at rest and agreement with linear elasticity for small strains.
#include "core/fem/stable_neo_hookean.h"
#include "fem_test_support.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace pf {
namespace {

Eigen::VectorXd vec(const Eigen::Matrix3d& F) { return Eigen::Map<const Vector9d>(F.data()); }
Eigen::Matrix3d unvec(const Eigen::VectorXd& f) {
  return Eigen::Map<const Eigen::Matrix3d>(f.data());
}

std::vector<Eigen::Matrix3d> sample_deformation_gradients() {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  std::vector<Eigen::Matrix3d> samples;
  for (int i = 0; i < 6; ++i) {
    Eigen::Matrix3d H;
    for (int j = 0; j < 9; ++j) H(j) = normal(rng);
    samples.push_back(Eigen::Matrix3d::Identity() + 0.01 * H);                   // near rest
    samples.push_back(test::random_rotation(rng) * test::random_spd(rng, 0.7));  // far, rotated
    samples.push_back(Eigen::Matrix3d::Identity() + 0.8 * H);  // far, possibly inverted
  }
  return samples;
}

TEST(StableNeoHookean, StressIsTheEnergyDerivative) {
  const auto material = StableNeoHookean::from_youngs_modulus(1.0, 0.45);
  for (const Eigen::Matrix3d& F : sample_deformation_gradients()) {
    const auto energy = [&](const Eigen::VectorXd& f) {
      return Eigen::VectorXd::Constant(1, material.energy_density(unvec(f)));
    };
    const Eigen::MatrixXd fd = test::central_difference_jacobian(energy, vec(F), 1e-6);
    EXPECT_LT(test::relative_error(vec(material.first_piola(F)), fd.transpose(), 1e-3), 1e-7);
  }
}

TEST(StableNeoHookean, StressDerivativeIsExact) {
  const auto material = StableNeoHookean::from_youngs_modulus(2.0, 0.3);
  for (const Eigen::Matrix3d& F : sample_deformation_gradients()) {
    const auto stress = [&](const Eigen::VectorXd& f) {
      return vec(material.first_piola(unvec(f)));
    };
    const Eigen::MatrixXd fd = test::central_difference_jacobian(stress, vec(F), 1e-6);
    const Matrix9d dP = material.first_piola_derivative(F);
    EXPECT_LT(test::relative_error(dP, fd), 1e-7);
    EXPECT_LT((dP - dP.transpose()).norm(), 1e-12 * dP.norm());
  }
}

TEST(StableNeoHookean, RestIsStressFreeAndMatchesLinearElasticity) {
  const double E = 3.0;
  const double nu = 0.4;
  const auto material = StableNeoHookean::from_youngs_modulus(E, nu);
  EXPECT_LT(material.first_piola(Eigen::Matrix3d::Identity()).norm(), 1e-14);
  // Linear elasticity: P = 2 mu eps + lambda tr(eps) I for the small strain eps.
  const double mu = E / (2.0 * (1.0 + nu));
  const double lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  const Matrix9d dP = material.first_piola_derivative(Eigen::Matrix3d::Identity());
  Eigen::Matrix3d H;
  H << 0.3, -0.1, 0.7, 0.2, -0.5, 0.4, 0.1, 0.6, 0.9;
  const Eigen::Matrix3d eps = 0.5 * (H + H.transpose());
  const Eigen::Matrix3d linear =
      2.0 * mu * eps + lambda * eps.trace() * Eigen::Matrix3d::Identity();
  EXPECT_LT((unvec(dP * vec(H)) - linear).norm(), 1e-12 * linear.norm());
}

TEST(StableNeoHookean, RejectsImpossibleParameters) {
  EXPECT_THROW(StableNeoHookean::from_youngs_modulus(0.0, 0.3), std::invalid_argument);
  EXPECT_THROW(StableNeoHookean::from_youngs_modulus(1.0, 0.5), std::invalid_argument);
  EXPECT_THROW(StableNeoHookean::from_youngs_modulus(1.0, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace pf
