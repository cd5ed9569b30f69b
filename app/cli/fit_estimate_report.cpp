#include "app/cli/fit_estimate_report.h"

#include "app/fit_job/fit_estimate.h"
#include "app/fit_job/fit_input_loading.h"
#include "core/numerics/stopwatch.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace pf::cli {

void print_fit_estimate(const FitCase& fit_case, const TetMeshOptions& mesh_options, bool json,
                        std::ostream& out) {
  const Stopwatch loading;
  std::ostringstream notes;
  const FitInput input = load_fit_input(fit_case, mesh_options, notes);
  // The fit loads (and meshes) the template again: that time is part of its run.
  const double load_seconds = loading.seconds();
  const FitSize size = fit_size(input, fit_case.settings);
  const FitEstimate estimate = estimate_fit(size);
  const double low = load_seconds + estimate.seconds_min;
  const double high = load_seconds + estimate.seconds_max;
  if (json) {
    const nlohmann::ordered_json object = {
        {"case", fit_case.path},
        {"vertices", size.vertices},
        {"tets", size.tets},
        {"landmarks", size.landmarks},
        {"icp_markers", size.icp_markers},
        {"attachments", size.attachments},
        {"marker_rows", size.marker_rows()},
        {"stages", size.stages},
        {"max_iterations_per_stage", size.max_iterations_per_stage},
        {"load_seconds", load_seconds},
        {"peak_memory_mb", std::ceil(estimate.peak_memory_mb)},
        {"seconds_min", low},
        {"seconds_max", high}};
    out << object.dump() << '\n';
    return;
  }
  out << fit_case.path << ": " << size.tets << " tets, " << size.vertices << " vertices; "
      << size.landmarks << " landmarks, " << size.icp_markers << " ICP markers, "
      << size.attachments << " attachments (" << size.marker_rows() << " marker rows); "
      << size.stages << " stages of at most " << size.max_iterations_per_stage << " iterations\n"
      << "peak memory: " << std::ceil(estimate.peak_memory_mb) << " MB\n"
      << std::setprecision(2) << "time on one core: " << low << " to " << high
      << " s (loading the template took " << load_seconds << " s)\n";
}

}  // namespace pf::cli
