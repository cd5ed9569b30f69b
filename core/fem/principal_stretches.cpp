#include "core/fem/principal_stretches.h"

#include "core/fem/plastic_strain.h"

#include <Eigen/Eigenvalues>

#include <limits>
#include <stdexcept>
#include <string>

namespace pf {

PrincipalStretches principal_stretches(const Eigen::VectorXd& s) {
  if (s.size() % 6 != 0) {
    throw std::invalid_argument("plastic strains: " + std::to_string(s.size()) +
                                " numbers, not 6 per tet");
  }
  const Eigen::Index tets = s.size() / 6;
  PrincipalStretches stretches(tets, 3);
  for (Eigen::Index t = 0; t < tets; ++t) {
    const Eigen::Matrix3d Fp = plastic_strain_matrix(s.segment<6>(6 * t));
    // Eigen returns them ascending.
    const Eigen::Vector3d ascending =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(Fp, Eigen::EigenvaluesOnly).eigenvalues();
    stretches.row(t) << ascending(2), ascending(1), ascending(0);
  }
  return stretches;
}

Eigen::VectorXd stretch_ratios(const PrincipalStretches& stretches) {
  Eigen::VectorXd ratios(stretches.rows());
  for (Eigen::Index t = 0; t < stretches.rows(); ++t) {
    const double smallest = stretches(t, 2);
    ratios(t) =
        smallest > 0.0 ? stretches(t, 0) / smallest : std::numeric_limits<double>::infinity();
  }
  return ratios;
}

}  // namespace pf
