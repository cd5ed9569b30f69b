#include "core/fit/woodbury_solver.h"

#include "core/fit/plastic_laplacian.h"
#include "core/numerics/block_cholesky.h"
#include "core/numerics/single_threaded_blas.h"

#include <Eigen/LU>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

// OpenBLAS (through CHOLMOD's BLAS) runs the large dense products, W^T W and those with Z,
// threaded and with the machine's widest vector units; Eigen's own kernels here would be
// single-threaded SSE2.
extern "C" void dsyrk_(const char* uplo, const char* trans, const int* n, const int* k,
                       const double* alpha, const double* a, const int* lda, const double* beta,
                       double* c, const int* ldc);
extern "C" void dgemv_(const char* trans, const int* m, const int* n, const double* alpha,
                       const double* a, const int* lda, const double* x, const int* incx,
                       const double* beta, double* y, const int* incy);

namespace pf {

namespace {

using Components = Eigen::Matrix<double, Eigen::Dynamic, 6>;  // column k = component k of s
using TetMajor = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>;

Components components_of(const Eigen::VectorXd& s, Eigen::Index m) {
  return Eigen::Map<const TetMajor>(s.data(), m, 6);
}

Eigen::VectorXd tet_major(const Components& c) {
  Eigen::VectorXd s(c.size());
  Eigen::Map<TetMajor>(s.data(), c.rows(), 6) = c;
  return s;
}

// C += alpha A^T A on the upper triangle (A row-major: to BLAS the column-major A^T). The rows
// are split into one block per core, each a single-threaded dsyrk into a Gram matrix of its
// own: OpenBLAS's threaded dsyrk on a 600-column A ran at 108 GFlop/s on two cores, two
// single-threaded ones at 77 each.
void add_gram_upper(const Eigen::Ref<const RowMajorMatrixXd>& a, double alpha, Eigen::MatrixXd& c) {
  const Eigen::Index k = a.cols();
  if (k == 0) return;
  const Eigen::Index blocks = std::max<Eigen::Index>(
      1, std::min<Eigen::Index>(tbb::this_task_arena::max_concurrency(), a.rows() / 256));
  const Eigen::Index height = (a.rows() + blocks - 1) / blocks;
  std::vector<Eigen::MatrixXd> partial(static_cast<std::size_t>(blocks - 1),
                                       Eigen::MatrixXd::Zero(k, k));
  const SingleThreadedBlas single_threaded_blas;
  tbb::parallel_for(Eigen::Index(0), blocks, [&](Eigen::Index b) {
    const Eigen::Index first = b * height, rows = std::min(height, a.rows() - first);
    if (rows <= 0) return;
    Eigen::MatrixXd& out = b == 0 ? c : partial[b - 1];
    const int n = static_cast<int>(k), depth = static_cast<int>(rows);
    const int lda = std::max(1, static_cast<int>(a.outerStride()));
    const int ldc = static_cast<int>(out.outerStride());
    const double one = 1.0;
    dsyrk_("U", "N", &n, &depth, &alpha, a.data() + first * a.outerStride(), &lda, &one, out.data(),
           &ldc);
  });
  for (const Eigen::MatrixXd& p : partial) c.triangularView<Eigen::Upper>() += p;
}

// y += op(A) x with op(A) = A or A^T: a pass over a Z of often a gigabyte, memory-bound, so
// worth both cores.
void add_product(const Eigen::Ref<const Eigen::MatrixXd>& a, bool transposed,
                 const Eigen::VectorXd& x, Eigen::VectorXd& y) {
  const int rows = static_cast<int>(a.rows()), cols = static_cast<int>(a.cols());
  const int lda = std::max(1, static_cast<int>(a.outerStride())), one_step = 1;
  const double one = 1.0;
  dgemv_(transposed ? "T" : "N", &rows, &cols, &one, a.data(), &lda, x.data(), &one_step, &one,
         y.data(), &one_step);
}

// The sum of every column of row-major g: one threaded pass (to BLAS, g is the column-major
// g^T).
Eigen::VectorXd column_sums(const Eigen::Ref<const RowMajorMatrixXd>& g) {
  Eigen::VectorXd sums = Eigen::VectorXd::Zero(g.cols());
  const Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> transposed(
      g.data(), g.cols(), g.rows(), Eigen::OuterStride<>(g.outerStride()));
  add_product(transposed, false, Eigen::VectorXd::Ones(g.rows()), sums);
  return sums;
}

Eigen::RowVectorXd column_means(const Eigen::Ref<const RowMajorMatrixXd>& g) {
  return column_sums(g).transpose() / static_cast<double>(g.rows());
}

// Whether the graph of the off-diagonal entries connects all rows (else L has more than 6
// nullspace vectors and the grounded Laplacian is singular).
bool is_connected(const Eigen::SparseMatrix<double>& a) {
  std::vector<char> seen(a.rows(), 0);
  std::vector<Eigen::Index> stack{0};
  seen[0] = 1;
  Eigen::Index reached = 1;
  while (!stack.empty()) {
    const Eigen::Index col = stack.back();
    stack.pop_back();
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, col); it; ++it) {
      if (it.value() != 0.0 && !seen[it.row()]) {
        seen[it.row()] = 1;
        ++reached;
        stack.push_back(it.row());
      }
    }
  }
  return reached == a.rows();
}

}  // namespace

