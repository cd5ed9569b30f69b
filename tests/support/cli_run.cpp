#include "tests/support/cli_run.h"

#include "tests/support/test_files.h"

#include <sys/wait.h>

#include <cstdlib>

namespace pf::test {

namespace {

// In single quotes, the shell passes every character but the quote itself as it is.
std::string shell_quoted(const std::string& arg) {
  std::string quoted = "'";
  for (const char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

std::filesystem::path cli_executable() { return PLASTICFIT_CLI; }

int exit_code_of(int wait_status) {
  return wait_status != -1 && WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
}

CliRun run_cli(const std::vector<std::string>& args) {
  const std::filesystem::path folder = test_folder();
  const std::filesystem::path out = folder / "stdout.txt", err = folder / "stderr.txt";
  std::string command = shell_quoted(cli_executable().string());
  for (const std::string& arg : args) command += " " + shell_quoted(arg);
  command += " >" + shell_quoted(out.string()) + " 2>" + shell_quoted(err.string());
  const int status = std::system(command.c_str());
  return {exit_code_of(status), read_text(out), read_text(err)};
}

}  // namespace pf::test
