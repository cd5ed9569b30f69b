#pragma once
// The polar decomposition F = R S of a 3x3 matrix (paper §3.6-3.7, Appendix E) with the first
// and second derivatives of the rotation R with respect to the entries of F, and the rotational
// stabilization constraint of un-attached fits (Eq. 20) reduced to its 3 independent equations.
//
// Entry numbering (used by every index below): F's entries are numbered ROW-MAJOR,
//   i = 3 * row + col,   F_i = F(row, col),   i in 0..8,
// so i = 0,1,2 is the first row of F. Second derivatives are stored at [9 * i + j].
#include <Eigen/Core>

#include <array>

namespace pf {

constexpr int polar_entry_index(int row, int col) { return 3 * row + col; }

struct PolarDecomposition {
  Eigen::Matrix3d R;  // rotation: R^T R = I, det R = +1
  Eigen::Matrix3d S;  // symmetric positive definite: S = sqrt(F^T F)
};

// Throws std::invalid_argument when F has a non-finite entry, is singular (or so badly
// conditioned that S cannot be resolved in double precision), or is a reflection (det F < 0).
PolarDecomposition polar_decomposition(const Eigen::Matrix3d& F);

struct PolarDerivatives {
  PolarDecomposition polar;
  std::array<Eigen::Matrix3d, 9> dS;    // dS[i] = dS / dF_i
  std::array<Eigen::Matrix3d, 9> dR;    // dR[i] = dR / dF_i
  std::array<Eigen::Matrix3d, 81> d2R;  // d2R[9 * i + j] = d^2 R / (dF_i dF_j), symmetric in i, j
};

// The polar decomposition of F with dR/dF_i (Eq. 21-24) and d^2R/dF_i dF_j (Eq. 47-52). The
// Sylvester equations S X + X S = C are solved exactly in the eigenbasis of S. Same errors as
// polar_decomposition.
PolarDerivatives polar_derivatives(const Eigen::Matrix3d& F);

// c(F) = axial vector of skew(R_bar^T Polar(F)), with axial(W) = (W(2,1), W(0,2), W(1,0)).
// Eq. 20, Polar(F) = R_bar, is 9 equations of rank 3; c(F) = 0 are 3 independent ones that hold
// when Polar(F) = R_bar (and, far from it, also for Polar(F) = R_bar times a half turn), and
// whose Jacobian has full rank 3 there, as a bordered equilibrium system needs.
struct PolarRotationConstraint {
  Eigen::Vector3d value;
  Eigen::Matrix<double, 3, 9> jacobian;                // jacobian(k, i) = dc_k / dF_i
  std::array<Eigen::Matrix<double, 9, 9>, 3> hessian;  // hessian[k](i, j) = d^2 c_k / dF_i dF_j
};

// Throws std::invalid_argument when R_bar is not a rotation (to 1e-6), or as polar_decomposition.
PolarRotationConstraint polar_rotation_constraint(const Eigen::Matrix3d& F,
                                                  const Eigen::Matrix3d& R_bar);

}  // namespace pf
