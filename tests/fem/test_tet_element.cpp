// One plastically deformed tet: gradient, Hessian and plastic derivative against central
// differences for random well-shaped tets, random SPD plastic strains, and deformations near
// and far from the plastic rest shape.
#include "core/fem/tet_element.h"
#include "fem_test_support.h"

#include <Eigen/Dense>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <random>

namespace pf {
namespace {

struct ElementCase {
  TetRestShape rest;
  TetPositions x;
  Vector6d s;
};

Vector6d strain_of(const Eigen::Matrix3d& Fp) {
  Vector6d s;
  s << Fp(0, 0), Fp(0, 1), Fp(0, 2), Fp(1, 1), Fp(1, 2), Fp(2, 2);
  return s;
}

// Rest tets: a regular-ish tet, randomly rotated, scaled (mm) and perturbed. Deformed shapes:
// the plastic rest shape (Fp applied to the template) times a rotation and an elastic stretch,
// small or large.
std::vector<ElementCase> element_cases() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  TetPositions regular;
  regular << 1, -1, -1, 1, 1, -1, 1, -1, 1, 1, -1, -1;
  std::vector<ElementCase> cases;
  for (int i = 0; i < 8; ++i) {
    TetPositions X = 3.0 * test::random_rotation(rng) * regular;
    for (int j = 0; j < 12; ++j) X(j) += 0.4 * uniform(rng);
    if (tet_signed_volume(X) < 0.0) X.col(0).swap(X.col(1));
    const Eigen::Matrix3d Fp = test::random_spd(rng, 0.5);
    for (const double elastic : {0.02, 0.6}) {
      const Eigen::Matrix3d Fe = test::random_rotation(rng) * test::random_spd(rng, elastic);
      TetPositions x = Fe * Fp * X;
      x.colwise() += Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng));
      cases.push_back({tet_rest_shape(X), x, strain_of(Fp)});
    }
  }
  return cases;
}

Eigen::VectorXd flat(const TetPositions& x) { return Eigen::Map<const Vector12d>(x.data()); }
TetPositions unflat(const Eigen::VectorXd& v) { return Eigen::Map<const TetPositions>(v.data()); }

const StableNeoHookean kMaterial = StableNeoHookean::from_youngs_modulus(1.0, 0.45);

TEST(TetElement, GradientIsTheEnergyDerivative) {
  for (const ElementCase& c : element_cases()) {
    const auto energy = [&](const Eigen::VectorXd& v) {
      return Eigen::VectorXd::Constant(1, tet_energy(kMaterial, c.rest, unflat(v), c.s));
    };
    const Eigen::MatrixXd fd = test::central_difference_jacobian(energy, flat(c.x), 1e-6);
    EXPECT_LT(test::relative_error(tet_energy_gradient(kMaterial, c.rest, c.x, c.s), fd.transpose(),
                                   1e-6),
              1e-6);
  }
}

TEST(TetElement, HessianIsTheGradientDerivative) {
  for (const ElementCase& c : element_cases()) {
    const auto gradient = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
      return tet_energy_gradient(kMaterial, c.rest, unflat(v), c.s);
    };
    const Eigen::MatrixXd fd = test::central_difference_jacobian(gradient, flat(c.x), 1e-6);
    EXPECT_LT(test::relative_error(
                  tet_energy_hessian(kMaterial, c.rest, c.x, c.s, HessianKind::exact), fd),
              1e-6);
  }
}

TEST(TetElement, PlasticDerivativeIsTheGradientDerivativeInS) {
  for (const ElementCase& c : element_cases()) {
    const auto gradient = [&](const Eigen::VectorXd& s) -> Eigen::VectorXd {
      return tet_energy_gradient(kMaterial, c.rest, c.x, s);
    };
    const Eigen::MatrixXd fd = test::central_difference_jacobian(gradient, c.s, 1e-6);
    EXPECT_LT(
        test::relative_error(tet_gradient_plastic_derivative(kMaterial, c.rest, c.x, c.s), fd),
        1e-6);
  }
}

TEST(TetElement, ProjectedHessianIsPositiveSemidefiniteAndExactWhereThatIsAlready) {
  for (const ElementCase& c : element_cases()) {
    const Matrix12d exact = tet_energy_hessian(kMaterial, c.rest, c.x, c.s, HessianKind::exact);
    const Matrix12d projected =
        tet_energy_hessian(kMaterial, c.rest, c.x, c.s, HessianKind::projected);
    const Eigen::SelfAdjointEigenSolver<Matrix12d> eigen(projected);
    EXPECT_GE(eigen.eigenvalues().minCoeff(), -1e-12 * exact.norm());
  }
  // At the plastic rest shape dP/dF is already semi-definite: projection changes nothing.
  const ElementCase c = element_cases().front();
  TetPositions x;
  x << Eigen::Vector3d::Zero(), plastic_strain_matrix(c.s) * c.rest.edges_inverse.inverse();
  const Matrix12d exact = tet_energy_hessian(kMaterial, c.rest, x, c.s, HessianKind::exact);
  const Matrix12d projected = tet_energy_hessian(kMaterial, c.rest, x, c.s, HessianKind::projected);
  EXPECT_LT((exact - projected).norm(), 1e-10 * exact.norm());
}

TEST(TetElement, PlasticRestShapeIsStressFree) {
  // x = Fp X: Fe = I, no force; the element's volume is det(Fp) V0.
  for (const ElementCase& c : element_cases()) {
    const Eigen::Matrix3d Dm = c.rest.edges_inverse.inverse();
    TetPositions x;
    x << Eigen::Vector3d::Zero(), plastic_strain_matrix(c.s) * Dm;
    EXPECT_LT(tet_energy_gradient(kMaterial, c.rest, x, c.s).norm(), 1e-12 * Dm.squaredNorm());
    EXPECT_NEAR(tet_signed_volume(x), plastic_strain_matrix(c.s).determinant() * c.rest.volume,
                1e-12 * Dm.norm() * Dm.squaredNorm());
  }
}

}  // namespace
}  // namespace pf
