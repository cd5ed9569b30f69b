#pragma once
// Solves the Gauss-Newton system H y = h of paper §3.4 (Eq. 11-14), H = L^2 + Z^T Z, without
// forming H: L is the 6m x 6m plastic-strain Laplacian (the scalar tet Laplacian Lsc per
// component of s, weighted 1 or sqrt(2), see plastic_laplacian.h) and Z the dense marker rows
// (one row per landmark and attachment coordinate and per ICP marker, x 6m, columns tet-major
// like s). Woodbury's identity with the invertible base
// B = L^2 - sum psi_i psi_i^T (Singular Lemma (iii)) and Zhat = [Z; Psi^T] needs only solves
// with the grounded scalar Laplacian, factorized once per run, and one small dense matrix per
// Gauss-Newton iteration. Iterative refinement with the implicit H recovers the digits the
// ill-conditioned capacitance matrix loses.
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>

namespace pf {

struct WoodburyOptions {
  // |h - H y| / |h| at which refinement stops: far below what a Gauss-Newton step needs (Z is
  // only as accurate as the equilibria, ~1e-8), and one step fewer than 1e-12 costs (four
  // passes over a Z of often a gigabyte).
  double target_relative_residual = 1e-10;
  int max_refinement_steps = 3;
};

struct WoodburySolution {
  Eigen::VectorXd y;
  double relative_residual = 0.0;  // |h - H y| / |h| with the implicit H
  int refinement_steps = 0;
};

class WoodburySolver {
 public:
  // Factorizes the scalar tet Laplacian (m x m, m >= 2) grounded at tet 0. Throws
  // std::invalid_argument for a matrix that is not square, too small, or whose grounded
  // part is not positive definite (a tet mesh that is not connected).
  explicit WoodburySolver(const Eigen::SparseMatrix<double>& scalar_laplacian);
  ~WoodburySolver();
  WoodburySolver(WoodburySolver&&) noexcept;
  WoodburySolver& operator=(WoodburySolver&&) noexcept;

  Eigen::Index tet_count() const;

  // Per Gauss-Newton iteration: takes the marker rows Z (k x 6m; moved in to avoid a copy of
  // a matrix that is often a gigabyte) and factors the (k+6)-square capacitance matrix.
  // Throws std::invalid_argument when Z has the wrong number of columns or is not finite.
  void prepare(Eigen::MatrixXd marker_rows);
  const Eigen::MatrixXd& marker_rows() const;

  // y = H^{-1} h by Woodbury, refined until options.target_relative_residual, the step cap,
  // or until a step no longer halves the residual (the floor of |h - H y| in double
  // precision, ~cond(H) eps |y|/|h|, is often above 1e-12). Requires prepare().
  WoodburySolution solve(const Eigen::VectorXd& h, const WoodburyOptions& options = {}) const;

  // The operators, exposed for tests, for the matrix-free CG comparison and for the objective.
  Eigen::VectorXd apply_laplacian(const Eigen::VectorXd& s) const;     // L s
  Eigen::VectorXd apply_hessian(const Eigen::VectorXd& y) const;       // L(L y) + Z^T (Z y)
  Eigen::VectorXd apply_base(const Eigen::VectorXd& s) const;          // B s
  Eigen::VectorXd apply_base_inverse(const Eigen::VectorXd& g) const;  // B^{-1} g

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf
