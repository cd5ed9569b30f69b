#include "io/isolated_read.h"

#include "io/file_error.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

// Sanitizers and libFuzzer install a death callback that reports the process as crashed; the
// child's crash is a third-party reader's and must only reach the parent as an exit status.
extern "C" void __sanitizer_set_death_callback(void (*callback)(void)) __attribute__((weak));

namespace pf {

namespace {

enum : char { kResult = 'R', kFileError = 'F', kOtherError = 'E' };

void write_all(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

[[noreturn]] void run_child(int fd, const std::function<void(ByteWriter&)>& read) {
  for (const int signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGTRAP})
    std::signal(signal, SIG_DFL);
  if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(nullptr);
  const int null = ::open("/dev/null", O_WRONLY);
  if (null >= 0) ::dup2(null, STDERR_FILENO);
  ByteWriter out;
  try {
    out.value(kResult);
    read(out);
  } catch (const FileError& e) {
    out = ByteWriter();
    out.value(kFileError);
    out.text(e.path());
    out.text(e.problem());
  } catch (const std::exception& e) {
    out = ByteWriter();
    out.value(kOtherError);
    out.text(e.what());
  } catch (...) {
    out = ByteWriter();
    out.value(kOtherError);
    out.text("unknown exception");
  }
  write_all(fd, out.buffer());
  ::close(fd);
  ::_exit(0);  // no atexit handlers or destructors of the parent's objects in the child
}

int default_timeout_seconds() {
  const char* value = std::getenv("PLASTICFIT_READER_TIMEOUT");
  const int seconds = value ? std::atoi(value) : 0;
  return seconds > 0 ? seconds : 300;
}

std::string signal_text(int signal) {
  const char* name = ::strsignal(signal);
  return "signal " + std::to_string(signal) + (name ? std::string(", ") + name : std::string());
}

}  // namespace

std::string read_in_child(const std::string& path, const std::string& reader,
                          const std::function<void(ByteWriter&)>& read, int timeout_seconds) {
  if (timeout_seconds <= 0) timeout_seconds = default_timeout_seconds();
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw FileError(path, std::string("cannot start the reader: ") + std::strerror(errno));
  const pid_t child = ::fork();
  if (child < 0) {
    const int error = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw FileError(path, std::string("cannot start the reader: ") + std::strerror(error));
  }
  if (child == 0) {
    ::close(fds[0]);
    run_child(fds[1], read);
  }
  ::close(fds[1]);

  std::string bytes;
  bool timed_out = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_seconds);
  char chunk[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd wait{fds[0], POLLIN, 0};
    const int ready = ::poll(&wait, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;  // time is checked above
    const ssize_t n = ::read(fds[0], chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    bytes.append(chunk, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (timed_out) ::kill(child, SIGKILL);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out)
    throw FileError(path, reader + " was still reading after " + std::to_string(timeout_seconds) +
                              " s and was stopped; the file is probably broken");
  if (WIFSIGNALED(status))
    throw FileError(path, reader + " crashed on this file (" + signal_text(WTERMSIG(status)) +
                              "); it is broken or in a form the reader cannot handle");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || bytes.empty())
    throw FileError(path, reader + " failed on this file (exit status " +
                              std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  ByteReader in(bytes);
  const char kind = in.value<char>();
  if (kind == kFileError) {
    std::string error_path = in.text();
    throw FileError(std::move(error_path), in.text());
  }
  if (kind == kOtherError) throw FileError(path, reader + " failed: " + in.text());
  return bytes.substr(1);
}

}  // namespace pf
