#pragma once
// A fit as a task that can be rerun safely (`fit` and `batch` run every fit so; a cohort
// workflow runs one per organ): the previous run's report.json and fit.log are removed before
// anything is read, so that the folder never shows a status its files do not have; the fit then
// writes its results with report.json last, and fit.log ends with one line saying how the task
// ended — also when the case could not be read or fitted, which then has no report.json. A
// task is finished exactly when its report.json says "status": "finished".
#include "app/cli/fit_run.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <functional>
#include <string>

namespace pf::cli {

struct FitOutcome {
  std::string status = "not run";  // "finished", "cancelled", "diverged" or "failed"
  std::string error;               // why it failed
  FitJobSummary summary;           // when it ran
};

// The outcome as fit.log's last line and batch_report.json have it: status, and the error, or
// the iterations, stop reason, seconds and mean/max error per marker kind after the fit.
nlohmann::ordered_json fit_outcome_json(const FitOutcome& outcome);

// Prepares `output_dir` (throws pf::FileError when it cannot be used), then runs the fit of
// the case `read_case` gives (reading the case is part of the task: a broken one is a failed
// task) as run_fit_case does. Any error after that is the failed outcome, not an exception.
FitOutcome run_fit_task(const std::string& output_dir, const std::function<FitCase()>& read_case,
                        const TetMeshOptions& mesh_options, const std::string& prefix,
                        const std::atomic<bool>* cancel);

}  // namespace pf::cli
