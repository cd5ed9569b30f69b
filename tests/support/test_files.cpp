#include "tests/support/test_files.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <stdexcept>

namespace pf::test {

namespace fs = std::filesystem;

fs::path test_folder() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (!info) throw std::logic_error("test_folder(): no test is running");
  const fs::path folder = fs::path(PLASTICFIT_TEST_OUTPUT) / info->test_suite_name() / info->name();
  fs::create_directories(folder);
  return folder;
}

fs::path fresh_folder(const std::string& name) {
  const fs::path folder = absent_path(name);
  fs::create_directories(folder);
  return folder;
}

fs::path absent_path(const std::string& name) {
  const fs::path path = test_folder() / name;
  fs::remove_all(path);
  return path;
}

std::string write_text(const fs::path& path, const std::string& contents) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << contents;
  return path.string();
}

void write_bytes(const fs::path& path, const std::vector<unsigned char>& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string test_data(const std::string& relative) {
  return std::string(PLASTICFIT_TEST_DATA) + "/" + relative;
}

std::string demo_scan() {
  return std::string(PLASTICFIT_SOURCE_DIR) + "/resources/demo/scan.nii.gz";
}

}  // namespace pf::test
