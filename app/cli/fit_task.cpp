#include "app/cli/fit_task.h"

#include "io/file_error.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <system_error>

namespace pf::cli {

namespace {

void remove_previous(const std::string& path) {
  std::error_code error;
  std::filesystem::remove(path, error);
  if (error) throw FileError(path, "cannot remove the previous run's file: " + error.message());
}

// Best effort: the results are written by then, and a full disk must not turn a finished fit
// into a failed one.
void append_outcome_line(const std::string& log, const FitOutcome& outcome,
                         const std::string& prefix) {
  std::ofstream file(log, std::ios::app);
  file << fit_outcome_json(outcome).dump() << '\n' << std::flush;
  if (!file) std::cerr << prefix + log + ": warning: cannot append how the fit ended\n";
}

}  // namespace

nlohmann::ordered_json fit_outcome_json(const FitOutcome& outcome) {
  nlohmann::ordered_json item = {{"status", outcome.status}};
  if (!outcome.error.empty()) item["error"] = outcome.error;
  if (outcome.status == "failed" || outcome.status == "not run") return item;
  const FitJobSummary& s = outcome.summary;
  item["iterations"] = s.iterations;
  item["stop_reason"] = s.stop_reason;
  item["seconds"] = s.seconds;
  const auto errors = [&](const char* name, const std::vector<double>& values) {
    if (values.empty()) return;
    item[std::string(name) + "_mean_mm"] = s.after.mean(values);
    item[std::string(name) + "_max_mm"] = s.after.max(values);
  };
  errors("icp", s.after.icp);
  errors("landmarks", s.after.landmarks);
  errors("attachments", s.after.attachments);
  return item;
}

FitOutcome run_fit_task(const std::string& output_dir, const std::function<FitCase()>& read_case,
                        const TetMeshOptions& mesh_options, const std::string& prefix,
                        const std::atomic<bool>* cancel) {
  const FitOutputFiles files = prepare_fit_output_dir(output_dir);
  remove_previous(files.report);
  remove_previous(files.log);
  FitOutcome outcome;
  try {
    outcome.summary = run_fit_case(read_case(), output_dir, mesh_options, prefix, cancel);
    outcome.status = outcome.summary.status;
  } catch (const std::exception& e) {
    outcome.status = "failed";
    outcome.error = e.what();
  }
  append_outcome_line(files.log, outcome, prefix);
  return outcome;
}

}  // namespace pf::cli
