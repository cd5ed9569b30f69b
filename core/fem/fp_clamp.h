#pragma once
// The regularization of a Gauss–Newton step (paper §3.4): every tet's symmetric Fp is kept
// positive definite by clamping its eigenvalues from below (the paper uses 0.01). Clamping is
// usually a sign of a diverging fit, so the number of clamped tets is reported.
#include <Eigen/Core>

namespace pf {

// Replaces, in s (6 per tet, tet-major), every tet's Fp by V max(Λ, floor) Vᵀ. Returns the
// number of tets changed. Throws std::invalid_argument when s.size() is not a multiple of 6 or
// floor <= 0.
int clamp_plastic_strain_eigenvalues(Eigen::VectorXd& s, double floor);

}  // namespace pf
