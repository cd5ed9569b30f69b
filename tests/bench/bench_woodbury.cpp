// Benchmark (not a test): one Gauss-Newton linear solve H y = h, H = L^2 + Z^T Z, by the
// Woodbury solver (capacitance matrix + refinement) against matrix-free conjugate gradients,
// as in the paper's Table 1. Usage:
//   bench_woodbury [cells_per_axis=18] [runs=3] [full_cg_rows=600] [cg_cap=20000] [rows...]
// A box of cells_per_axis^3 cells x 6 tets (18 -> 34992 tets, 6m = 209952). CG's time is its
// median time per iteration times its iterations to a relative residual of 1e-6; CG runs to
// the end for the row counts in full_cg_rows (comma-separated; 0 for none), and only those get
// a speed-up: the iterations differ with the rows (~8 900, 5 700 and 3 500 at 300, 600 and
// 1 300 rows; 5-15 minutes each on two cores).
// Marker row counts: 300 600 1300 unless given.
#include "core/fit/plastic_laplacian.h"
#include "core/fit/woodbury_solver.h"
#include "core/meshing/box_tet_mesh.h"
#include "core/numerics/conjugate_gradient.h"
#include "core/numerics/openblas_kernels.h"
#include "core/numerics/stopwatch.h"
#include "tests/support/random_matrix.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

