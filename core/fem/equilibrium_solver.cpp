#include "core/fem/equilibrium_solver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pf {

namespace {
std::string list_of(const std::vector<int>& indices) {
  std::string list;
  for (std::size_t i = 0; i < std::min<std::size_t>(indices.size(), 20); ++i)
    list += (i ? ", " : "") + std::to_string(indices[i]);
  if (indices.size() > 20) list += ", ...";
  return list;
}

double max_abs(const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }
}  // namespace

EquilibriumSolver::EquilibriumSolver(const ElasticModel& model,
                                     std::vector<AttachmentSpring> springs, std::vector<int> pinned,
                                     EquilibriumSettings settings)
    : model_(model),
      springs_(std::move(springs)),
      pinned_(std::move(pinned)),
      settings_(settings),
      system_(model.hessian_pattern()) {
  // A failed factorization is an expected outcome (the exact Hessian is indefinite far from
  // equilibrium) that the solver handles: keep CHOLMOD quiet about it.
  cholesky_.cholmod().print = 0;
  validate_springs(springs_, model_.tets());
  const int dofs = 3 * model_.vertex_count();
  is_pinned_.assign(dofs, 0);
  for (const int dof : pinned_) {
    if (dof < 0 || dof >= dofs) {
      throw std::invalid_argument("equilibrium solver: pinned coordinate " + std::to_string(dof) +
                                  " is not one of the " + std::to_string(dofs) + " coordinates");
    }
    is_pinned_[dof] = 1;
  }
  SparseMatrixd springs_only = model_.hessian_pattern();
  add_spring_hessian(springs_, model_.tets(), springs_only);
  spring_hessian_values_.assign(springs_only.valuePtr(),
                                springs_only.valuePtr() + springs_only.nonZeros());
  for (int col = 0; col < system_.outerSize(); ++col)
    for (SparseMatrixd::InnerIterator it(system_, col); it; ++it) {
      const int position = static_cast<int>(&it.valueRef() - system_.valuePtr());
      if (it.row() == col && is_pinned_[col]) {
        pinned_diagonal_positions_.push_back(position);
      } else if (is_pinned_[it.row()] || is_pinned_[col]) {
        pinned_off_diagonal_positions_.push_back(position);
      }
    }
}

double EquilibriumSolver::force_scale() const {
  return model_.material().youngs_modulus * model_.size() * model_.size();
}

double EquilibriumSolver::total_energy(const Eigen::VectorXd& x, const Eigen::VectorXd& s) const {
  return model_.energy(x, s) + spring_energy(springs_, model_.tets(), x);
}

Eigen::VectorXd EquilibriumSolver::total_gradient(const Eigen::VectorXd& x,
                                                  const Eigen::VectorXd& s) const {
  Eigen::VectorXd g = model_.gradient(x, s);
  add_spring_gradient(springs_, model_.tets(), x, g);
  return g;
}

SparseMatrixd EquilibriumSolver::total_hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& s,
                                               HessianKind kind) const {
  SparseMatrixd K = model_.hessian(x, s, kind);
  for (Eigen::Index p = 0; p < K.nonZeros(); ++p) K.valuePtr()[p] += spring_hessian_values_[p];
  return K;
}

Eigen::VectorXd EquilibriumSolver::free_gradient(const Eigen::VectorXd& x,
                                                 const Eigen::VectorXd& s) const {
  Eigen::VectorXd g = total_gradient(x, s);
  for (const int dof : pinned_) g(dof) = 0.0;
  return g;
}

void EquilibriumSolver::assemble_system(const Eigen::VectorXd& x, const Eigen::VectorXd& s,
                                        HessianKind kind) {
  model_.assemble_hessian(x, s, kind, system_);
  double* values = system_.valuePtr();
  for (Eigen::Index p = 0; p < system_.nonZeros(); ++p) values[p] += spring_hessian_values_[p];
  // Pinned coordinates get identity rows and columns: their Newton step is zero.
  for (const int p : pinned_off_diagonal_positions_) values[p] = 0.0;
  for (const int p : pinned_diagonal_positions_) values[p] = 1.0;
}

bool EquilibriumSolver::factorize() {
  if (!analyzed_) {
    cholesky_.analyzePattern(system_);
    analyzed_ = true;
  }
  cholesky_.factorize(system_);
  return cholesky_.info() == Eigen::Success;
}

