#include "core/fit/gauss_newton_step.h"

#include "core/numerics/stopwatch.h"

#include <Eigen/QR>
#include <tbb/parallel_for.h>

namespace pf {

namespace {

// Identity rows and columns at the pinned coordinates.
void pin_rows_and_columns(const std::vector<char>& is_pinned, SparseMatrixd& K) {
  for (int col = 0; col < K.outerSize(); ++col)
    for (SparseMatrixd::InnerIterator it(K, col); it; ++it)
      if (is_pinned[it.row()] || is_pinned[col]) it.valueRef() = it.row() == col ? 1.0 : 0.0;
}

}  // namespace

EquilibriumLinearization::EquilibriumLinearization(const EquilibriumSolver& solver)
    : solver_(solver), plastic_derivative_(solver.model().plastic_derivative_pattern()) {
  is_pinned_.assign(3 * static_cast<std::size_t>(solver.model().vertex_count()), 0);
  for (const int dof : solver.pinned()) is_pinned_[dof] = 1;
}

template <typename Dense>
void EquilibriumLinearization::zero_pinned_rows(Dense& b) const {
  for (const int dof : solver_.pinned()) b.row(dof).setZero();
}

bool EquilibriumLinearization::linearize(const Eigen::VectorXd& x, const Eigen::VectorXd& s) {
  PhaseTimer watch(timings_.factorization);
  stiffness_ = solver_.total_hessian(x, s, HessianKind::exact);
  if (!solver_.pinned().empty()) pin_rows_and_columns(is_pinned_, stiffness_);
  // The symbolic analysis of the first call is kept: K's pattern is the mesh's.
  const bool factorized = cholesky_.factorize(stiffness_);
  solver_.model().assemble_gradient_plastic_derivative(x, s, plastic_derivative_);
  return factorized;
}

Eigen::MatrixXd EquilibriumLinearization::marker_jacobian(const SparseMatrixd& rows) {
  if (!cholesky_.factorized()) throw std::logic_error("marker_jacobian: K is not factorized");
  PhaseTimer watch(timings_.z_solves);
  RowMajorMatrixXd y = RowMajorMatrixXd(rows.transpose());
  zero_pinned_rows(y);
  cholesky_.solve_rows_in_place(y);
  const Eigen::MatrixXd yt = y.transpose();  // rows x 3n
  const SparseMatrixd& d = plastic_derivative_;
  Eigen::MatrixXd z(rows.rows(), d.cols());
  // Column j of Z = -Yᵀ D(:, j): D has 12 entries per column (the tet's four vertices).
  tbb::parallel_for(Eigen::Index(0), d.cols(), [&](Eigen::Index j) {
    auto column = z.col(j);
    column.setZero();
    for (SparseMatrixd::InnerIterator it(d, j); it; ++it)
      column.noalias() -= it.value() * yt.col(it.row());
  });
  return z;
}

Eigen::MatrixXd EquilibriumLinearization::uniform_marker_jacobian(const SparseMatrixd& rows) {
  if (!cholesky_.factorized())
    throw std::logic_error("uniform_marker_jacobian: K is not factorized");
  PhaseTimer watch(timings_.z_solves);
  const SparseMatrixd& d = plastic_derivative_;
  Eigen::MatrixXd du = Eigen::MatrixXd::Zero(d.rows(), 6);
  for (Eigen::Index j = 0; j < d.cols(); ++j)
    for (SparseMatrixd::InnerIterator it(d, j); it; ++it) du(it.row(), j % 6) += it.value();
  zero_pinned_rows(du);
  return -(rows * cholesky_.solve(du));
}

Eigen::VectorXd EquilibriumLinearization::shape_change(const Eigen::VectorXd& ds) {
  if (!cholesky_.factorized()) throw std::logic_error("shape_change: K is not factorized");
  PhaseTimer watch(timings_.shape_changes);
  Eigen::VectorXd force_change = plastic_derivative_ * ds;
  zero_pinned_rows(force_change);
  return -cholesky_.solve(force_change);
}

Eigen::VectorXd objective_gradient(const WoodburySolver& woodbury, const Eigen::MatrixXd& z,
                                   const Eigen::VectorXd& s,
                                   const Eigen::VectorXd& scaled_residuals) {
  Eigen::VectorXd g = woodbury.apply_laplacian(woodbury.apply_laplacian(s));
  if (z.rows() > 0) g.noalias() += z.transpose() * scaled_residuals;
  return g;
}

GaussNewtonDirection gauss_newton_direction(WoodburySolver& woodbury, Eigen::MatrixXd z,
                                            const Eigen::VectorXd& s,
                                            const Eigen::VectorXd& scaled_residuals) {
  const Eigen::VectorXd h = -objective_gradient(woodbury, z, s, scaled_residuals);
  woodbury.prepare(std::move(z));
  const WoodburySolution solution = woodbury.solve(h);
  return {solution.y, solution.relative_residual, solution.refinement_steps};
}

Eigen::VectorXd uniform_gauss_newton_direction(const Eigen::MatrixXd& zu,
                                               const Eigen::VectorXd& scaled_residuals,
                                               int tet_count) {
  const Eigen::Matrix<double, 6, 6> normal = zu.transpose() * zu;
  const Eigen::Matrix<double, 6, 1> rhs = -(zu.transpose() * scaled_residuals);
  // Markers may leave some uniform directions unseen (e.g. only two attachments): the
  // minimum-norm solution leaves those components unchanged.
  Eigen::CompleteOrthogonalDecomposition<Eigen::Matrix<double, 6, 6>> decomposition;
  decomposition.setThreshold(1e-12);
  decomposition.compute(normal);
  const Eigen::Matrix<double, 6, 1> c = decomposition.solve(rhs);
  Eigen::VectorXd ds(6 * static_cast<Eigen::Index>(tet_count));
  for (int t = 0; t < tet_count; ++t) ds.segment<6>(6 * t) = c;
  return ds;
}

}  // namespace pf