struct WoodburySolver::Impl {
  Eigen::Index m = 0;
  std::array<double, 6> weight{};
  Eigen::SparseMatrix<double> laplacian;
  BlockCholesky grounded{BlockCholesky::Kernels::inverted};

  Eigen::MatrixXd z;
  Eigen::MatrixXd z_psi;  // Z Psi (k x 6)
  Eigen::PartialPivLU<Eigen::MatrixXd> capacitance;
  RowMajorMatrixXd component_buffer;
  bool prepared = false;

  // Lsc^+ applied to every column of g in place: the minimum-norm solution of Lsc x = g - mean.
  // Grounding tet 0 gives a solution with x_0 = 0 that also satisfies row 0 (columns of Lsc sum
  // to zero); the second mean removal makes it the one orthogonal to the constants.
  void apply_scalar_pseudo_inverse(Eigen::Ref<RowMajorMatrixXd> g) const {
    g.rowwise() -= column_means(g);
    grounded.solve_rows_in_place(g.bottomRows(m - 1));
    g.row(0).setZero();
    g.rowwise() -= column_means(g);
  }

  // Sum over the tets of each component of Z's rows times `factor` (k x 6): one pass over Z,
  // which as a column-major 6k x m matrix has row i + k c, column t for Z(i, 6 t + c).
  Eigen::MatrixXd component_sums(double factor) const {
    const Eigen::Index k = z.rows();
    const Eigen::Map<const Eigen::MatrixXd> by_tet(z.data(), 6 * k, m);
    Eigen::VectorXd sums = Eigen::VectorXd::Zero(6 * k);
    add_product(by_tet, false, Eigen::VectorXd::Constant(m, factor), sums);
    return Eigen::Map<const Eigen::MatrixXd>(sums.data(), k, 6);
  }

  // The right-hand sides of component c's Laplacian solve, minus their means (the first step
  // of Lsc^+): row t of Z_c^T (Z's column 6 t + c, contiguous in Z) for the grounded tets
  // t = 1..m-1, each at its row in the grounded factor's order.
  void gather_centred_component(int component, const Eigen::Ref<const Eigen::VectorXd>& mean,
                                RowMajorMatrixXd& w) const {
    const std::vector<int>& position = grounded.factor_positions();
    tbb::parallel_for(Eigen::Index(1), m, [&](Eigen::Index t) {
      w.row(position[t - 1]) = (z.col(6 * t + component) - mean).transpose();
    });
  }

  // B^-1 g = (L^2)^+ g - P_N g: (Lsc^+)^2 per component over the weight squared, minus the
  // component means (B acts as -I on the nullspace).
  Eigen::VectorXd base_inverse(const Eigen::VectorXd& g) const {
    const Eigen::Map<const TetMajor> c(g.data(), m, 6);
    RowMajorMatrixXd x = c;
    apply_scalar_pseudo_inverse(x);
    apply_scalar_pseudo_inverse(x);
    for (int j = 0; j < 6; ++j) x.col(j) /= weight[j] * weight[j];
    x.rowwise() -= column_means(c);
    Eigen::VectorXd out(g.size());
    Eigen::Map<TetMajor>(out.data(), m, 6) = x;
    return out;
  }

  Eigen::VectorXd woodbury(const Eigen::VectorXd& h) const;
};

