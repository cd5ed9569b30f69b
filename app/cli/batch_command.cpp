// `batch PROJECT [-j N] [-o OUTDIR] [--organ NAME]...`: every organ of a project fitted on its
// own (issue 7), N at a time, each into OUTDIR/<organ>/ as `fit` writes it, and a summary in
// OUTDIR/batch_report.json and on stdout. An organ that fails is reported and the others go
// on; Ctrl-C stops the running fits at their next safe point (their best result so far is
// written), starts no more, and still writes the summary. Exit code 0: all finished; 1: an
// organ failed (bad input); 2: cancelled or diverged.
#include "app/cli/commands.h"
#include "app/cli/fit_run.h"
#include "app/cli/fit_task.h"
#include "app/cli/sigint_cancel.h"
#include "app/fit_job/output_folder.h"
#include "app/fit_job/project_fit_case.h"
#include "io/atomic_file.h"
#include "io/project/project.h"
#include "core/numerics/stopwatch.h"

#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace pf::cli {

namespace {

struct BatchArgs {
  std::string project;
  int jobs = 1;
  std::string output_dir;
  std::vector<std::string> organs;  // empty: all
  TetMeshOptions mesh_options;
};

struct OrganOutcome {
  std::string organ;
  std::string output_dir;
  FitOutcome fit;
};

// Fits side by side each run their TBB loops on TBB's one shared worker pool, on top of their
// own threads: with N fits the pool gets the cores minus N - 1, so N fits keep the cores
// busy without crowding them (N above the core count runs every fit on its own thread).
std::size_t tbb_parallelism_for(std::size_t fits) {
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  return fits >= cores ? 1 : cores - fits + 1;
}

std::vector<std::size_t> organs_to_fit(const BatchArgs& args, const Project& project) {
  std::vector<std::size_t> chosen;
  for (std::size_t i = 0; i < project.organs.size(); ++i) {
    if (args.organs.empty() || std::find(args.organs.begin(), args.organs.end(),
                                         project.organs[i].name) != args.organs.end()) {
      chosen.push_back(i);
    }
  }
  for (const std::string& name : args.organs) {
    try {
      project.organ(name);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(args.project + ": " + e.what());
    }
  }
  if (chosen.empty()) throw std::runtime_error(args.project + ": the project has no organs");
  return chosen;
}

void fit_organ(const BatchArgs& args, const Organ& organ, const std::atomic<bool>* cancel,
               OrganOutcome& outcome) {
  const std::string prefix = organ.name + ": ";
  try {
    outcome.fit = run_fit_task(
        outcome.output_dir, [&] { return organ_fit_case(args.project, organ); }, args.mesh_options,
        prefix, cancel);
  } catch (const std::exception& e) {  // the organ's folder cannot be used
    outcome.fit.status = "failed";
    outcome.fit.error = e.what();
  }
  if (outcome.fit.status == "failed") std::cerr << prefix + "failed: " + outcome.fit.error + "\n";
}

bool has_run(const OrganOutcome& o) {
  return o.fit.status != "failed" && o.fit.status != "not run";
}

nlohmann::ordered_json outcome_json(const OrganOutcome& o) {
  nlohmann::ordered_json item = {{"name", o.organ}, {"output", o.output_dir}};
  item.update(fit_outcome_json(o.fit));
  if (has_run(o)) item["report"] = o.fit.summary.files.report;
  return item;
}

// One line per organ: status, iterations, ICP (else landmark) error mean / max after, time; the
// error of a failed organ on the line below it.
void print_summary(const std::vector<OrganOutcome>& outcomes, const std::string& report) {
  int width = 5;
  for (const OrganOutcome& o : outcomes) width = std::max(width, static_cast<int>(o.organ.size()));
  char line[512];
  std::snprintf(line, sizeof line, "%-*s  %-9s  %10s  %24s  %8s\n", width, "organ", "status",
                "iterations", "marker error mean/max mm", "time s");
  std::cout << line;
  for (const OrganOutcome& o : outcomes) {
    std::string iterations = "-", errors = "-", seconds = "-";
    if (has_run(o)) {
      const MarkerErrors& e = o.fit.summary.after;
      const std::vector<double>& shown = e.icp.empty() ? e.landmarks : e.icp;
      char text[64];
      if (!shown.empty()) {
        std::snprintf(text, sizeof text, "%s %.3g / %.3g", e.icp.empty() ? "landmarks" : "ICP",
                      e.mean(shown), e.max(shown));
        errors = text;
      }
      std::snprintf(text, sizeof text, "%.1f", o.fit.summary.seconds);
      seconds = text;
      iterations = std::to_string(o.fit.summary.iterations);
    }
    std::snprintf(line, sizeof line, "%-*s  %-9s  %10s  %24s  %8s\n", width, o.organ.c_str(),
                  o.fit.status.c_str(), iterations.c_str(), errors.c_str(), seconds.c_str());
    std::cout << line;
    if (!o.fit.error.empty()) std::cout << "  " << o.fit.error << '\n';
  }
  std::cout << "summary in " << report << '\n';
}

void run_batch(const BatchArgs& args) {
  if (args.jobs < 1) throw std::runtime_error("batch: -j needs a number of fits of at least 1");
  const Stopwatch start;
  const Project project = read_project(args.project);
  const std::vector<std::size_t> chosen = organs_to_fit(args, project);
  const std::string results =
      args.output_dir.empty() ? default_results_dir(args.project) : args.output_dir;
  const std::string report = prepare_output_files(results, {"batch_report.json"}).front();
  const std::vector<std::string> dirs = organ_output_dirs(results, project);

  std::vector<OrganOutcome> outcomes;
  for (const std::size_t i : chosen) {
    OrganOutcome outcome;
    outcome.organ = project.organs[i].name;
    outcome.output_dir = dirs[i];
    outcomes.push_back(std::move(outcome));
  }
  const std::size_t workers = std::min<std::size_t>(args.jobs, outcomes.size());
  const tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism,
                                        tbb_parallelism_for(workers));
  std::cerr << "batch: " << outcomes.size() << " organs, " << workers
            << " at a time (Ctrl-C stops them all and writes what is done)\n";
  {
    const SigintCancel cancel;
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
      for (std::size_t k; (k = next++) < outcomes.size();) {
        if (cancel.requested()) break;
        fit_organ(args, project.organs[chosen[k]], cancel.flag(), outcomes[k]);
      }
    };
    std::vector<std::thread> threads;
    for (std::size_t w = 1; w < workers; ++w) threads.emplace_back(work);
    work();
    for (std::thread& t : threads) t.join();
  }

  nlohmann::ordered_json summary = {{"project", args.project},
                                    {"jobs", workers},
                                    {"seconds", start.seconds()},
                                    {"organs", nlohmann::ordered_json::array()}};
  for (const OrganOutcome& o : outcomes) summary["organs"].push_back(outcome_json(o));
  write_file_atomically(report, [&](std::ostream& out) { out << summary.dump(2) << '\n'; });
  print_summary(outcomes, report);

  const auto any = [&](std::initializer_list<const char*> statuses) {
    return std::any_of(outcomes.begin(), outcomes.end(), [&](const OrganOutcome& o) {
      return std::find(statuses.begin(), statuses.end(), o.fit.status) != statuses.end();
    });
  };
  if (any({"failed"})) throw CLI::RuntimeError(1);
  if (any({"cancelled", "diverged", "not run"})) throw CLI::RuntimeError(2);
}

}  // namespace

void add_batch_command(CLI::App& app) {
  auto args = std::make_shared<BatchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "batch", "Fit every organ of a project on its own, several at a time, with a summary");
  cmd->add_option("project", args->project, "Project file (.plasticfit)")->required();
  cmd->add_option("-j,--jobs", args->jobs, "Organs fitted at the same time")->capture_default_str();
  cmd->add_option("-o,--output", args->output_dir,
                  "Folder for <organ>/result.obj, result.vtu, report.json, fit.log and "
                  "batch_report.json (default <project folder>/results)");
  cmd->add_option("--organ", args->organs, "Fit only this organ (repeat for several)");
  cmd->add_option("--max-volume", args->mesh_options.max_volume,
                  "Surface templates: largest tet volume in mm^3 (0: no bound)")
      ->capture_default_str();
  cmd->add_option("--min-ratio", args->mesh_options.min_ratio,
                  "Surface templates: radius-edge ratio bound of the quality refinement (0: none)")
      ->capture_default_str();
  cmd->callback([args] { run_batch(*args); });
}

}  // namespace pf::cli
