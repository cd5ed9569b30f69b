#pragma once
// A sparse symmetric positive definite Cholesky factorization (CHOLMOD, supernodal) whose
// solves with many right-hand sides run in blocks of columns, one block per task across the
// cores, each thread with its own CHOLMOD workspace. Measured on a 35k-tet Laplacian factor
// (one thread): 600 columns at once took ~2x longer per column than blocks of 64, whose rows
// of the right-hand side CHOLMOD gathers per supernode stay closer together in memory.
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>

namespace pf {

class BlockCholesky {
 public:
  BlockCholesky();
  ~BlockCholesky();
  BlockCholesky(BlockCholesky&&) noexcept;
  BlockCholesky& operator=(BlockCholesky&&) noexcept;

  // The fill-reducing ordering and symbolic factorization of `a`'s pattern (its lower
  // triangle is read; kept across factorize() calls with the same pattern).
  void analyze(const Eigen::SparseMatrix<double>& a);
  // Numeric factorization (analyze() first, or it is done here). Returns false when `a` is
  // not positive definite; solves then throw.
  bool factorize(const Eigen::SparseMatrix<double>& a);
  bool factorized() const;
  Eigen::Index size() const;

  // b := A^{-1} b for every column of b (any outer stride). Throws std::logic_error when not
  // factorized, std::invalid_argument for a wrong row count, std::runtime_error if CHOLMOD fails.
  void solve_in_place(Eigen::Ref<Eigen::MatrixXd> b) const;
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf
