#pragma once
#include <stdexcept>
#include <string>

namespace pf {

// A file could not be read or written. what() is "<path>: <problem>", ready to show a user.
class FileError : public std::runtime_error {
 public:
  FileError(std::string path, std::string problem);
  const std::string& path() const { return path_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string path_;
  std::string problem_;
};

}  // namespace pf
