#pragma once
// How much the plastic strain stretches each tet: the eigenvalues of its symmetric Fp (the
// principal stretches, paper Fig. 16/17) and their ratio, the anisotropy shown on strain maps.
#include <Eigen/Core>

namespace pf {

using PrincipalStretches = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

// One row per tet of the tet-major s (6 per tet), eigenvalues of Fp sorted descending.
// Throws std::invalid_argument when s.size() is not a multiple of 6.
PrincipalStretches principal_stretches(const Eigen::VectorXd& s);

// Largest over smallest principal stretch per tet (infinite when the smallest is <= 0).
Eigen::VectorXd stretch_ratios(const PrincipalStretches& stretches);

}  // namespace pf
