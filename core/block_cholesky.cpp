#include "core/block_cholesky.h"

#include <cholmod.h>
#include <dlfcn.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

extern "C" {
void dtrsm_(const char* side, const char* uplo, const char* trans, const char* diag, const int* m,
            const int* n, const double* alpha, const double* a, const int* lda, double* b,
            const int* ldb);
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
            const double* beta, double* c, const int* ldc);
}

namespace pf {

namespace {

// Fewer columns per block than this make the BLAS calls on the small supernodes dominate
// (measured: 16 columns cost ~2x per column what 300 do on a 35k-tet Laplacian factor).
constexpr Eigen::Index kMinBlockColumns = 32;

// OpenBLAS runs single-threaded while the blocks run in parallel: its own threads on top of
// ours oversubscribe the cores, and its spin-waiting made the solves 3-4x slower in wall time
// on a busy machine. Looked up at run time: the BLAS behind CHOLMOD may not be OpenBLAS.
class SingleThreadedBlas {
 public:
  SingleThreadedBlas() {
    using Get = int (*)();
    const auto get = reinterpret_cast<Get>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    set_ = reinterpret_cast<Set>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    if (get && set_) {
      threads_ = get();
      if (threads_ > 1) set_(1);
    }
  }
  ~SingleThreadedBlas() {
    if (set_ && threads_ > 1) set_(threads_);
  }
  SingleThreadedBlas(const SingleThreadedBlas&) = delete;
  SingleThreadedBlas& operator=(const SingleThreadedBlas&) = delete;

 private:
  using Set = void (*)(int);
  Set set_ = nullptr;
  int threads_ = 0;
};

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

// L L^T x = y in place for `columns` right-hand sides held row-major in x (row stride
// `stride`, rows in the factor's permuted order). Supernode s is a dense column-major block
// of nsrow x nscol at L->x + px[s]: the triangle L1 on its columns, then L2 on the rows
// listed in L->s. In BLAS terms the right-hand sides are X^T (columns x n, leading dimension
// `stride`), so L1^-1 X1 becomes X1^T L1^-T, and so on. `scratch` holds L2 X1 (or the
// gathered rows for L2^T), columns x off-diagonal rows.
void supernodal_solve(const cholmod_factor& l, double* x, int columns, int stride,
                      std::vector<double>& scratch) {
  const int* super = static_cast<const int*>(l.super);
  const int* pi = static_cast<const int*>(l.pi);
  const int* px = static_cast<const int*>(l.px);
  const int* row_index = static_cast<const int*>(l.s);
  const double* values = static_cast<const double*>(l.x);
  const int supernodes = static_cast<int>(l.nsuper);
  const double one = 1.0, minus_one = -1.0, zero = 0.0;
  const auto block = [&](int s, int& first, int& nscol, int& nsrow, int& below) {
    first = super[s];
    nscol = super[s + 1] - first;
    nsrow = pi[s + 1] - pi[s];
    below = nsrow - nscol;
    scratch.resize(std::max<std::size_t>(scratch.size(), std::size_t(below) * columns));
  };
  for (int s = 0; s < supernodes; ++s) {  // L z = y
    int first, nscol, nsrow, below;
    block(s, first, nscol, nsrow, below);
    const double* l1 = values + px[s];
    double* x1 = x + std::size_t(first) * stride;
    dtrsm_("R", "L", "T", "N", &columns, &nscol, &one, l1, &nsrow, x1, &stride);
    if (below == 0) continue;
    double* e = scratch.data();
    dgemm_("N", "T", &columns, &below, &nscol, &one, x1, &stride, l1 + nscol, &nsrow, &zero, e,
           &columns);
    const int* rows = row_index + pi[s] + nscol;
    for (int i = 0; i < below; ++i) {
      double* target = x + std::size_t(rows[i]) * stride;
      const double* update = e + std::size_t(i) * columns;
      for (int j = 0; j < columns; ++j) target[j] -= update[j];
    }
  }
  for (int s = supernodes - 1; s >= 0; --s) {  // L^T x = z
    int first, nscol, nsrow, below;
    block(s, first, nscol, nsrow, below);
    const double* l1 = values + px[s];
    double* x1 = x + std::size_t(first) * stride;
    if (below > 0) {
      double* e = scratch.data();
      const int* rows = row_index + pi[s] + nscol;
      for (int i = 0; i < below; ++i)
        std::copy_n(x + std::size_t(rows[i]) * stride, columns, e + std::size_t(i) * columns);
      dgemm_("N", "N", &columns, &nscol, &below, &minus_one, e, &columns, l1 + nscol, &nsrow, &one,
             x1, &stride);
    }
    dtrsm_("R", "L", "N", "N", &columns, &nscol, &one, l1, &nsrow, x1, &stride);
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

// The inverse: row perm[i] becoming old row i.
void unpermute_rows(Eigen::Ref<RowMajorMatrixXd> b, const int* perm) {
  std::vector<int> inverse(static_cast<std::size_t>(b.rows()));
  for (int i = 0; i < static_cast<int>(b.rows()); ++i) inverse[perm[i]] = i;
  permute_rows(b, inverse.data());
}

}  // namespace

struct BlockCholesky::Impl {
  cholmod_common common;
  cholmod_factor* factor = nullptr;
  bool factorized = false;
  mutable tbb::enumerable_thread_specific<std::vector<double>> scratch;

  Impl() {
    cholmod_start(&common);
    common.supernodal = CHOLMOD_SUPERNODAL;
    // Coarser supernodes than CHOLMOD's defaults (4/16/48 columns, 80/10/5 % zeros): fewer,
    // larger BLAS calls in the solves for a few more explicit zeros (measured on a 35k-tet
    // Laplacian: nnz(L) with zeros 3.9M -> 4.9M, solves ~20 % faster).
    common.nrelax[0] = 16;
    common.nrelax[1] = 32;
    common.nrelax[2] = 96;
    common.zrelax[1] = 0.2;
    common.zrelax[2] = 0.1;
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
    const Eigen::Index blocks =
        std::max<Eigen::Index>(1, std::min(threads, cols / kMinBlockColumns));
    const Eigen::Index width = (cols + blocks - 1) / blocks;
    const SingleThreadedBlas single_threaded_blas;
    tbb::parallel_for(Eigen::Index(0), blocks, [&](Eigen::Index b) {
      const Eigen::Index first = b * width, count = std::min(width, cols - first);
      if (count <= 0) return;
      supernodal_solve(*factor, y.data() + first, static_cast<int>(count),
                       static_cast<int>(y.outerStride()), scratch.local());
    });
  }

  const int* permutation() const { return static_cast<const int*>(factor->Perm); }
};

BlockCholesky::BlockCholesky() : impl_(std::make_unique<Impl>()) {}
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
}

bool BlockCholesky::factorize(const Eigen::SparseMatrix<double>& a) {
  if (!a.isCompressed()) return factorize(compressed(a));
  Impl& d = *impl_;
  if (!d.factor || static_cast<Eigen::Index>(d.factor->n) != a.rows()) analyze(a);
  cholmod_sparse view = lower_view(a);
  cholmod_factorize(&view, d.factor, &d.common);
  d.factorized = d.common.status == CHOLMOD_OK && d.factor->minor == d.factor->n &&
                 d.factor->is_super && d.factor->is_ll;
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
  unpermute_rows(b, d.permutation());
}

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
