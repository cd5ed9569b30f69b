#include "app/fit_job/output_folder.h"

#include "io/atomic_file.h"
#include "io/file_error.h"

#include <filesystem>
#include <system_error>

namespace pf {

std::vector<std::string> prepare_output_files(const std::string& dir,
                                              std::initializer_list<const char*> names) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) {
    throw FileError(
        dir, "cannot create the output folder" + (error ? ": " + error.message() : std::string()));
  }
  std::vector<std::string> paths;
  for (const char* name : names) {
    paths.push_back((fs::path(dir) / name).string());
    require_replaceable(paths.back());
  }
  return paths;
}

}  // namespace pf