WoodburySolver::WoodburySolver(const Eigen::SparseMatrix<double>& scalar_laplacian)
    : impl_(std::make_unique<Impl>()) {
  const Eigen::Index m = scalar_laplacian.rows();
  if (scalar_laplacian.cols() != m)
    throw std::invalid_argument("scalar tet Laplacian is not square");
  if (m < 2) throw std::invalid_argument("the plastic-strain fit needs at least 2 tets");
  if (!is_connected(scalar_laplacian)) {
    throw std::invalid_argument("the tet mesh is not face-connected (" + std::to_string(m) +
                                " tets): the plastic-strain Laplacian has more than 6 "
                                "constant fields in its nullspace");
  }
  impl_->m = m;
  impl_->weight = plastic_laplacian_weights();
  impl_->laplacian = scalar_laplacian;
  const Eigen::SparseMatrix<double> grounded = scalar_laplacian.bottomRightCorner(m - 1, m - 1);
  if (!impl_->grounded.factorize(grounded)) {
    throw std::invalid_argument("the tet Laplacian grounded at tet 0 is not positive definite");
  }
}

WoodburySolver::~WoodburySolver() = default;
WoodburySolver::WoodburySolver(WoodburySolver&&) noexcept = default;
WoodburySolver& WoodburySolver::operator=(WoodburySolver&&) noexcept = default;

Eigen::Index WoodburySolver::tet_count() const { return impl_->m; }

const Eigen::MatrixXd& WoodburySolver::marker_rows() const { return impl_->z; }

void WoodburySolver::prepare(Eigen::MatrixXd marker_rows) {
  Impl& d = *impl_;
  if (marker_rows.cols() != 6 * d.m) {
    throw std::invalid_argument("marker rows have " + std::to_string(marker_rows.cols()) +
                                " columns, expected 6 x " + std::to_string(d.m) + " tets");
  }
  if (!marker_rows.allFinite()) throw std::invalid_argument("marker rows are not finite");
  d.prepared = false;
  d.z = std::move(marker_rows);
  const Eigen::Index k = d.z.rows();

  // M = [[I + W^T W - (Z Psi)(Z Psi)^T, -Z Psi], [-(Z Psi)^T, 0]] with W = L^+ Z^T: one
  // component at a time, so only one m x k block of W is ever held.
  d.z_psi = d.component_sums(1.0 / std::sqrt(static_cast<double>(d.m)));
  const Eigen::MatrixXd means = d.z_psi / std::sqrt(static_cast<double>(d.m));
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(k, k);
  // Lsc^+ Z_c^T for the grounded tets, in the factor's row order (the Gram matrix does not
  // depend on it), in a buffer kept across iterations: fresh pages of a few hundred megabytes
  // cost as much in page faults as filling them.
  RowMajorMatrixXd& w = d.component_buffer;
  w.resize(d.m - 1, k);
  for (int c = 0; c < 6; ++c) {
    d.gather_centred_component(c, means.col(c), w);
    d.grounded.solve_rows_in_factor_order(w);
    // The solution's mean over all m tets (tet 0's entry is 0) comes out as a rank-one term,
    // (W - 1 mu^T)^T (W - 1 mu^T) = W^T W - m mu mu^T: a pass over W less than subtracting it.
    const Eigen::VectorXd mu = column_sums(w) / static_cast<double>(d.m);
    const double scale = 1.0 / (d.weight[c] * d.weight[c]);
    add_gram_upper(w, scale, gram);
    gram.selfadjointView<Eigen::Upper>().rankUpdate(mu, -scale * static_cast<double>(d.m));
  }
  Eigen::MatrixXd capacitance = Eigen::MatrixXd::Zero(k + 6, k + 6);
  capacitance.topLeftCorner(k, k) = gram.selfadjointView<Eigen::Upper>();
  capacitance.topLeftCorner(k, k).diagonal().array() += 1.0;
  capacitance.topLeftCorner(k, k) -= d.z_psi * d.z_psi.transpose();
  capacitance.topRightCorner(k, 6) = -d.z_psi;
  capacitance.bottomLeftCorner(6, k) = -d.z_psi.transpose();
  // Symmetric indefinite (zero block for the psi rows): LU, not Cholesky.
  d.capacitance.compute(capacitance);
  d.prepared = true;
}

