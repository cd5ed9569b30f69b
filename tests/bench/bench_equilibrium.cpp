// Benchmark (not a test): the cost of one equilibrium update against one CHOLMOD factorization
// of K on a muscle-like spindle attached at both ends (the Gauss-Newton line-search case).
// Usage: bench_equilibrium [length_cells=36] [cross_cells=13] [runs=5]
// 36 x 13 x 13 cells x 6 tets = 36504 tets. Prints medians over `runs`.
#include "core/fem/equilibrium_solver.h"
#include "core/fem/plastic_strain.h"
#include "spindle_case.h"
#include "core/numerics/openblas_kernels.h"
#include "core/numerics/stopwatch.h"

#include <Eigen/CholmodSupport>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <vector>

namespace {

using pf::bench::muscle_strain;
using pf::bench::spindle_mesh;
using pf::bench::tendon_attachments;

double seconds_of(const std::function<void()>& work) {
  const pf::Stopwatch start;
  work();
  return start.seconds();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  pf::restart_with_openblas_kernels_for_this_cpu(argv);
  const int length_cells = argc > 1 ? std::atoi(argv[1]) : 36;
  const int cross_cells = argc > 2 ? std::atoi(argv[2]) : 13;
  const int runs = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;

  const pf::Mesh mesh = spindle_mesh(length_cells, cross_cells);
  const pf::ElasticModel model(mesh.vertices, mesh.tets,
                               pf::StableNeoHookean::from_youngs_modulus(1.0, 0.45));
  const Eigen::VectorXd rest = model.rest_positions();
  const std::vector<pf::AttachmentSpring> springs = tendon_attachments(mesh, rest);
  pf::EquilibriumSolver solver(model, springs);
  std::printf("spindle: %d tets, %d vertices (%d unknowns), %zu attachment springs, K nnz %ld\n",
              model.tet_count(), model.vertex_count(), 3 * model.vertex_count(), springs.size(),
              static_cast<long>(model.hessian_pattern().nonZeros()));

  const Eigen::VectorXd s = muscle_strain(mesh, 0.3);
  pf::EquilibriumResult base;
  const double cold = seconds_of([&] { base = solver.solve(s, rest); });
  std::printf(
      "cold equilibrium from the template: %.3f s, %d Newton iterations (%d projected, "
      "%d indefinite exact Hessians), relative residual %.2e, %s\n",
      cold, base.iterations, base.projected_iterations, base.rejected_exact_hessians,
      base.relative_residual(), base.reason.c_str());
  if (!base.converged) return 1;
  const Eigen::VectorXd& x = base.x;

  std::vector<double> assembly, projected_assembly, gradient, factorization, update,
      predicted_update;
  std::vector<int> update_iterations, predicted_iterations, rejected, predicted_rejected;
  pf::SparseMatrixd K = model.hessian_pattern();
  Eigen::CholmodSupernodalLLT<pf::SparseMatrixd, Eigen::Lower> cholesky;
  cholesky.cholmod().print = 0;
  const double analysis = seconds_of([&] { cholesky.analyzePattern(K); });
  const Eigen::VectorXd delta =
      0.01 * (muscle_strain(mesh, 1.0) - pf::identity_plastic_strains(model.tet_count()));
  const Eigen::VectorXd changed = s + delta;
  for (int run = 0; run < runs; ++run) {
    assembly.push_back(
        seconds_of([&] { model.assemble_hessian(x, s, pf::HessianKind::exact, K); }));
    projected_assembly.push_back(
        seconds_of([&] { model.assemble_hessian(x, s, pf::HessianKind::projected, K); }));
    gradient.push_back(seconds_of([&] { model.gradient(x, s); }));
    const pf::SparseMatrixd system = solver.total_hessian(x, s);
    factorization.push_back(seconds_of([&] { cholesky.factorize(system); }));
    pf::EquilibriumResult result;
    update.push_back(seconds_of([&] { result = solver.solve(changed, x); }));
    if (!result.converged) std::printf("update failed: %s\n", result.reason.c_str());
    update_iterations.push_back(result.iterations);
    rejected.push_back(result.rejected_exact_hessians);
    // Gauss-Newton start: x + J ds with J = -K^-1 df/ds, K already factorized.
    predicted_update.push_back(seconds_of([&] {
      const Eigen::VectorXd dx = -cholesky.solve(model.gradient_plastic_derivative(x, s) * delta);
      result = solver.solve(changed, x + dx);
    }));
    if (!result.converged) std::printf("predicted update failed: %s\n", result.reason.c_str());
    predicted_iterations.push_back(result.iterations);
    predicted_rejected.push_back(result.rejected_exact_hessians);
  }
  const double factor = median(factorization);
  const cholmod_common& common = cholesky.cholmod();
  std::printf("symbolic analysis (once): %.3f s, ordering %d, nnz(L) %.3g, %.3g Gflop\n", analysis,
              common.method[common.selected].ordering, common.lnz, 1e-9 * common.fl);
  std::printf("Hessian assembly: %.3f s = %.2f us per tet = %.2f factorizations\n",
              median(assembly), 1e6 * median(assembly) / model.tet_count(),
              median(assembly) / factor);
  std::printf("projected Hessian assembly: %.3f s = %.2f us per tet = %.2f factorizations\n",
              median(projected_assembly), 1e6 * median(projected_assembly) / model.tet_count(),
              median(projected_assembly) / factor);
  std::printf("gradient assembly: %.3f s = %.2f us per tet\n", median(gradient),
              1e6 * median(gradient) / model.tet_count());
  std::printf("CHOLMOD supernodal factorization of K: %.3f s\n", factor);
  std::printf(
      "equilibrium update, warm start at the previous x: %.3f s = %.2f factorizations "
      "(%d Newton iterations, %d indefinite exact Hessians)\n",
      median(update), median(update) / factor, update_iterations.front(), rejected.front());
  std::printf(
      "equilibrium update, start at x + J ds: %.3f s = %.2f factorizations "
      "(%d Newton iterations, %d indefinite exact Hessians)\n",
      median(predicted_update), median(predicted_update) / factor, predicted_iterations.front(),
      predicted_rejected.front());
  return 0;
}
