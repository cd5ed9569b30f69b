#pragma once
// Static equilibrium of the plastically deformed mesh under attachment springs (paper Eq. 4/7):
// for a given s, find x with f_e(s, x) + f_a(x) = 0, i.e. minimise E(s, x) + E_a(x), by Newton's
// method with a backtracking line search on the total energy that never accepts an inverted tet.
// Far from equilibrium it uses per-tet projected Hessians, near it the exact Hessian (quadratic
// convergence). Linear systems: CHOLMOD supernodal Cholesky with the symbolic analysis of the
// fixed stiffness pattern done once per solver.
#include "core/fem/attachment_springs.h"
#include "core/fem/elastic_model.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Core>

#include <limits>
#include <string>
#include <vector>

namespace pf {

struct EquilibriumSettings {
  // Converged when max |gradient| over free coordinates <= relative_tolerance * E * size^2.
  double relative_tolerance = 1e-10;
  // Use the exact Hessian once the relative residual is below this.
  double exact_hessian_below = 1e-2;
  // Below this relative residual a Newton step reuses the factorization of the last exact
  // Hessian of the same solve (a chord step: no assembly, no factorization) for as long as each
  // step still shrinks the forces tenfold. So close to the solution the Hessian barely changes
  // between iterates and the chord steps converge nearly as fast as Newton's, while the
  // factorization is most of a Newton step's cost. 0 turns them off.
  double reuse_factorization_below = 1e-6;
  int max_iterations = 100;
  int max_step_halvings = 40;
};

struct EquilibriumResult {
  Eigen::VectorXd x;  // the last accepted shape (the equilibrium when converged)
  bool converged = false;
  // Newton iterations: one factorization each (plus the rejected ones), but the chord ones.
  int iterations = 0;
  int projected_iterations = 0;     // of which with projected Hessians
  int chord_iterations = 0;         // of which with an earlier exact Hessian's factorization
  int rejected_exact_hessians = 0;  // exact Hessians that were not positive definite
  double residual = std::numeric_limits<double>::infinity();  // max |gradient|, free coordinates
  double force_scale = 0.0;                                   // E * size^2
  double energy = 0.0;
  std::string reason;  // "converged" or why not

  double relative_residual() const { return residual / force_scale; }
};

class EquilibriumSolver {
 public:
  // `model` must outlive the solver. `pinned` lists coordinates (3 v + i) held at their starting
  // values, e.g. three_two_one_pinned_coordinates() for an un-attached object.
  EquilibriumSolver(const ElasticModel& model, std::vector<AttachmentSpring> springs,
                    std::vector<int> pinned = {}, EquilibriumSettings settings = {});
  EquilibriumSolver(const EquilibriumSolver&) = delete;
  EquilibriumSolver& operator=(const EquilibriumSolver&) = delete;

  // Throws std::invalid_argument for wrong sizes or a plastic strain with det Fp <= 0; every
  // other failure (inverted start, no descent, iteration cap) is reported in the result.
  EquilibriumResult solve(const Eigen::VectorXd& s, const Eigen::VectorXd& x_start);

  // Elastic + spring energy, its gradient (all coordinates) and Hessian (no pins applied).
  double total_energy(const Eigen::VectorXd& x, const Eigen::VectorXd& s) const;
  Eigen::VectorXd total_gradient(const Eigen::VectorXd& x, const Eigen::VectorXd& s) const;
  SparseMatrixd total_hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& s,
                              HessianKind kind = HessianKind::exact) const;

  const ElasticModel& model() const { return model_; }
  const std::vector<AttachmentSpring>& springs() const { return springs_; }
  const std::vector<int>& pinned() const { return pinned_; }
  double force_scale() const;

 private:
  void assemble_system(const Eigen::VectorXd& x, const Eigen::VectorXd& s, HessianKind kind);
  bool factorize();
  Eigen::VectorXd free_gradient(const Eigen::VectorXd& x, const Eigen::VectorXd& s) const;

  const ElasticModel& model_;
  std::vector<AttachmentSpring> springs_;
  std::vector<int> pinned_;
  std::vector<char> is_pinned_;
  EquilibriumSettings settings_;
  std::vector<double> spring_hessian_values_;  // in the stiffness pattern's value order
  std::vector<int> pinned_off_diagonal_positions_;
  std::vector<int> pinned_diagonal_positions_;
  SparseMatrixd system_;
  Eigen::CholmodSupernodalLLT<SparseMatrixd, Eigen::Lower> cholesky_;
  bool analyzed_ = false;
};

}  // namespace pf
