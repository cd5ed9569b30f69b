// Benchmark (not a test): calibrates `plasticfit-cli fit --estimate`. Runs real fits of
// stretched boxes (tests/support/stretched_box.h) over a range of tet and marker counts, one
// thread each as a cohort task runs, and prints per fit what the estimate said against what
// the fit took: peak resident memory (the child's ru_maxrss) and wall time; then the least-
// squares coefficients of the estimate's model (app/fit_job/fit_estimate.cpp) for these runs.
// Usage: bench_estimate [max_volumes=2,0.5,0.2,0.1] [sections=4,16]
//   max_volumes: TetGen's largest tet in mm^3 for the 20 x 10 x 10 mm box (tets ~ 2000/V x 2)
//   sections: ICP cross-sections of 8 markers each (rows = 24 attachment rows + 8 per section)
#include "tests/support/stretched_box.h"

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::vector<double> numbers(const char* text) {
  std::vector<double> values;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');) values.push_back(std::stod(item));
  return values;
}

struct ChildRun {
  int status = -1;
  double seconds = 0, peak_mb = 0;
};

ChildRun run(std::vector<std::string> args, const fs::path& stdout_file) {
  ChildRun result;
  std::fflush(stdout);  // the child must not print this process's buffered lines again
  const auto start = std::chrono::steady_clock::now();
  const pid_t child = fork();
  if (child == 0) {
    if (!std::freopen(stdout_file.c_str(), "w", stdout)) _exit(127);
    if (!std::freopen((stdout_file.string() + ".err").c_str(), "w", stderr)) _exit(127);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(child, &status, 0, &usage);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.peak_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
  return result;
}

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<double> volumes = numbers(argc > 1 ? argv[1] : "2,0.5,0.2,0.1");
  const std::vector<double> sections = numbers(argc > 2 ? argv[2] : "4,16");
  const std::string cli = PLASTICFIT_CLI;
  const fs::path root = fs::temp_directory_path() / ("bench_estimate-" + std::to_string(getpid()));
  const pf::test::StretchedBox box{0, 20, 1.25};

  std::printf("%8s %6s %5s | %8s %8s | %8s %8s %14s\n", "tets", "rows", "iter", "MB", "est. MB",
              "s", "s/iter", "est. range s");
  // Rows of the least-squares problems: memory = [1, Z MB, m] c, and fit seconds (without
  // loading the template) = [1, iterations x Z entries, iterations x m] c.
  std::vector<Eigen::RowVector3d> memory_rows, time_rows;
  std::vector<double> memory, seconds;
  int out_of_range = 0, runs = 0;
  for (const double volume : volumes) {
    for (const double count : sections) {
      const fs::path dir = root / ("v" + std::to_string(volume) + "_s" + std::to_string(count));
      box.write_case(dir / "case", 2.0, static_cast<int>(count));
      const std::string v = std::to_string(volume);
      const ChildRun estimate_run =
          run({cli, "fit", "--estimate", "--json", "--max-volume", v, (dir / "case").string()},
              dir / "estimate.json");
      const ChildRun fit = run({cli, "fit", (dir / "case").string(), "-o", (dir / "out").string(),
                                "--max-volume", v, "--threads", "1"},
                               dir / "fit.txt");
      if (estimate_run.status != 0 || fit.status != 0) {
        std::printf("run failed in %s\n", dir.c_str());
        return 1;
      }
      const nlohmann::json estimate = read_json(dir / "estimate.json");
      const nlohmann::json report = read_json(dir / "out" / "report.json");
      const double m = report["mesh"]["tets"].get<double>();
      const double rows = estimate["marker_rows"].get<double>();
      const double iterations = report["iterations"].get<double>();
      const double z_entries = rows * 6.0 * m;
      const double load = estimate["load_seconds"].get<double>();
      memory_rows.emplace_back(1.0, z_entries * 8e-6, m);
      memory.push_back(fit.peak_mb);
      time_rows.emplace_back(1.0, iterations * z_entries, iterations * m);
      seconds.push_back(fit.seconds - load);
      const double low = estimate["seconds_min"].get<double>();
      const double high = estimate["seconds_max"].get<double>();
      const bool inside = fit.seconds >= low && fit.seconds <= high &&
                          fit.peak_mb <= estimate["peak_memory_mb"].get<double>();
      out_of_range += inside ? 0 : 1;
      ++runs;
      std::printf("%8.0f %6.0f %5.0f | %8.1f %8.0f | %8.2f %8.3f %6.1f-%-7.1f%s\n", m, rows,
                  iterations, fit.peak_mb, estimate["peak_memory_mb"].get<double>(), fit.seconds,
                  (fit.seconds - load) / iterations, low, high, inside ? "" : "  outside");
      std::fflush(stdout);
    }
  }
  const auto solve = [](const std::vector<Eigen::RowVector3d>& rows, const std::vector<double>& b) {
    Eigen::MatrixXd a(static_cast<Eigen::Index>(rows.size()), 3);
    Eigen::VectorXd y(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i) a.row(i) = rows[i], y(i) = b[i];
    return Eigen::VectorXd(a.colPivHouseholderQr().solve(y));
  };
  const Eigen::VectorXd mc = solve(memory_rows, memory);
  const Eigen::VectorXd tc = solve(time_rows, seconds);
  std::printf("\n%d of %d fits outside the estimate (memory above it, or time outside the range)\n",
              out_of_range, runs);
  std::printf("least squares over these fits:\n  memory MB = %.1f + %.2f x Z MB + %.3g x tets\n",
              mc(0), mc(1), mc(2));
  std::printf("  seconds   = %.3f + iterations x (%.3g x Z entries + %.3g x tets)\n", tc(0), tc(1),
              tc(2));
  fs::remove_all(root);
  return 0;
}
