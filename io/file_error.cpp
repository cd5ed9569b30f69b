#include "io/file_error.h"

namespace pf {

FileError::FileError(std::string path, std::string problem)
    : std::runtime_error(path + ": " + problem),
      path_(std::move(path)),
      problem_(std::move(problem)) {}

}  // namespace pf
