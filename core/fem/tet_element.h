#pragma once
// One tet of the plastically deformed mesh (paper Eq. 1-2, Appendix B):
//   E(s, x) = V psi(Fe),  V = det(Fp) V0,  Fe = F Fp^{-1},  F = Ds Dm^{-1},
// with Ds, Dm the edge matrices [x1-x0, x2-x0, x3-x0] of the deformed and the template tet.
// "Gradient" is dE/dx (the paper's elastic force f_e = dE/dx), "hessian" is d^2E/dx^2 (the
// tangent stiffness K) and the plastic derivative is d(dE/dx)/ds (the paper's df/ds).
// 12-vectors are vertex-major: entry 3 a + i is coordinate i of the tet's vertex a.
#include "core/fem/plastic_strain.h"
#include "core/fem/stable_neo_hookean.h"

#include <Eigen/Core>

namespace pf {

using TetPositions = Eigen::Matrix<double, 3, 4>;  // one vertex per column
using Vector12d = Eigen::Matrix<double, 12, 1>;
using Matrix12d = Eigen::Matrix<double, 12, 12>;
using Matrix12x6d = Eigen::Matrix<double, 12, 6>;

// Exact Hessians are indefinite away from rest. The projected one replaces dP/dF by its
// positive semi-definite part (eigenvalues clamped at 0), which makes the element Hessian
// V M^T (dP/dF) M positive semi-definite too.
enum class HessianKind { exact, projected };

struct TetRestShape {
  Eigen::Matrix3d edges_inverse;  // Dm^{-1}
  double volume = 0.0;            // V0, signed (positive for a well-oriented tet)
};

TetRestShape tet_rest_shape(const TetPositions& rest);

double tet_signed_volume(const TetPositions& x);

double tet_energy(const StableNeoHookean& material, const TetRestShape& rest, const TetPositions& x,
                  const Vector6d& s);

Vector12d tet_energy_gradient(const StableNeoHookean& material, const TetRestShape& rest,
                              const TetPositions& x, const Vector6d& s);

Matrix12d tet_energy_hessian(const StableNeoHookean& material, const TetRestShape& rest,
                             const TetPositions& x, const Vector6d& s, HessianKind kind);

Matrix12x6d tet_gradient_plastic_derivative(const StableNeoHookean& material,
                                            const TetRestShape& rest, const TetPositions& x,
                                            const Vector6d& s);

// The positive semi-definite part of a symmetric matrix (negative eigenvalues set to 0).
Matrix9d positive_semidefinite_part(const Matrix9d& symmetric);

}  // namespace pf
