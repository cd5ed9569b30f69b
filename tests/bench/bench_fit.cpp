// Benchmark (not a test): a whole attached fit (paper §3.4) of a ~30k-tet muscle-like spindle
// to ~150 markers (140 ICP markers + 10 landmarks) sampled from a forward-simulated anisotropic
// plastic strain, with ~40 tendon attachments. Prints the total, per-stage and per-phase times.
// Usage: bench_fit [length_cells=36] [cross_cells=12]   (36 x 12 x 12 x 6 = 31104 tets)
#include "core/fem/equilibrium_solver.h"
#include "core/fit/fit_defaults.h"
#include "core/fit/plastic_fit.h"
#include "core/geometry/material_point.h"
#include "core/numerics/openblas_kernels.h"
#include "core/numerics/stopwatch.h"
#include "spindle_case.h"

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>

int main(int argc, char** argv) {
  pf::restart_with_openblas_kernels_for_this_cpu(argv);
  const int length_cells = argc > 1 ? std::atoi(argv[1]) : 36;
  const int cross_cells = argc > 2 ? std::atoi(argv[2]) : 12;
  const pf::Mesh mesh = pf::bench::spindle_mesh(length_cells, cross_cells);
  const int m = static_cast<int>(mesh.tets.rows());
  const pf::FitSettings settings;
  const double c_att =
      pf::resolve_fit_weights(settings, pf::bounding_box_diagonal(mesh.vertices), m)
          .attachment_stiffness;
  const pf::ElasticModel model(mesh.vertices, mesh.tets,
                               pf::StableNeoHookean::from_youngs_modulus(1.0, 0.45));
  const Eigen::VectorXd rest = model.rest_positions();
  const std::vector<pf::AttachmentSpring> tendon = pf::bench::tendon_attachments(mesh, rest);
  pf::FitInput input;
  input.tet_mesh = mesh;
  std::vector<pf::AttachmentSpring> springs;
  const std::size_t stride = std::max<std::size_t>(1, tendon.size() / 40);
  for (std::size_t i = 0; i < tendon.size(); i += stride) {
    pf::AttachmentSpring spring = tendon[i];
    spring.stiffness = c_att;
    springs.push_back(spring);
    const Eigen::Vector3d p = pf::material_point_position(spring.point, mesh.tets, rest);
    input.attachments.push_back({"tendon", p, spring.target});
  }
  pf::EquilibriumSolver solver(model, springs);
  const pf::EquilibriumResult truth = solver.solve(pf::bench::muscle_strain(mesh, 0.3), rest);
  if (!truth.converged) {
    std::printf("forward simulation failed: %s\n", truth.reason.c_str());
    return 1;
  }
  pf::Mesh target = mesh;
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v)
    target.vertices.row(v) = truth.x.segment<3>(3 * v).transpose();
  // ICP markers: random boundary-triangle points of the truth; landmarks: random vertices.
  std::mt19937 random(5);
  std::uniform_int_distribution<int> face(0, static_cast<int>(mesh.triangles.rows()) - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 150; ++i) {
    const int f = face(random);
    double u = unit(random), w = unit(random);
    if (u + w > 1) u = 1 - u, w = 1 - w;
    const Eigen::Vector3d bary(1 - u - w, u, w);
    Eigen::Vector3d at_rest = Eigen::Vector3d::Zero(), deformed = Eigen::Vector3d::Zero();
    for (int c = 0; c < 3; ++c) {
      at_rest += bary[c] * mesh.vertices.row(mesh.triangles(f, c)).transpose();
      deformed += bary[c] * target.vertices.row(mesh.triangles(f, c)).transpose();
    }
    if (i < 10) {
      input.landmarks.push_back({"", at_rest, deformed});
    } else {
      input.icp_targets.push_back(deformed);
    }
  }
  std::printf("OpenBLAS kernels: %s\n", pf::openblas_core_name().c_str());
  std::printf("spindle: %d tets, %ld vertices, %zu attachments, %zu landmarks, %zu ICP markers\n",
              m, static_cast<long>(mesh.vertices.rows()), input.attachments.size(),
              input.landmarks.size(), input.icp_targets.size());
  const pf::Stopwatch start;
  const std::clock_t cpu_start = std::clock();
  const pf::FitResult r = pf::fit_template(input, settings, [](const pf::FitProgress& p) {
    const pf::MarkerErrors& e = p.iteration.errors;
    std::printf("  %-28s %2d objective %.6g eta %.3f evaluations %d ICP max %.3f mm (%.2f s)\n",
                p.iteration.stage.c_str(), p.iteration.iteration, p.iteration.objective,
                p.iteration.eta, p.iteration.line_search_evaluations, e.max(e.icp),
                p.iteration.seconds);
    std::fflush(stdout);
  });
  const double total = start.seconds();
  // Process CPU time (all threads): on a machine shared with other jobs the wall time
  // overstates what the fit costs on idle cores.
  const double cpu = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  std::printf("total %.1f s wall, %.1f s CPU, %zu iterations, stop: %s, clamps %d\n", total, cpu,
              r.log.size(), r.stop_reason.c_str(), r.clamp_events);
  for (const auto& [stage, seconds] : r.stage_seconds)
    std::printf("  stage %-28s %7.2f s\n", stage.c_str(), seconds);
  for (const auto& [phase, seconds] : r.phase_seconds)
    std::printf("  phase %-28s %7.2f s\n", phase.c_str(), seconds);
  const pf::MarkerErrors& e = r.after;
  std::printf("errors (mm) mean/max: ICP %.4f/%.4f, landmarks %.4f/%.4f, attachments %.4f/%.4f\n",
              e.mean(e.icp), e.max(e.icp), e.mean(e.landmarks), e.max(e.landmarks),
              e.mean(e.attachments), e.max(e.attachments));
  return 0;
}
