#pragma once
// A sparse symmetric positive definite Cholesky factorization (CHOLMOD, supernodal) with its
// own solve for many right-hand sides. CHOLMOD's solve keeps them column-major, so each
// supernode gathers and scatters one row of every right-hand side per row of L, a cache line
// per entry; here they are held row-major (the rows a supernode touches are contiguous) and
// split into one block of columns per core. Measured on a 35k-tet Laplacian factor, 600
// right-hand sides: CHOLMOD's own solve 1.5-2.3 ms CPU per column and these sweeps 0.6 ms (a
// loaded Xeon, triangular kernels); 0.4 ms with inverted kernels and nested dissection (an
// idle AMD EPYC, OpenBLAS's AVX-512 kernels).
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>
#include <vector>

namespace pf {

using RowMajorMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class BlockCholesky {
 public:
  // How each supernode's triangle enters the solves. `triangular`: triangular solves with it,
  // nothing done after the factorization. `inverted`: the triangles are inverted once after
  // each factorization, and every step of the sweeps is matrix products (the inverted triangle
  // applied in place by dtrmm from 16 columns on, the small ones in one dgemm); that pays for a
  // factor that serves thousands of right-hand sides (the Woodbury solver's Laplacian: the
  // sweeps 25-30 % faster at 600 columns), not for one that serves a few hundred and is then
  // refactorized (the fit's K: the inversion cost ~0.1 s per factorization and saved nothing).
  enum class Kernels { triangular, inverted };

  explicit BlockCholesky(Kernels kernels = Kernels::triangular);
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
  // The same solve for right-hand sides whose rows are in the factor's fill-reducing order
  // (row i of the matrix at row factor_positions()[i] of b), the solution in that order too:
  // for callers that gather their right-hand sides anyway and need only results that do not
  // depend on the row order (sums, Gram matrices), it saves two permutations of b.
  void solve_rows_in_factor_order(Eigen::Ref<RowMajorMatrixXd> b) const;
  const std::vector<int>& factor_positions() const;  // empty before analyze()
  void solve_in_place(Eigen::Ref<Eigen::MatrixXd> b) const;
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf
