#pragma once
// A sparse symmetric positive definite Cholesky factorization (CHOLMOD, supernodal) with its
// own solve for many right-hand sides. CHOLMOD's solve keeps them column-major, so each
// supernode gathers and scatters one row of every right-hand side per row of L, a cache line
// per entry; here they are held row-major (the rows a supernode touches are contiguous) and
// split into one block of columns per core. Measured on a 35k-tet Laplacian factor, 600
// right-hand sides, loaded machine: 0.6 ms CPU per column for the supernodal sweeps, ~1.3 ms
// with the permutations and the Woodbury solver's mean removals, CHOLMOD's solve 1.5-2.3 ms.
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>

namespace pf {

using RowMajorMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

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
  // factorized, std::invalid_argument for a wrong row count. The row-major form is the fast
  // one; the column-major form copies b into it and back.
  void solve_rows_in_place(Eigen::Ref<RowMajorMatrixXd> b) const;
  void solve_in_place(Eigen::Ref<Eigen::MatrixXd> b) const;
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf
