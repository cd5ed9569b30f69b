// `fit CASE -o OUTDIR` / `fit PROJECT --organ NAME [-o OUTDIR]`: fit a template to a case's (or
// a project organ's) markers and write the result, its report and a per-iteration log; held by
// the case's attachments (paper §3.3–3.4), or, without attachments, un-attached from a
// similarity alignment to the markers (§3.5–3.7), which is then the report's "before". Ctrl-C
// stops at the next safe point and writes the best result so far; so does a diverging fit.
// Exit code 0: finished; 1: bad input; 2: cancelled or diverged (result written). Each fit runs
// as a rerunnable task (fit_task.h). `fit --estimate` prints what the fit would need instead.
#include "app/cli/commands.h"
#include "app/cli/fit_estimate_report.h"
#include "app/cli/fit_run.h"
#include "app/cli/fit_task.h"
#include "app/cli/sigint_cancel.h"
#include "app/cli/thread_limit.h"
#include "app/fit_job/fit_input_loading.h"
#include "app/fit_job/fit_outputs.h"
#include "app/fit_job/high_resolution_surface.h"
#include "app/fit_job/marker_embedding.h"
#include "app/fit_job/project_fit_case.h"
#include "core/fit/plastic_fit.h"
#include "core/geometry/embedded_surface.h"
#include "core/numerics/stopwatch.h"
#include "io/file_error.h"
#include "io/fit_case/fit_case.h"
#include "io/fit_case/fit_report.h"
#include "io/mesh/mesh_io.h"
#include "io/project/project.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

namespace pf::cli {

namespace {

struct FitArgs {
  std::string case_path;
  std::string organ;
  std::string output_dir;
  TetMeshOptions mesh_options;
  int threads = 0;  // 0: all cores
  bool estimate = false;
  bool json = false;
};

// One line per iteration on stderr and one JSON line in fit.log, flushed as it happens so a
// user can follow (tail -f) a long fit and a killed one leaves its log. Each stderr line is
// written at once, so the lines of fits running side by side (batch) do not mix.
class IterationLog {
 public:
  IterationLog(std::string path, std::string prefix)
      : path_(std::move(path)), prefix_(std::move(prefix)), file_(path_, std::ios::trunc) {
    if (!file_) throw FileError(path_, "cannot write the fit log");
  }

  void record(const FitIteration& it) {
    const MarkerErrors& e = it.errors;
    std::ostringstream out;
    out << prefix_ << "fit: " << it.stage << " iteration " << it.iteration << ": objective "
        << it.objective << ", eta " << it.eta;
    if (!e.icp.empty()) {
      out << ", ICP mean " << e.mean(e.icp) << " max " << e.max(e.icp) << " mm";
    } else if (!e.landmarks.empty()) {
      out << ", landmarks mean " << e.mean(e.landmarks) << " max " << e.max(e.landmarks) << " mm";
    }
    if (it.clamped_tets > 0) out << ", Fp clamped in " << it.clamped_tets << " tets";
    out << '\n';
    std::cerr << out.str();

    nlohmann::ordered_json line = {{"stage", it.stage},
                                   {"iteration", it.iteration},
                                   {"objective", it.objective},
                                   {"eta", it.eta},
                                   {"line_search_evaluations", it.line_search_evaluations},
                                   {"clamped_tets", it.clamped_tets},
                                   {"seconds", it.seconds}};
    const auto summary = [&](const char* name, const std::vector<double>& errors) {
      if (errors.empty()) return;
      line[std::string(name) + "_mean_mm"] = e.mean(errors);
      line[std::string(name) + "_max_mm"] = e.max(errors);
    };
    summary("icp", e.icp);
    summary("landmarks", e.landmarks);
    summary("attachments", e.attachments);
    file_ << line.dump() << '\n' << std::flush;
    // A full disk must not throw away an hour of fitting: say so once and go on.
    if (!file_ && !warned_) {
      std::cerr << prefix_ + path_ + ": warning: cannot append to the fit log; the fit goes on\n";
      warned_ = true;
    }
  }

