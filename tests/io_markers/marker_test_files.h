#pragma once
// Scratch files and error expectations shared by the marker I/O tests.
#include "core/markers.h"
#include "io/file_error.h"

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>

namespace pf::test {

// A path under the test output folder; each test uses its own names, as ctest may run the
// test cases in parallel.
inline std::string output_path(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::path(PLASTICFIT_TEST_OUTPUT) / "io_markers";
  std::filesystem::create_directories(folder);
  return (folder / name).string();
}

// Writes `contents` byte for byte (no line-end translation) and returns the path.
inline std::string write_test_file(const std::string& name, const std::string& contents) {
  const std::string path = output_path(name);
  std::ofstream(path, std::ios::binary) << contents;
  return path;
}

inline std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline std::string slicer_data(const std::string& name) {
  return std::string(PLASTICFIT_SHARED_DATA) + "/slicer/" + name;
}

// Same bits, so -0.0 differs from 0.0 and every last digit counts.
inline bool bit_identical(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0;
}

// Every kind, with values whose text is easy to get wrong (long fractions, a denormal, huge,
// negative zero), labels with quotes, commas and non-ASCII text, and some locked markers.
inline MarkerSet example_markers() {
  MarkerSet markers;
  markers.landmarks = {
      {"nasion", {0.1 + 0.2, -0.0, 1.0 / 3.0}, {-43.3769, -23.1343, 0.0}, false},
      {"left \"pole\", upper", {M_PI * 100, 4.9e-324, -1e300}, {1e-9, 2e-9, -3e-9}, true},
      {"\u00fcmlaut \u2013 dash", {std::nextafter(1.0, 2.0), 2, 3}, {12.5, -93.5, 7.5}, false},
  };
  markers.icp = {{"", {1, 2, 3}, false},
                 {"rim", {-123456.78901234567, 0.5, -0.25}, true},
                 {"F-3", {7, 8, 9}, false}};
  markers.attachments = {{"tendon", {10, 20, 30}, {11, 21, 31}, true},
                         {"bone", {-1, -2, -3}, {-1.5, -2.5, -3.5}, false}};
  return markers;
}

// `read` must throw a FileError naming `path` whose message holds every fragment.
inline void expect_file_error(const std::function<void()>& read, const std::string& path,
                              std::initializer_list<std::string> fragments) {
  try {
    read();
    ADD_FAILURE() << "no FileError for " << path;
  } catch (const FileError& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.path(), path);
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    for (const std::string& fragment : fragments) {
      EXPECT_NE(message.find(fragment), std::string::npos)
          << "'" << fragment << "' is not in: " << message;
    }
  }
}

}  // namespace pf::test
