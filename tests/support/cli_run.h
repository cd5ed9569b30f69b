#pragma once
// The built plasticfit-cli run as a user runs it, from a test.
#include <filesystem>
#include <string>
#include <vector>

namespace pf::test {

struct CliRun {
  int exit_code = -1;  // -1 when the process did not exit normally
  std::string out, err;
};

std::filesystem::path cli_executable();

// The exit code of a wait status, or -1 when the process did not exit normally.
int exit_code_of(int wait_status);

// Runs plasticfit-cli with `args`, each one argument whatever characters it holds. Its stdout
// and stderr are kept as stdout.txt and stderr.txt in the current test's folder.
CliRun run_cli(const std::vector<std::string>& args);

// As run_cli, but sends SIGINT (a user's Ctrl-C) once stderr holds `trigger`, e.g.
// " iteration 1:" for a fit that has begun.
CliRun run_cli_interrupted_at(const std::vector<std::string>& args, const std::string& trigger);

}  // namespace pf::test
