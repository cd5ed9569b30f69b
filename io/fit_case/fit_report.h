#pragma once
// report.json of a fit: per-marker residuals with labels, mean/max per marker kind before and
// after, iterations, per-stage times, Fp clamps, why it stopped, tet quality before and after,
// and the settings as given and as used (derived values resolved). What a researcher reads to judge
// a result without opening it.
#include "core/fit/plastic_fit.h"
#include "io/fit_case/fit_case.h"

#include <string>

namespace pf {

// The high-resolution surface carried along, when the case has one.
struct CarriedSurface {
  std::string path;
  long vertices = 0;
  double max_snap_distance = 0.0;  // mm, farthest vertex outside the tets
};

struct FitRun {
  const FitCase& fit_case;
  const FitInput& input;
  const FitResult& result;
  double total_seconds = 0.0;
  const CarriedSurface* high_resolution_surface = nullptr;  // null: none
};

// "finished", "cancelled" or "diverged".
std::string fit_status(const FitResult& result);

// The report as JSON text.
std::string fit_report_json(const FitRun& run);

// Writes fit_report_json atomically; throws pf::FileError naming `path`.
void write_fit_report(const std::string& path, const FitRun& run);

}  // namespace pf
