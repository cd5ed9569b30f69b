// The principal stretches of each tet's Fp and their ratio, as result.vtu and the strain maps
// show them: a known anisotropic stretch in a rotated frame comes back sorted, with its ratio.
#include "core/fem/principal_stretches.h"

#include "core/fem/plastic_strain.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

namespace pf {
namespace {

Vector6d entries(const Eigen::Matrix3d& fp) {
  Vector6d s;
  s << fp(0, 0), fp(0, 1), fp(0, 2), fp(1, 1), fp(1, 2), fp(2, 2);
  return s;
}

TEST(PrincipalStretches, SortedEigenvaluesOfEachTetsFpAndTheirRatio) {
  const Eigen::Matrix3d q =
      Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -1, 2).normalized()).toRotationMatrix();
  Eigen::VectorXd s(18);
  s.segment<6>(0) = entries(Eigen::Matrix3d::Identity());
  s.segment<6>(6) = entries(q * Eigen::Vector3d(0.5, 3.0, 1.5).asDiagonal() * q.transpose());
  s.segment<6>(12) = entries(1.25 * Eigen::Matrix3d::Identity());
  const PrincipalStretches stretches = principal_stretches(s);
  ASSERT_EQ(stretches.rows(), 3);
  EXPECT_LT((stretches.row(0) - Eigen::RowVector3d(1, 1, 1)).norm(), 1e-14);
  EXPECT_LT((stretches.row(1) - Eigen::RowVector3d(3.0, 1.5, 0.5)).norm(), 1e-12);
  EXPECT_LT((stretches.row(2) - Eigen::RowVector3d(1.25, 1.25, 1.25)).norm(), 1e-14);
  const Eigen::VectorXd ratios = stretch_ratios(stretches);
  EXPECT_NEAR(ratios(0), 1.0, 1e-14);
  EXPECT_NEAR(ratios(1), 6.0, 1e-11);
  EXPECT_NEAR(ratios(2), 1.0, 1e-14);
}

TEST(PrincipalStretches, AFoldedTetHasAnInfiniteRatio) {
  const Eigen::VectorXd s =
      uniform_plastic_strains(1, Eigen::Matrix3d(Eigen::Vector3d(2.0, 1.0, -0.1).asDiagonal()));
  const PrincipalStretches stretches = principal_stretches(s);
  EXPECT_NEAR(stretches(0, 2), -0.1, 1e-15);
  EXPECT_TRUE(std::isinf(stretch_ratios(stretches)(0)));
}

TEST(PrincipalStretches, RefusesStrainsThatAreNotSixPerTet) {
  EXPECT_THROW(principal_stretches(Eigen::VectorXd::Ones(10)), std::invalid_argument);
  EXPECT_EQ(principal_stretches(Eigen::VectorXd()).rows(), 0);
}

}  // namespace
}  // namespace pf
