#pragma once
// One fit job as `fit` and `batch` run it: load the template (meshing a surface), embed the
// markers, fit, and write result.obj, result.vtu, report.json and fit.log to the output folder.
// Implemented in fit_command.cpp, beside the command it was written for.
#include "app/fit_job/fit_outputs.h"
#include "core/fit/plastic_fit.h"
#include "core/meshing/tet_mesher.h"
#include "io/fit_case/fit_case.h"

#include <atomic>
#include <string>

namespace pf::cli {

struct FitJobSummary {
  std::string status;  // fit_status(): "finished", "cancelled" or "diverged"
  std::string stop_reason;
  int iterations = 0;
  double seconds = 0.0;  // loading, meshing, fitting and writing
  MarkerErrors after;
  FitOutputFiles files;
};

// Runs `fit_case` into `output_dir`. Iterations are reported on stderr, each line starting with
// `prefix` (e.g. the organ's name and ": ") and "fit: ", and in fit.log. `cancel` set stops the
// fit at its next safe point with the best result so far written; null: Ctrl-C does, while
// the fit runs. Throws pf::FileError or std::runtime_error naming the file for bad input.
FitJobSummary run_fit_case(const FitCase& fit_case, const std::string& output_dir,
                           const TetMeshOptions& mesh_options, const std::string& prefix,
                           const std::atomic<bool>* cancel);

}  // namespace pf::cli
