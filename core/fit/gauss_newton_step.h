#pragma once
// One Gauss–Newton step of the fit (paper §3.4, Eq. 8–14; un-attached fits add the gauge of
// core/fit/rigid_gauge.h) for the objective
//   f(s) = ½ |L s|² + Σ_k ½ c_k |A_k x(s) + b_k|²,   f_net(s, x(s)) = 0.
// With R = [√c_k A_k] and the scaled residuals r̂ = R x + √c b, J = dx/ds = -K⁻¹ D
// (K = ∂f_net/∂x, D = ∂f_net/∂s), Z = R J, the step solves (L² + ZᵀZ) Δs = -(L² s + Zᵀ r̂),
// and dx = J Δs predicts the new equilibrium. J and H are never formed: K is factorized once
// per iteration, Z = -Yᵀ D with K Y = Rᵀ (K is symmetric), and H is solved by Woodbury.
#include "core/fem/equilibrium_solver.h"
#include "core/fit/woodbury_solver.h"
#include "core/numerics/block_cholesky.h"

#include <Eigen/Core>

#include <vector>

namespace pf {

struct LinearizationTimings {
  double factorization = 0.0;  // assembling and factorizing K, assembling D (seconds)
  double z_solves = 0.0;       // K Y = Rᵀ and Z = -Yᵀ D
  double shape_changes = 0.0;  // back-substitutions for dx = J Δs
};

// The equilibrium linearized at (x, s): K factorized (the exact Hessian of elastic + spring
// energy; the symbolic analysis is kept across calls) and D. With the solver's pinned
// coordinates (an un-attached object, whose K is singular), K gets identity rows and columns
// there and every solve returns the solution of K y = b whose pinned components are zero:
// one of the solutions, which core/fit/rigid_gauge moves into the gauge of the fit.
class EquilibriumLinearization {
 public:
  // `solver` must outlive this object; it provides K with the springs included.
  explicit EquilibriumLinearization(const EquilibriumSolver& solver);
  EquilibriumLinearization(const EquilibriumLinearization&) = delete;
  EquilibriumLinearization& operator=(const EquilibriumLinearization&) = delete;

  // Returns false when K is not positive definite (x is not a stable equilibrium).
  bool linearize(const Eigen::VectorXd& x, const Eigen::VectorXd& s);

  // Z = R J (R.rows() x 6m).
  Eigen::MatrixXd marker_jacobian(const SparseMatrixd& rows);
  // Z U (R.rows() x 6), U = the six uniform fields (1 in component k of every tet).
  Eigen::MatrixXd uniform_marker_jacobian(const SparseMatrixd& rows);
  // J ds.
  Eigen::VectorXd shape_change(const Eigen::VectorXd& ds);

  const LinearizationTimings& timings() const { return timings_; }

 private:
  template <typename Dense>
  void zero_pinned_rows(Dense& b) const;

  const EquilibriumSolver& solver_;
  std::vector<char> is_pinned_;
  SparseMatrixd stiffness_;
  SparseMatrixd plastic_derivative_;
  BlockCholesky cholesky_;
  LinearizationTimings timings_;
};

struct GaussNewtonDirection {
  Eigen::VectorXd ds;
  double relative_residual = 0.0;  // of the Woodbury solve, |h - H Δs| / |h|
  int refinement_steps = 0;
};

// Δs = -(L² + ZᵀZ)⁻¹ (L² s + Zᵀ r̂) by Woodbury (z is moved into the solver).
GaussNewtonDirection gauss_newton_direction(WoodburySolver& woodbury, Eigen::MatrixXd z,
                                            const Eigen::VectorXd& s,
                                            const Eigen::VectorXd& scaled_residuals);

// The same step restricted to uniform changes Δs = U c (L U = 0, so only the marker terms
// remain): c = -((ZU)ᵀ ZU)⁻¹ (ZU)ᵀ r̂. Returns the 6m-vector U c.
Eigen::VectorXd uniform_gauss_newton_direction(const Eigen::MatrixXd& zu,
                                               const Eigen::VectorXd& scaled_residuals,
                                               int tet_count);

// ∇f = L² s + Zᵀ r̂ (the gradient of the objective with respect to s along the equilibrium).
Eigen::VectorXd objective_gradient(const WoodburySolver& woodbury, const Eigen::MatrixXd& z,
                                   const Eigen::VectorXd& s,
                                   const Eigen::VectorXd& scaled_residuals);

}  // namespace pf
