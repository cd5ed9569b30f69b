#include "core/fem/plastic_strain.h"

#include <Eigen/Dense>

#include <stdexcept>

namespace pf {

namespace {
// Row and column of the first matrix entry each component of s sets.
constexpr int kRow[6] = {0, 0, 0, 1, 1, 2};
constexpr int kCol[6] = {0, 1, 2, 1, 2, 2};
}  // namespace

Eigen::Matrix3d plastic_strain_matrix(const Vector6d& s) {
  Eigen::Matrix3d Fp;
  Fp << s(0), s(1), s(2), s(1), s(3), s(4), s(2), s(4), s(5);
  return Fp;
}

Eigen::Matrix3d plastic_strain_basis(int k) {
  if (k < 0 || k >= 6) throw std::out_of_range("plastic strain component out of range");
  Eigen::Matrix3d E = Eigen::Matrix3d::Zero();
  E(kRow[k], kCol[k]) = 1.0;
  E(kCol[k], kRow[k]) = 1.0;
  return E;
}

Eigen::VectorXd uniform_plastic_strains(int tet_count, const Eigen::Matrix3d& Fp) {
  Vector6d one;
  for (int k = 0; k < 6; ++k) one(k) = Fp(kRow[k], kCol[k]);
  Eigen::VectorXd s(6 * static_cast<Eigen::Index>(tet_count));
  for (int t = 0; t < tet_count; ++t) s.segment<6>(6 * t) = one;
  return s;
}

Eigen::VectorXd identity_plastic_strains(int tet_count) {
  return uniform_plastic_strains(tet_count, Eigen::Matrix3d::Identity());
}

}  // namespace pf
