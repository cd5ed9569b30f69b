#include "core/block_cholesky.h"

#include <cholmod.h>
#include <dlfcn.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>

namespace pf {

namespace {

// Columns per block: measured on a 35k-tet Laplacian factor, per-column time falls from 1 to
// ~64 columns and rises again beyond.
constexpr Eigen::Index kMaxBlockColumns = 64;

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

// One thread's CHOLMOD workspace, with the solution and scratch buffers kept between blocks.
struct Workspace {
  cholmod_common common;
  cholmod_dense *x = nullptr, *y = nullptr, *e = nullptr;
  Workspace() {
    cholmod_start(&common);
    common.print = 0;
  }
  ~Workspace() {
    cholmod_free_dense(&x, &common);
    cholmod_free_dense(&y, &common);
    cholmod_free_dense(&e, &common);
    cholmod_finish(&common);
  }
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;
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

}  // namespace

struct BlockCholesky::Impl {
  cholmod_common common;
  cholmod_factor* factor = nullptr;
  bool factorized = false;
  mutable tbb::enumerable_thread_specific<Workspace> workspaces;

  Impl() {
    cholmod_start(&common);
    common.supernodal = CHOLMOD_SUPERNODAL;
    common.print = 0;
  }
  ~Impl() {
    cholmod_free_factor(&factor, &common);
    cholmod_finish(&common);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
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
  d.factorized = d.common.status == CHOLMOD_OK && d.factor->minor == d.factor->n;
  return d.factorized;
}

bool BlockCholesky::factorized() const { return impl_->factorized; }

Eigen::Index BlockCholesky::size() const {
  return impl_->factor ? static_cast<Eigen::Index>(impl_->factor->n) : 0;
}

void BlockCholesky::solve_in_place(Eigen::Ref<Eigen::MatrixXd> b) const {
  const Impl& d = *impl_;
  if (!d.factorized) throw std::logic_error("BlockCholesky::solve before a successful factorize");
  const Eigen::Index n = size();
  if (b.rows() != n)
    throw std::invalid_argument("BlockCholesky: right-hand side has " + std::to_string(b.rows()) +
                                " rows, the matrix " + std::to_string(n));
  const Eigen::Index cols = b.cols();
  if (cols == 0) return;
  // As few blocks of at most kMaxBlockColumns as give every thread the same number.
  const Eigen::Index threads = std::max(1, tbb::this_task_arena::max_concurrency());
  const Eigen::Index rounds =
      (cols + threads * kMaxBlockColumns - 1) / (threads * kMaxBlockColumns);
  const Eigen::Index block = (cols + threads * rounds - 1) / (threads * rounds);
  const Eigen::Index blocks = (cols + block - 1) / block;
  std::atomic<bool> failed{false};
  const SingleThreadedBlas single_threaded_blas;
  tbb::parallel_for(Eigen::Index(0), blocks, [&](Eigen::Index j) {
    Workspace& w = d.workspaces.local();
    const Eigen::Index first = j * block, count = std::min(block, cols - first);
    auto columns = b.middleCols(first, count);
    cholmod_dense rhs{};
    rhs.nrow = static_cast<size_t>(n);
    rhs.ncol = static_cast<size_t>(count);
    rhs.nzmax = static_cast<size_t>(n * count);
    rhs.d = static_cast<size_t>(b.outerStride());
    rhs.x = columns.data();
    rhs.xtype = CHOLMOD_REAL;
    rhs.dtype = CHOLMOD_DOUBLE;
    if (!cholmod_solve2(CHOLMOD_A, d.factor, &rhs, nullptr, &w.x, nullptr, &w.y, &w.e, &w.common)) {
      failed = true;
      return;
    }
    columns = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>(
        static_cast<const double*>(w.x->x), n, count,
        Eigen::OuterStride<>(static_cast<Eigen::Index>(w.x->d)));
  });
  if (failed) throw std::runtime_error("CHOLMOD solve failed");
}

Eigen::MatrixXd BlockCholesky::solve(const Eigen::MatrixXd& b) const {
  Eigen::MatrixXd x = b;
  solve_in_place(x);
  return x;
}

}  // namespace pf
