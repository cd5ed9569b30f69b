// The Gauss-Newton step's regularization (paper §3.4): a tet's Fp with an eigenvalue below the
// floor gets exactly that eigenvalue raised to it, same eigenvectors; the others are untouched,
// and the count of changed tets is what the fit reports.
#include "core/fem/fp_clamp.h"

#include "core/fem/plastic_strain.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <stdexcept>

namespace pf {
namespace {

Eigen::Matrix3d rotation() {
  return Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, 2, -1).normalized()).toRotationMatrix();
}

Vector6d entries(const Eigen::Matrix3d& fp) {
  Vector6d s;
  s << fp(0, 0), fp(0, 1), fp(0, 2), fp(1, 1), fp(1, 2), fp(2, 2);
  return s;
}

Eigen::VectorXd strains_of(std::initializer_list<Eigen::Matrix3d> fps) {
  Eigen::VectorXd s(6 * fps.size());
  Eigen::Index t = 0;
  for (const Eigen::Matrix3d& fp : fps) s.segment<6>(6 * t++) = entries(fp);
  return s;
}

TEST(FpClamp, RaisesOnlyTheEigenvaluesBelowTheFloor) {
  const Eigen::Matrix3d q = rotation();
  const Eigen::Matrix3d folded = q * Eigen::Vector3d(2.0, 0.5, -0.3).asDiagonal() * q.transpose();
  const Eigen::Matrix3d stretched = q * Eigen::Vector3d(3.0, 1.0, 0.2).asDiagonal() * q.transpose();
  Eigen::VectorXd s = strains_of({Eigen::Matrix3d::Identity(), folded, stretched});
  const Eigen::VectorXd before = s;
  EXPECT_EQ(clamp_plastic_strain_eigenvalues(s, 0.01), 1);
  EXPECT_EQ(s.segment<6>(0), before.segment<6>(0));
  EXPECT_EQ(s.segment<6>(12), before.segment<6>(12));
  const Eigen::Matrix3d expected = q * Eigen::Vector3d(2.0, 0.5, 0.01).asDiagonal() * q.transpose();
  EXPECT_LT((plastic_strain_matrix(s.segment<6>(6)) - expected).norm(), 1e-12);
  // A second clamp changes nothing but round-off (an eigenvalue at the floor may come back
  // a hair below it).
  const Eigen::VectorXd once = s;
  clamp_plastic_strain_eigenvalues(s, 0.01);
  EXPECT_LT((s - once).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(FpClamp, ReportsEveryTetItChanges) {
  const Eigen::Matrix3d q = rotation();
  const Eigen::Matrix3d thin = q * Eigen::Vector3d(1.0, 0.05, 0.02).asDiagonal() * q.transpose();
  Eigen::VectorXd s = strains_of({thin, Eigen::Matrix3d::Identity(), thin, thin});
  EXPECT_EQ(clamp_plastic_strain_eigenvalues(s, 0.1), 3);
  for (const Eigen::Index t : {0, 2, 3}) {
    const Eigen::Vector3d lambda =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(plastic_strain_matrix(s.segment<6>(6 * t)))
            .eigenvalues();
    EXPECT_NEAR(lambda(0), 0.1, 1e-12);
    EXPECT_NEAR(lambda(1), 0.1, 1e-12);
    EXPECT_NEAR(lambda(2), 1.0, 1e-12);
  }
}

TEST(FpClamp, RefusesStrainsThatAreNotSixPerTetAndFloorsThatAreNotPositive) {
  Eigen::VectorXd seven = Eigen::VectorXd::Ones(7);
  EXPECT_THROW(clamp_plastic_strain_eigenvalues(seven, 0.01), std::invalid_argument);
  Eigen::VectorXd s = identity_plastic_strains(2);
  EXPECT_THROW(clamp_plastic_strain_eigenvalues(s, 0.0), std::invalid_argument);
  EXPECT_THROW(clamp_plastic_strain_eigenvalues(s, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace pf
