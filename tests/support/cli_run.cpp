#include "tests/support/cli_run.h"

#include "tests/support/test_files.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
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

CliRun run_cli_interrupted_at(const std::vector<std::string>& args, const std::string& trigger) {
  CliRun run;
  const std::filesystem::path out = test_folder() / "stdout.txt";
  int pipe_ends[2];
  if (pipe(pipe_ends) != 0) return run;
  const std::string cli = cli_executable().string();
  const pid_t child = fork();
  if (child == 0) {
    dup2(pipe_ends[1], STDERR_FILENO);
    const int out_file = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out_file, STDOUT_FILENO);
    close(pipe_ends[0]);
    std::vector<char*> argv{const_cast<char*>(cli.c_str())};
    for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    execv(cli.c_str(), argv.data());
    _exit(127);
  }
  close(pipe_ends[1]);
  bool interrupted = false;
  char buffer[4096];
  ssize_t count = 0;
  while ((count = read(pipe_ends[0], buffer, sizeof buffer)) > 0) {
    run.err.append(buffer, static_cast<std::size_t>(count));
    if (!interrupted && run.err.find(trigger) != std::string::npos) {
      kill(child, SIGINT);
      interrupted = true;
    }
  }
  close(pipe_ends[0]);
  int status = 0;
  waitpid(child, &status, 0);
  run.exit_code = exit_code_of(status);
  run.out = read_text(out);
  return run;
}

}  // namespace pf::test
