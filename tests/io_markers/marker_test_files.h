#pragma once
// Scratch files and example markers shared by the marker I/O tests.
#include "core/types/markers.h"
#include "tests/support/file_errors.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <cmath>
#include <cstring>
#include <string>

namespace pf::test {

// Writes `contents` byte for byte (no line-end translation) into this test's folder and returns
// the path.
inline std::string write_test_file(const std::string& name, const std::string& contents) {
  return write_text(test_folder() / name, contents);
}

inline std::string slicer_data(const std::string& name) { return test_data("slicer/" + name); }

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

}  // namespace pf::test