 private:
  std::string path_;
  std::string prefix_;
  std::ofstream file_;
  bool warned_ = false;
};

// Writes `text` to stderr at once, each line starting with `prefix`.
void print_prefixed(const std::string& prefix, const std::string& text) {
  std::istringstream lines(text);
  std::string out;
  for (std::string line; std::getline(lines, line);) out += prefix + line + '\n';
  std::cerr << out;
}

// The project organ the command line names (--organ, needed when there are several).
const Organ& project_organ(const FitArgs& args, const Project& project) {
  if (args.organ.empty() && project.organs.size() != 1) {
    std::string names;
    for (const Organ& o : project.organs) names += (names.empty() ? "" : ", ") + o.name;
    throw std::runtime_error(args.case_path + ": name the organ to fit with --organ NAME (" +
                             (names.empty() ? "the project has no organs" : names) + ")");
  }
  try {
    return args.organ.empty() ? project.organs.front() : project.organ(args.organ);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(args.case_path + ": " + e.what());
  }
}

// The case the command line names: a case (folder or JSON file), or one organ of a project.
FitCase fit_case_of(const FitArgs& args) {
  if (is_project_file(args.case_path)) {
    const Project project = read_project(args.case_path);
    return organ_fit_case(args.case_path, project_organ(args, project));
  }
  if (!args.organ.empty()) {
    throw std::runtime_error(args.case_path + ": --organ is for projects (" + kProjectExtension +
                             " files), not cases");
  }
  return read_fit_case(args.case_path);
}

// -o, or for a project organ its folder under the project's results.
std::string output_dir_of(const FitArgs& args) {
  if (!args.output_dir.empty()) return args.output_dir;
  if (!is_project_file(args.case_path)) {
    throw std::runtime_error(args.case_path + ": a case needs an output folder (-o OUTDIR)");
  }
  const Project project = read_project(args.case_path);
  const auto index =
      static_cast<std::size_t>(&project_organ(args, project) - project.organs.data());
  return organ_output_dirs(default_results_dir(args.case_path), project)[index];
}

void run_fit(const FitArgs& args) {
  const ThreadLimit threads(args.threads);
  if (args.estimate) {
    print_fit_estimate(fit_case_of(args), args.mesh_options, args.json, std::cout);
    return;
  }
  // With -o the folder is known before the case is read, so a case that cannot be read is a
  // failed task like any other, its outcome in fit.log (what a cohort workflow reads).
  const std::string output_dir = output_dir_of(args);
  const FitOutcome outcome = run_fit_task(
      output_dir, [&] { return fit_case_of(args); }, args.mesh_options, "", nullptr);
  if (outcome.status == "failed") throw std::runtime_error(outcome.error);
  const FitJobSummary& summary = outcome.summary;
  const MarkerErrors& after = summary.after;
  std::cout << summary.files.surface << ": " << summary.iterations << " iterations in "
            << summary.seconds << " s (" << summary.stop_reason << ")";
  if (!after.icp.empty()) {
    std::cout << ", ICP error mean " << after.mean(after.icp) << " mm, max " << after.max(after.icp)
              << " mm";
  }
  if (!after.landmarks.empty()) {
    std::cout << ", landmark error mean " << after.mean(after.landmarks) << " mm, max "
              << after.max(after.landmarks) << " mm";
  }
  std::cout << "; report in " << summary.files.report << '\n';
  if (summary.status != "finished") {
    std::cerr << "plasticfit-cli: fit: "
              << (summary.status == "cancelled" ? "cancelled"
                                                : "the fit diverged (" + summary.stop_reason + ")")
              << "; wrote the best result so far to " << output_dir << '\n';
    throw CLI::RuntimeError(2);
  }
}

}  // namespace

FitJobSummary run_fit_case(const FitCase& fit_case, const std::string& output_dir,
                           const TetMeshOptions& mesh_options, const std::string& prefix,
                           const std::atomic<bool>* cancel) {
  const Stopwatch start;
  const FitOutputFiles files = prepare_fit_output_dir(output_dir);
  std::ostringstream notes;
  const FitInput input = load_fit_input(fit_case, mesh_options, notes);
  print_prefixed(prefix, notes.str());
  std::optional<EmbeddedSurface> high_resolution;
  if (!fit_case.high_resolution_surface.empty()) {
    high_resolution =
        embed_high_resolution_surface(fit_case.high_resolution_surface, input.tet_mesh, std::cerr);
  }
  std::ostringstream started;
  started << "fit: " << input.tet_mesh.tets.rows() << " tets, " << input.landmarks.size()
          << " landmarks, " << input.icp_targets.size() << " ICP markers, "
          << input.attachments.size() << " attachments"
          << (input.attachments.empty() ? " (un-attached: starts from a similarity alignment)" : "")
          << " (Ctrl-C stops and writes the best result so far)\n";
  print_prefixed(prefix, started.str());

  IterationLog log(files.log, prefix);
  FitResult result;
  {
    std::optional<SigintCancel> sigint;
    if (!cancel) cancel = sigint.emplace().flag();
    try {
      result = fit_template(
          input, fit_case.settings, [&](const FitProgress& p) { log.record(p.iteration); }, cancel);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(fit_case.path + ": " + e.what());
    }
  }
  const double seconds = start.seconds();

  CarriedSurface carried;
  if (high_resolution) {
    carried = {fit_case.high_resolution_surface, static_cast<long>(high_resolution->points.size()),
               high_resolution->max_snap_distance};
  }
  const FitRun run{fit_case, input, result, seconds, high_resolution ? &carried : nullptr};
  write_fit_outputs(files, run, high_resolution ? &*high_resolution : nullptr);
  return {fit_status(result),
          result.stop_reason,
          static_cast<int>(result.log.size()),
          seconds,
          result.after,
          files};
}

void add_fit_command(CLI::App& app) {
  auto args = std::make_shared<FitArgs>();
  CLI::App* cmd = app.add_subcommand(
      "fit",
      "Fit a template to a case's (or a project organ's) landmarks, ICP markers and attachments "
      "(none: un-attached)");
  cmd->add_option("case", args->case_path,
                  "Case folder (template.obj|.stl|.ply|.vtu, landmarks.csv, icp.csv, "
                  "attachments.csv, plasticfit.json), JSON case file, or project (.plasticfit)")
      ->required();
  cmd->add_option("--organ", args->organ,
                  "Project: the organ to fit (needed when the project has several)");
  cmd->add_option("-o,--output", args->output_dir,
                  "Folder for result.obj, result.vtu, report.json, fit.log (created if needed; "
                  "for a project, default <project folder>/results/<organ>)");
  cmd->add_option("--max-volume", args->mesh_options.max_volume,
                  "Surface template: largest tet volume in mm^3 (0: no bound)")
      ->capture_default_str();
  cmd->add_option("--min-ratio", args->mesh_options.min_ratio,
                  "Surface template: radius-edge ratio bound of the quality refinement (0: none)")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "Threads the fit may use (0: all cores)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  CLI::Option* estimate =
      cmd->add_flag("--estimate", args->estimate,
                    "Print the fit's expected peak memory and time from its mesh and marker counts "
                    "instead of fitting (meshes a surface template to count its tets)");
  cmd->add_flag("--json", args->json, "With --estimate: as one JSON object")->needs(estimate);
  cmd->callback([args] { run_fit(*args); });
}

}  // namespace pf::cli
