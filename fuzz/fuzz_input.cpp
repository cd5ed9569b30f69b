#include "fuzz_input.h"

#include "io/file_error.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <typeinfo>
#include <fstream>
#include <string_view>
#include <unistd.h>

namespace pf::fuzz {

namespace fs = std::filesystem;

const fs::path& scratch_folder() {
  static const fs::path folder = [] {
    const char* tmp = std::getenv("TMPDIR");
    fs::path path =
        fs::path(tmp && *tmp ? tmp : "/tmp") / ("plasticfit-fuzz-" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
    std::atexit([] {
      std::error_code ignored;
      fs::remove_all(scratch_folder(), ignored);
    });
    return path;
  }();
  return folder;
}

std::string write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const fs::path path = scratch_folder() / name;
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}

std::vector<std::string> split_files(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string_view separator(kFileSeparator);
  std::vector<std::string> files;
  std::size_t start = 0;
  for (;;) {
    const std::size_t next = text.find(separator, start);
    files.emplace_back(text.substr(start, next == std::string_view::npos ? next : next - start));
    if (next == std::string_view::npos) return files;
    start = next + separator.size();
  }
}

namespace {

[[noreturn]] void bug(const std::string& what) {
  std::fprintf(stderr, "\nfuzz: BUG: %s\n", what.c_str());
  std::abort();
}

bool names(const std::string& error_path, const std::string& path) {
  return error_path == path || error_path.rfind(path + "/", 0) == 0;
}

}  // namespace

void expect_success_or_file_error(const std::string& path, const std::function<void()>& read,
                                  bool any_file) {
  try {
    read();
  } catch (const FileError& e) {
    if (e.path().empty() || (!any_file && !names(e.path(), path)))
      bug("a FileError names '" + e.path() + "', not " + path + ": " + e.what());
    if (e.problem().empty()) bug(std::string("a FileError says nothing: ") + e.what());
  } catch (const std::exception& e) {
    bug(std::string("not a FileError: ") + typeid(e).name() + ": " + e.what());
  } catch (...) {
    bug("an exception that is not a std::exception");
  }
}

}  // namespace pf::fuzz