// Wall time, and process CPU time (all threads) in *cpu: on a machine shared with other jobs
// the wall time overstates what the work costs on idle cores.
double seconds_of(const std::function<void()>& work, double* cpu = nullptr) {
  const std::clock_t cpu_start = std::clock();
  const pf::Stopwatch start;
  work();
  if (cpu) *cpu = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return start.seconds();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  pf::restart_with_openblas_kernels_for_this_cpu(argv);
  const int cells = argc > 1 ? std::atoi(argv[1]) : 18;
  const int runs = argc > 2 ? std::atoi(argv[2]) : 3;
  std::set<int> full_cg_rows;
  std::istringstream cg_rows(argc > 3 ? argv[3] : "600");
  for (std::string item; std::getline(cg_rows, item, ',');)
    full_cg_rows.insert(std::atoi(item.c_str()));
  const int cg_cap = argc > 4 ? std::atoi(argv[4]) : 20000;
  std::vector<int> row_counts;
  for (int i = 5; i < argc; ++i) row_counts.push_back(std::atoi(argv[i]));
  if (row_counts.empty()) row_counts = {300, 600, 1300};

  const pf::Mesh mesh = pf::box_tet_mesh({cells, cells, cells}, {0, 0, 0}, {100, 100, 100});
  const Eigen::Index m = mesh.tets.rows();
  const Eigen::SparseMatrix<double> scalar = pf::tet_adjacency_laplacian(mesh.tets);
  std::printf("mesh: %ld tets, 6m = %ld; OpenBLAS kernels: %s\n", static_cast<long>(m),
              static_cast<long>(6 * m), pf::openblas_core_name().c_str());

  std::vector<double> factor_times, factor_cpu(runs);
  for (int r = 0; r < runs; ++r)
    factor_times.push_back(seconds_of([&] { pf::WoodburySolver probe(scalar); }, &factor_cpu[r]));
  std::printf(
      "once per run: grounded Laplacian factorization (CHOLMOD) %.3f s wall, %.3f s CPU "
      "(median of %d)\n",
      median(factor_times), median(factor_cpu), runs);

  pf::WoodburySolver solver(scalar);
  const Eigen::VectorXd h = pf::test::gaussian_matrix(6 * m, 1, 1);
  struct Row {
    int rows;
    double prepare, solve, total, cpu, residual, cg_iteration, cg_iteration_cpu;
    int refinements;
    int cg_iterations = -1;  // to 1e-6; -1 when CG was not run to the end
  };
  std::vector<Row> table;
  for (const int rows : row_counts) {
    // sqrt(c) A_k J with c = 1e3 per marker and unit-size sensitivities, as in the tests.
    const Eigen::MatrixXd z = std::sqrt(1e3) * pf::test::gaussian_matrix(rows, 6 * m, 100 + rows) /
                              std::sqrt(static_cast<double>(m));
    std::vector<double> prepare_times, solve_times, cpu_times;
    pf::WoodburySolution solution;
    for (int r = 0; r < runs; ++r) {
      Eigen::MatrixXd copy = z;  // prepare() takes Z by value; the copy is not timed
      double prepare_cpu = 0.0, solve_cpu = 0.0;
      prepare_times.push_back(seconds_of([&] { solver.prepare(std::move(copy)); }, &prepare_cpu));
      solve_times.push_back(seconds_of([&] { solution = solver.solve(h); }, &solve_cpu));
      cpu_times.push_back(prepare_cpu + solve_cpu);
    }
    const auto apply = [&](const Eigen::VectorXd& v) { return solver.apply_hessian(v); };
    std::vector<double> per_iteration, per_iteration_cpu;
    for (int r = 0; r < runs; ++r) {
      pf::ConjugateGradientResult probe;
      double cpu = 0.0;
      seconds_of([&] { probe = pf::conjugate_gradient(apply, h, 0.0, 10); }, &cpu);
      per_iteration.push_back(probe.seconds / probe.iterations);
      per_iteration_cpu.push_back(cpu / probe.iterations);
    }
    int cg_iterations = -1;
    if (full_cg_rows.count(rows)) {
      const pf::ConjugateGradientResult cg = pf::conjugate_gradient(apply, h, 1e-6, cg_cap);
      cg_iterations = cg.iterations;
      std::printf(
          "CG with %d rows: %d iterations to relative residual %.2g%s (%.1f s); "
          "|y_cg - y_woodbury| / |y| = %.2g\n",
          rows, cg.iterations, cg.relative_residual, cg.converged ? "" : " (cap reached)",
          cg.seconds, (cg.y - solution.y).norm() / solution.y.norm());
    }
    const double prepare = median(prepare_times), solve = median(solve_times);
    table.push_back({rows, prepare, solve, prepare + solve, median(cpu_times),
                     solution.relative_residual, median(per_iteration), median(per_iteration_cpu),
                     solution.refinement_steps, cg_iterations});
    std::printf(
        "rows %d: prepare %.3f s, solve %.3f s (wall), %.3f s CPU, residual %.2g after "
        "%d refinements\n",
        rows, prepare, solve, median(cpu_times), solution.relative_residual,
        solution.refinement_steps);
    std::fflush(stdout);
  }

  std::printf("\n6m = %ld, medians of %d runs; CG time = s/iteration x its iterations to 1e-6\n",
              static_cast<long>(6 * m), runs);
  std::printf("%6s %10s %10s %10s %10s %10s %10s %10s %8s %10s %9s\n", "rows", "prepare s",
              "solve s", "wall s", "CPU s", "residual", "CG s/it", "CG CPU/it", "CG its", "CG s",
              "speed-up");
  for (const Row& row : table) {
    std::printf("%6d %10.3f %10.3f %10.3f %10.3f %10.2g %10.4f %10.4f", row.rows, row.prepare,
                row.solve, row.total, row.cpu, row.residual, row.cg_iteration,
                row.cg_iteration_cpu);
    if (row.cg_iterations < 0) {
      std::printf(" %8s %10s %9s\n", "-", "-", "-");
      continue;
    }
    const double cg_total = row.cg_iteration * row.cg_iterations;
    std::printf(" %8d%s %10.1f %8.0fx\n", row.cg_iterations,
                row.cg_iterations >= cg_cap ? "+" : " ", cg_total, cg_total / row.total);
  }
  const auto capped = [&](const Row& r) { return r.cg_iterations >= cg_cap; };
  if (std::any_of(table.begin(), table.end(), capped))
    std::printf("+ CG reached its cap of %d iterations: a lower bound\n", cg_cap);
  return 0;
}
