#include "core/numerics/block_cholesky.h"

#include "core/numerics/single_threaded_blas.h"

#include <cholmod.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

extern "C" {
void dtrtri_(const char* uplo, const char* diag, const int* n, double* a, const int* lda,
             int* info);
void dtrsm_(const char* side, const char* uplo, const char* trans, const char* diag, const int* m,
            const int* n, const double* alpha, const double* a, const int* lda, double* b,
            const int* ldb);
void dtrmm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m,
            const int* n, const double* alpha, const double* a, const int* lda, double* b,
            const int* ldb);
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
            const double* beta, double* c, const int* ldc);
}

namespace pf {

namespace {

// The lower triangle of a compressed `a` as CHOLMOD sees a symmetric matrix (no copy).
cholmod_sparse lower_view(const Eigen::SparseMatrix<double>& a) {
  cholmod_sparse s{};
  s.nrow = static_cast<size_t>(a.rows());
  s.ncol = static_cast<size_t>(a.cols());
  s.nzmax = static_cast<size_t>(a.nonZeros());
  s.p = const_cast<int*>(a.outerIndexPtr());
  s.i = const_cast<int*>(a.innerIndexPtr());
  s.x = const_cast<double*>(a.valuePtr());
  s.stype = -1;
  s.itype = CHOLMOD_INT;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  return s;
}

Eigen::SparseMatrix<double> compressed(const Eigen::SparseMatrix<double>& a) {
  Eigen::SparseMatrix<double> c = a;
  c.makeCompressed();
  return c;
}

// Supernode s of a CHOLMOD supernodal factor: a dense column-major block of nsrow x nscol at
// L->x + px[s], the triangle L1 on its columns and then L2 on the rows listed in L->s.
struct Supernode {
  int first, nscol, nsrow, below;
  double* block;
  const int* rows_below;
};

Supernode supernode(const cholmod_factor& l, int s) {
  const int* super = static_cast<const int*>(l.super);
  const int* pi = static_cast<const int*>(l.pi);
  const int* px = static_cast<const int*>(l.px);
  Supernode n;
  n.first = super[s];
  n.nscol = super[s + 1] - n.first;
  n.nsrow = pi[s + 1] - pi[s];
  n.below = n.nsrow - n.nscol;
  n.block = static_cast<double*>(l.x) + px[s];
  n.rows_below = static_cast<const int*>(l.s) + pi[s] + n.nscol;
  return n;
}

// Every supernode [L1; L2] becomes S = [L1^-1; L2 L1^-1] (the strict upper part of L1^-1's
// square zeroed), so that each step of the solves is one matrix product: forward,
// [z1; L2 z1] = S y1; backward, x1 = L1^-T z1 - (L2 L1^-1)^T x2 = S^T [z1; -x2]. OpenBLAS's
// dtrsm on the many small and middle-sized triangles ran at a fraction of dgemm's speed
// (measured: 45 % of the forward sweep's time, 600 right-hand sides, 35k-tet Laplacian).
// The inverses of a Cholesky factor's diagonal blocks are as well conditioned as the blocks.
void invert_supernodes(const cholmod_factor& l) {
  tbb::parallel_for(0, static_cast<int>(l.nsuper), [&](int s) {
    const Supernode n = supernode(l, s);
    int info = 0;  // stays 0: a Cholesky factor's diagonal is positive
    dtrtri_("L", "N", &n.nscol, n.block, &n.nsrow, &info);
    for (int j = 1; j < n.nscol; ++j) std::fill_n(n.block + std::size_t(j) * n.nsrow, j, 0.0);
    if (n.below > 0) {
      const double one = 1.0;
      dtrmm_("R", "L", "N", "N", &n.below, &n.nscol, &one, n.block, &n.nsrow, n.block + n.nscol,
             &n.nsrow);
    }
  });
}

// From this many columns on, an inverted supernode's triangle L1^-1 is applied in place by
// dtrmm (half the flops of the product with its zero-padded square, no copy of z1), and only
// L2 L1^-1 by dgemm. Below it dtrmm is slower than the product. Measured on the 35k-tet
// Laplacian, 600 right-hand sides (an AMD EPYC Zen 3, AVX2 kernels), where supernodes of 16 or
// more columns hold 89 % of the factor: a solve 0.33 -> 0.26 s against every square in dgemm
// (thresholds 8 and 16 best of 8-128).
constexpr int kInPlaceTriangleColumns = 16;

// L L^T x = y in place for `columns` right-hand sides held row-major in x (row stride
// `stride`, rows in the factor's permuted order), the supernodes as `kernels` says. In BLAS
// terms the right-hand sides are X^T (columns x n, leading dimension `stride`), so L1^-1 y1
// becomes Y1^T L1^-T, and so on. `scratch` holds up to nsrow rows of `columns`.
void supernodal_solve(const cholmod_factor& l, BlockCholesky::Kernels kernels, double* x,
                      int columns, int stride, std::vector<double>& scratch) {
  const bool inverted = kernels == BlockCholesky::Kernels::inverted;
  const auto in_place = [&](const Supernode& n) {
    return inverted && n.nscol >= kInPlaceTriangleColumns;
  };
  const int supernodes = static_cast<int>(l.nsuper);
  const double one = 1.0, minus_one = -1.0, zero = 0.0;
  const auto row = [&](int i) { return x + std::size_t(i) * stride; };
  // The below-rows' block B of a supernode (L2, or L2 L1^-1 when inverted) against its
  // right-hand-side rows x1: below := B x1 (forward), x1 -= B^T x2 through `e` (backward).
  const auto multiply_below = [&](const Supernode& n, double* below) {
    if (n.below > 0)
      dgemm_("N", "T", &columns, &n.below, &n.nscol, &one, row(n.first), &stride, n.block + n.nscol,
             &n.nsrow, &zero, below, &columns);
  };
  const auto subtract_transposed_below = [&](const Supernode& n, double* e) {
    if (n.below == 0) return;
    for (int i = 0; i < n.below; ++i)
      std::copy_n(row(n.rows_below[i]), columns, e + std::size_t(i) * columns);
    dgemm_("N", "N", &columns, &n.nscol, &n.below, &minus_one, e, &columns, n.block + n.nscol,
           &n.nsrow, &one, row(n.first), &stride);
  };
  for (int s = 0; s < supernodes; ++s) {  // L z = y
    const Supernode n = supernode(l, s);
    scratch.resize(std::max<std::size_t>(scratch.size(), std::size_t(n.nsrow) * columns));
    double* x1 = row(n.first);
    double* below = scratch.data();  // L2 z1, row by row
    if (in_place(n)) {               // L2 z1 = (L2 L1^-1) y1, then z1 in place
      multiply_below(n, below);
      dtrmm_("R", "L", "T", "N", &columns, &n.nscol, &one, n.block, &n.nsrow, x1, &stride);
    } else if (inverted) {  // [z1; L2 z1] = S y1, z1 copied back
      dgemm_("N", "T", &columns, &n.nsrow, &n.nscol, &one, x1, &stride, n.block, &n.nsrow, &zero,
             below, &columns);
      for (int i = 0; i < n.nscol; ++i)
        std::copy_n(below + std::size_t(i) * columns, columns, row(n.first + i));
      below += std::size_t(n.nscol) * columns;
    } else {
      dtrsm_("R", "L", "T", "N", &columns, &n.nscol, &one, n.block, &n.nsrow, x1, &stride);
      multiply_below(n, below);
    }
    for (int i = 0; i < n.below; ++i) {
      double* target = row(n.rows_below[i]);
      const double* update = below + std::size_t(i) * columns;
      for (int j = 0; j < columns; ++j) target[j] -= update[j];
    }
  }
  for (int s = supernodes - 1; s >= 0; --s) {  // L^T x = z
    const Supernode n = supernode(l, s);
    double* x1 = row(n.first);
    double* e = scratch.data();
    if (in_place(n)) {  // x1 = L1^-T z1 in place, then x1 -= (L2 L1^-1)^T x2
      dtrmm_("R", "L", "N", "N", &columns, &n.nscol, &one, n.block, &n.nsrow, x1, &stride);
      subtract_transposed_below(n, e);
      continue;
    }
    if (inverted) {  // x1 = S^T [z1; -x2]
      for (int i = 0; i < n.nscol; ++i)
        std::copy_n(row(n.first + i), columns, e + std::size_t(i) * columns);
      for (int i = 0; i < n.below; ++i) {
        const double* source = row(n.rows_below[i]);
        double* negated = e + std::size_t(n.nscol + i) * columns;
        for (int j = 0; j < columns; ++j) negated[j] = -source[j];
      }
      dgemm_("N", "N", &columns, &n.nscol, &n.nsrow, &one, e, &columns, n.block, &n.nsrow, &zero,
             x1, &stride);
      continue;
    }
    subtract_transposed_below(n, e);  // z1 -= L2^T x2, then x1 = L1^-T z1
    dtrsm_("R", "L", "N", "N", &columns, &n.nscol, &one, n.block, &n.nsrow, x1, &stride);
  }
}

// b := P b, row i becoming old row perm[i], in place along the cycles of perm (a fresh
// buffer of the size of b would cost as much in page faults as the copy itself).
void permute_rows(Eigen::Ref<RowMajorMatrixXd> b, const int* perm) {
  const Eigen::Index n = b.rows(), cols = b.cols();
  std::vector<char> done(static_cast<std::size_t>(n), 0);
  std::vector<double> carry(static_cast<std::size_t>(cols));
  for (Eigen::Index start = 0; start < n; ++start) {
    if (done[start]) continue;
    std::copy_n(b.row(start).data(), cols, carry.data());
    Eigen::Index j = start;
    for (; perm[j] != start; j = perm[j]) {
      b.row(j) = b.row(perm[j]);
      done[j] = 1;
    }
    std::copy_n(carry.data(), cols, b.row(j).data());
    done[j] = 1;
  }
}

}  // namespace

struct BlockCholesky::Impl {
  cholmod_common common;
  const Kernels kernels;
  cholmod_factor* factor = nullptr;
  std::vector<int> positions;  // inverse of factor->Perm
  bool factorized = false;
  mutable tbb::enumerable_thread_specific<std::vector<double>> scratch;

