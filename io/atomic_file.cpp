#include "io/atomic_file.h"

#include "io/file_error.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace pf {

namespace {

std::string temporary_name(const std::string& path) {
  return path + ".tmp-" + std::to_string(::getpid());
}

void fsync_file(const std::string& file, const std::string& target) {
  const int fd = ::open(file.c_str(), O_RDONLY);
  if (fd < 0)
    throw FileError(target, std::string("cannot reopen for sync: ") + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) throw FileError(target, std::string("cannot sync to disk: ") + std::strerror(err));
}

void commit(const std::string& temporary, const std::string& path) {
  fsync_file(temporary, path);
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    throw FileError(path, "cannot replace the file: " + reason);
  }
}

}  // namespace

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write) {
  replace_file_atomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw FileError(path, std::string("cannot create the file: ") + std::strerror(errno));
    write(out);
    out.flush();
    if (!out) throw FileError(path, "writing failed (disk full?)");
    out.close();
    if (!out) throw FileError(path, "closing failed (disk full?)");
  });
}

void require_replaceable(const std::string& path) {
  struct stat status {};
  if (::stat(path.c_str(), &status) == 0 && !S_ISREG(status.st_mode)) {
    throw FileError(path, "exists and is not a regular file; not replacing it");
  }
}

void replace_file_atomically(const std::string& path,
                             const std::function<void(const std::string& temporary)>& write) {
  require_replaceable(path);
  const std::string temporary = temporary_name(path);
  try {
    write(temporary);
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
  commit(temporary, path);
}

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw FileError(path, "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw FileError(path, "reading failed");
  return buffer.str();
}

}  // namespace pf
