#include "core/fem/fp_clamp.h"

#include "core/fem/plastic_strain.h"

#include <Eigen/Eigenvalues>

#include <stdexcept>

namespace pf {

int clamp_plastic_strain_eigenvalues(Eigen::VectorXd& s, double floor) {
  if (s.size() % 6 != 0)
    throw std::invalid_argument("plastic strain clamp: " + std::to_string(s.size()) +
                                " values are not 6 per tet");
  if (!(floor > 0.0)) throw std::invalid_argument("plastic strain clamp: floor must be > 0");
  int clamped = 0;
  for (Eigen::Index t = 0; t < s.size() / 6; ++t) {
    const Eigen::Matrix3d fp = plastic_strain_matrix(s.segment<6>(6 * t));
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(fp);
    const Eigen::Vector3d lambda = eigen.eigenvalues();
    if (lambda.minCoeff() >= floor) continue;
    const Eigen::Matrix3d fixed = eigen.eigenvectors() * lambda.cwiseMax(floor).asDiagonal() *
                                  eigen.eigenvectors().transpose();
    s.segment<6>(6 * t) << fixed(0, 0), fixed(0, 1), fixed(0, 2), fixed(1, 1), fixed(1, 2),
        fixed(2, 2);
    ++clamped;
  }
  return clamped;
}

}  // namespace pf