EquilibriumResult EquilibriumSolver::solve(const Eigen::VectorXd& s,
                                           const Eigen::VectorXd& x_start) {
  if (x_start.size() != 3 * model_.vertex_count() || s.size() != 6 * model_.tet_count()) {
    throw std::invalid_argument("equilibrium solver: expected " +
                                std::to_string(3 * model_.vertex_count()) + " coordinates and " +
                                std::to_string(6 * model_.tet_count()) +
                                " plastic strain values, got " + std::to_string(x_start.size()) +
                                " and " + std::to_string(s.size()));
  }
  const std::vector<int> bad_strains = model_.non_positive_plastic_strains(s);
  if (!bad_strains.empty()) {
    throw std::invalid_argument("equilibrium solver: the plastic strain of " +
                                std::to_string(bad_strains.size()) +
                                " tets has det Fp <= 0: tets " + list_of(bad_strains));
  }
  EquilibriumResult result;
  result.x = x_start;
  result.force_scale = force_scale();
  const std::vector<int> inverted = model_.inverted_tets(x_start);
  if (!inverted.empty()) {
    result.reason = "the starting shape has " + std::to_string(inverted.size()) +
                    " inverted tets: " + list_of(inverted);
    return result;
  }
  Eigen::VectorXd& x = result.x;
  double energy = total_energy(x, s);
  Eigen::VectorXd g = free_gradient(x, s);
  result.energy = energy;
  result.residual = max_abs(g);
  const double tolerance = settings_.relative_tolerance * result.force_scale;
  // After an indefinite exact Hessian, wait for the residual to drop tenfold before trying the
  // exact one again: each refused factorization costs nearly a full one.
  double exact_below = settings_.exact_hessian_below * result.force_scale;
  const double chord_below = settings_.reuse_factorization_below * result.force_scale;
  bool factor_is_exact_hessian = false;  // of an earlier iterate of this solve
  double previous_residual = std::numeric_limits<double>::infinity();
  while (true) {
    if (!std::isfinite(energy) || !std::isfinite(result.residual)) {
      result.reason = "the energy or the forces are not finite";
      return result;
    }
    if (result.residual <= tolerance) {
      result.converged = true;
      result.reason = "converged";
      return result;
    }
    if (result.iterations >= settings_.max_iterations) {
      result.reason = "iteration cap of " + std::to_string(settings_.max_iterations) +
                      " reached with relative residual " +
                      std::to_string(result.relative_residual());
      return result;
    }
    ++result.iterations;
    const bool chord = factor_is_exact_hessian && result.residual <= chord_below &&
                       result.residual <= 0.1 * previous_residual;
    previous_residual = result.residual;
    HessianKind kind = result.residual > exact_below ? HessianKind::projected : HessianKind::exact;
    Eigen::VectorXd step;
    // The earlier exact Hessian is positive definite: its step descends.
    if (chord) step = -cholesky_.solve(g);
    while (!chord) {
      assemble_system(x, s, kind);
      if (factorize()) {
        step = -cholesky_.solve(g);
        // An exact Hessian that is positive definite gives a descent direction; a projected one
        // is the fallback when it is not.
        if (g.dot(step) < 0.0) break;
      }
      if (kind == HessianKind::projected) {
        result.reason = "the projected Hessian is singular: is the object attached or pinned?";
        return result;
      }
      ++result.rejected_exact_hessians;
      exact_below = std::min(exact_below, 0.1 * result.residual);
      kind = HessianKind::projected;
    }
    if (chord) {
      ++result.chord_iterations;
    } else {
      factor_is_exact_hessian = kind == HessianKind::exact;
      if (kind == HessianKind::projected) ++result.projected_iterations;
    }
    const double slope = g.dot(step);
    double eta = 1.0;
    bool accepted = false;
    for (int halving = 0; halving <= settings_.max_step_halvings; ++halving, eta *= 0.5) {
      const Eigen::VectorXd trial = x + eta * step;
      if (model_.has_inverted_tet(trial)) continue;
      const double trial_energy = total_energy(trial, s);
      if (!std::isfinite(trial_energy)) continue;
      const bool decreases = trial_energy <= energy + 1e-4 * eta * slope;
      // Near the solution energy differences drown in round-off; accept a step that reduces
      // the forces instead.
      const bool within_round_off =
          std::abs(trial_energy - energy) <= 1e-11 * (std::abs(energy) + std::abs(trial_energy));
      if (!decreases && !within_round_off) continue;
      Eigen::VectorXd trial_gradient = free_gradient(trial, s);
      if (!decreases && !(max_abs(trial_gradient) < result.residual)) continue;
      x = trial;
      energy = trial_energy;
      g = std::move(trial_gradient);
      accepted = true;
      break;
    }
    result.energy = energy;
    result.residual = max_abs(g);
    if (!accepted && chord) {  // the earlier Hessian misleads here: take a fresh one
      factor_is_exact_hessian = false;
      continue;
    }
    if (!accepted) {
      result.reason =
          "the line search found no admissible step that lowers the energy "
          "(relative residual " +
          std::to_string(result.relative_residual()) + ")";
      return result;
    }
  }
}

}  // namespace pf