  explicit Impl(Kernels k) : kernels(k) {
    cholmod_start(&common);
    common.supernodal = CHOLMOD_SUPERNODAL;
    // METIS and CHOLMOD's own nested dissection, the one with the smaller factor kept. On a
    // 35k-tet Laplacian nested dissection gives 3.4M entries (METIS 3.9M, AMD 7.3M), and the
    // solves' cost is proportional to them.
    common.nmethods = 2;
    common.method[0].ordering = CHOLMOD_METIS;
    common.method[1].ordering = CHOLMOD_NESDIS;
    if (kernels == Kernels::triangular) {
      // Coarser supernodes than CHOLMOD's defaults (4/16/48 columns, 80/10/5 % zeros): fewer,
      // larger triangular solves for a few more explicit zeros (measured on a 35k-tet
      // Laplacian: nnz(L) with zeros 3.9M -> 4.9M, solves ~20 % faster). With the triangles
      // inverted small supernodes are no longer slow, and coarser ones (tried 8/24/64 and
      // 16/32/96 columns) only added zeros.
      common.nrelax[0] = 16;
      common.nrelax[1] = 32;
      common.nrelax[2] = 96;
      common.zrelax[1] = 0.2;
      common.zrelax[2] = 0.1;
    }
    common.print = 0;
  }
  ~Impl() {
    cholmod_free_factor(&factor, &common);
    cholmod_finish(&common);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  // y := (L L^T)^-1 y for y in the factor's row order, one block of columns per core.
  void solve_permuted(Eigen::Ref<RowMajorMatrixXd> y) const {
    const Eigen::Index cols = y.cols();
    const Eigen::Index threads = std::max(1, tbb::this_task_arena::max_concurrency());
    // Narrow blocks cost more per column (each streams the whole factor), but even 3 columns
    // per core finish sooner than 6 on one.
    const Eigen::Index blocks = std::min(threads, cols);
    const Eigen::Index width = (cols + blocks - 1) / blocks;
    const SingleThreadedBlas single_threaded_blas;
    tbb::parallel_for(Eigen::Index(0), blocks, [&](Eigen::Index b) {
      const Eigen::Index first = b * width, count = std::min(width, cols - first);
      if (count <= 0) return;
      supernodal_solve(*factor, kernels, y.data() + first, static_cast<int>(count),
                       static_cast<int>(y.outerStride()), scratch.local());
    });
  }

  const int* permutation() const { return static_cast<const int*>(factor->Perm); }
};

BlockCholesky::BlockCholesky(Kernels kernels) : impl_(std::make_unique<Impl>(kernels)) {}
BlockCholesky::~BlockCholesky() = default;
BlockCholesky::BlockCholesky(BlockCholesky&&) noexcept = default;
BlockCholesky& BlockCholesky::operator=(BlockCholesky&&) noexcept = default;

void BlockCholesky::analyze(const Eigen::SparseMatrix<double>& a) {
  if (a.rows() != a.cols()) throw std::invalid_argument("BlockCholesky: matrix is not square");
  if (!a.isCompressed()) return analyze(compressed(a));
  Impl& d = *impl_;
  cholmod_free_factor(&d.factor, &d.common);
  d.factorized = false;
  cholmod_sparse view = lower_view(a);
  d.factor = cholmod_analyze(&view, &d.common);
  if (!d.factor)
    throw std::runtime_error("CHOLMOD could not analyze a " + std::to_string(a.rows()) +
                             "-row matrix (status " + std::to_string(d.common.status) + ")");
  d.positions.resize(d.factor->n);
  for (int q = 0; q < static_cast<int>(d.factor->n); ++q) d.positions[d.permutation()[q]] = q;
}

bool BlockCholesky::factorize(const Eigen::SparseMatrix<double>& a) {
  if (!a.isCompressed()) return factorize(compressed(a));
  Impl& d = *impl_;
  if (!d.factor || static_cast<Eigen::Index>(d.factor->n) != a.rows()) analyze(a);
  cholmod_sparse view = lower_view(a);
  cholmod_factorize(&view, d.factor, &d.common);
  d.factorized = d.common.status == CHOLMOD_OK && d.factor->minor == d.factor->n &&
                 d.factor->is_super && d.factor->is_ll;
  if (d.factorized && d.kernels == Kernels::inverted) {
    const SingleThreadedBlas single_threaded_blas;
    invert_supernodes(*d.factor);
  }
  return d.factorized;
}

bool BlockCholesky::factorized() const { return impl_->factorized; }

Eigen::Index BlockCholesky::size() const {
  return impl_->factor ? static_cast<Eigen::Index>(impl_->factor->n) : 0;
}

namespace {
void check_solvable(bool factorized, Eigen::Index rows, Eigen::Index n) {
  if (!factorized) throw std::logic_error("BlockCholesky::solve before a successful factorize");
  if (rows != n)
    throw std::invalid_argument("BlockCholesky: right-hand side has " + std::to_string(rows) +
                                " rows, the matrix " + std::to_string(n));
}
}  // namespace

void BlockCholesky::solve_rows_in_place(Eigen::Ref<RowMajorMatrixXd> b) const {
  const Impl& d = *impl_;
  check_solvable(d.factorized, b.rows(), size());
  if (b.cols() == 0) return;
  permute_rows(b, d.permutation());
  d.solve_permuted(b);
  permute_rows(b, d.positions.data());
}

void BlockCholesky::solve_rows_in_factor_order(Eigen::Ref<RowMajorMatrixXd> b) const {
  const Impl& d = *impl_;
  check_solvable(d.factorized, b.rows(), size());
  if (b.cols() > 0) d.solve_permuted(b);
}

const std::vector<int>& BlockCholesky::factor_positions() const { return impl_->positions; }

void BlockCholesky::solve_in_place(Eigen::Ref<Eigen::MatrixXd> b) const {
  const Impl& d = *impl_;
  check_solvable(d.factorized, b.rows(), size());
  if (b.cols() == 0) return;
  RowMajorMatrixXd rows = b;
  solve_rows_in_place(rows);
  b = rows;
}

Eigen::MatrixXd BlockCholesky::solve(const Eigen::MatrixXd& b) const {
  Eigen::MatrixXd x = b;
  solve_in_place(x);
  return x;
}

}  // namespace pf
