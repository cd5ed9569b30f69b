// Benchmark (not a test): a whole un-attached fit (paper §3.5–3.7, Fig. 12: the liver, 128 min
// and 80 iterations there) of a liver-sized case: a sphere template of ~45k tets turned into a
// 275 mm kidney-like organ (large non-uniform scale, a bend, a dent, a rigid motion) from ~400
// ICP markers and 6 landmarks, no attachments. Prints the total time, iterations, ICP errors
// and where the time goes (FitResult::phase_seconds).
// Usage: bench_unattached [max_volume_mm3=50] [icp_markers=400] [levels=4]
#include "../fit/kidney_case.h"

#include "core/fit/plastic_fit.h"
#include "core/numerics/openblas_kernels.h"
#include "core/numerics/stopwatch.h"

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  pf::restart_with_openblas_kernels_for_this_cpu(argv);
  const double max_volume = argc > 1 ? std::atof(argv[1]) : 50.0;
  const int markers = argc > 2 ? std::atoi(argv[2]) : 400;
  const int levels = argc > 3 ? std::atoi(argv[3]) : 4;
  std::printf("OpenBLAS kernels: %s\n", pf::openblas_core_name().c_str());
  const pf::Stopwatch build;
  const pf::test::KidneyCase c = pf::test::kidney_case(levels, max_volume, markers, 3, 2.5);
  std::printf(
      "liver-sized case: %ld tets, %ld vertices, %zu landmarks, %zu ICP markers "
      "(meshed in %.1f s)\n",
      static_cast<long>(c.template_mesh.tets.rows()),
      static_cast<long>(c.template_mesh.vertices.rows()), c.input.landmarks.size(),
      c.input.icp_targets.size(), build.seconds());
  std::fflush(stdout);
  const pf::Stopwatch start;
  const pf::FitResult r =
      pf::fit_template(c.input, pf::FitSettings{}, [](const pf::FitProgress& p) {
        const pf::MarkerErrors& e = p.iteration.errors;
        std::printf(
            "  %-24s %2d objective %.6g eta %.3f evaluations %d ICP mean %.3f max %.3f mm "
            "(%.1f s)\n",
            p.iteration.stage.c_str(), p.iteration.iteration, p.iteration.objective,
            p.iteration.eta, p.iteration.line_search_evaluations, e.mean(e.icp), e.max(e.icp),
            p.iteration.seconds);
        std::fflush(stdout);
      });
  const double total = start.seconds();
  std::printf("total %.1f s (%.2f min), %zu iterations, stop: %s, clamps %d\n", total, total / 60.0,
              r.log.size(), r.stop_reason.c_str(), r.clamp_events);
  for (const auto& [stage, seconds] : r.stage_seconds)
    std::printf("  stage %-28s %7.2f s\n", stage.c_str(), seconds);
  for (const auto& [phase, seconds] : r.phase_seconds)
    std::printf("  phase %-28s %7.2f s (%4.1f %%)\n", phase.c_str(), seconds,
                100.0 * seconds / total);
  const pf::MarkerErrors& b = r.before;
  const pf::MarkerErrors& e = r.after;
  std::printf(
      "ICP error (mm) mean/max: before (similarity alignment) %.3f/%.3f, after "
      "%.4f/%.4f; landmarks after %.4f/%.4f\n",
      b.mean(b.icp), b.max(b.icp), e.mean(e.icp), e.max(e.icp), e.mean(e.landmarks),
      e.max(e.landmarks));
  return r.diverged ? 1 : 0;
}