Eigen::VectorXd WoodburySolver::Impl::woodbury(const Eigen::VectorXd& h) const {
  const Eigen::Index k = z.rows();
  const double inv_sqrt_m = 1.0 / std::sqrt(static_cast<double>(m));
  const auto psi_t = [&](const Eigen::VectorXd& s) -> Eigen::Matrix<double, 6, 1> {
    return components_of(s, m).colwise().sum().transpose() * inv_sqrt_m;
  };
  // y = B^-1 h - B^-1 Zhat^T M^-1 Zhat B^-1 h, with B^-1 Psi = -Psi.
  const Eigen::VectorXd b = base_inverse(h);
  Eigen::VectorXd u(k + 6);
  Eigen::VectorXd zb = Eigen::VectorXd::Zero(k);
  add_product(z, false, b, zb);
  u.head(k) = zb;
  u.tail<6>() = psi_t(b);
  const Eigen::VectorXd v = capacitance.solve(u);
  Eigen::VectorXd zt_v = Eigen::VectorXd::Zero(6 * m);
  add_product(z, true, Eigen::VectorXd(v.head(k)), zt_v);
  Eigen::VectorXd y = b - base_inverse(zt_v);
  Components psi_v = Components::Constant(m, 6, inv_sqrt_m);
  for (int j = 0; j < 6; ++j) psi_v.col(j) *= v(k + j);
  y += tet_major(psi_v);
  return y;
}

WoodburySolution WoodburySolver::solve(const Eigen::VectorXd& h,
                                       const WoodburyOptions& options) const {
  const Impl& d = *impl_;
  if (!d.prepared) throw std::logic_error("WoodburySolver::solve called before prepare");
  if (h.size() != 6 * d.m) {
    throw std::invalid_argument("right-hand side has " + std::to_string(h.size()) +
                                " entries, expected " + std::to_string(6 * d.m));
  }
  const double h_norm = h.norm();
  WoodburySolution out;
  if (h_norm == 0.0) {
    out.y = Eigen::VectorXd::Zero(h.size());
    return out;
  }
  out.y = d.woodbury(h);
  Eigen::VectorXd residual = h - apply_hessian(out.y);
  out.relative_residual = residual.norm() / h_norm;
  while (out.relative_residual > options.target_relative_residual &&
         out.refinement_steps < options.max_refinement_steps) {
    Eigen::VectorXd y = out.y + d.woodbury(residual);
    Eigen::VectorXd r = h - apply_hessian(y);
    const double relative = r.norm() / h_norm;
    if (!(relative < out.relative_residual)) break;  // at the round-off floor
    const bool stagnating = relative > 0.5 * out.relative_residual;
    out.y = std::move(y);
    residual = std::move(r);
    out.relative_residual = relative;
    ++out.refinement_steps;
    if (stagnating) break;  // near the floor of |h - H y| itself: more steps buy nothing
  }
  return out;
}

Eigen::VectorXd WoodburySolver::apply_laplacian(const Eigen::VectorXd& s) const {
  const Impl& d = *impl_;
  // Tet-major s is an m x 6 row-major matrix: no reordering needed.
  Eigen::VectorXd ls(s.size());
  Eigen::Map<TetMajor> out(ls.data(), d.m, 6);
  out.noalias() = d.laplacian * Eigen::Map<const TetMajor>(s.data(), d.m, 6);
  out.array().rowwise() *= Eigen::Map<const Eigen::Array<double, 1, 6>>(d.weight.data());
  return ls;
}

Eigen::VectorXd WoodburySolver::apply_hessian(const Eigen::VectorXd& y) const {
  const Impl& d = *impl_;
  Eigen::VectorXd hy = apply_laplacian(apply_laplacian(y));
  if (d.z.rows() > 0) {
    Eigen::VectorXd zy = Eigen::VectorXd::Zero(d.z.rows());
    add_product(d.z, false, y, zy);
    add_product(d.z, true, zy, hy);
  }
  return hy;
}

Eigen::VectorXd WoodburySolver::apply_base(const Eigen::VectorXd& s) const {
  const Impl& d = *impl_;
  Components bs = components_of(apply_laplacian(apply_laplacian(s)), d.m);
  bs.rowwise() -= components_of(s, d.m).colwise().mean();
  return tet_major(bs);
}

Eigen::VectorXd WoodburySolver::apply_base_inverse(const Eigen::VectorXd& g) const {
  return impl_->base_inverse(g);
}

}  // namespace pf
