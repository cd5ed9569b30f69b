#pragma once
// Scratch case folders for the fit job's tests: each test gets its own folder, as ctest may run
// the test cases in parallel.
#include <filesystem>
#include <fstream>
#include <string>

namespace pf::test {

inline std::filesystem::path fresh_folder(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::path(PLASTICFIT_TEST_OUTPUT) / "fit_job" /
                                       name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

inline std::string write_text(const std::filesystem::path& path, const std::string& contents) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << contents;
  return path.string();
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace pf::test
