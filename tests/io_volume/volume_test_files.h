#pragma once
// Test helpers: paths into the shared data, scratch folders and byte-level file copies.
#include "core/volume.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace pf::test {

inline std::string shared_data(const std::string& relative) {
  return std::string(PLASTICFIT_SHARED_DATA) + "/" + relative;
}

// A fresh, empty folder under the test output folder.
inline std::filesystem::path fresh_folder(const std::string& name) {
  const std::filesystem::path folder =
      std::filesystem::path(PLASTICFIT_TEST_OUTPUT) / "io_volume" / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

// The bytes of a file, decompressed when it is gzip (zlib reads plain files unchanged).
inline std::vector<unsigned char> file_bytes(const std::string& path) {
  std::vector<unsigned char> bytes;
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file) return bytes;
  unsigned char chunk[65536];
  int count = 0;
  while ((count = gzread(file, chunk, sizeof chunk)) > 0)
    bytes.insert(bytes.end(), chunk, chunk + count);
  gzclose(file);
  return bytes;
}

inline void write_bytes(const std::filesystem::path& path,
                        const std::vector<unsigned char>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

struct VoxelPosition {
  std::array<int, 3> ijk;
  std::array<double, 3> lps;
};

inline void expect_positions(const Volume& volume, const std::vector<VoxelPosition>& expected,
                             double tolerance_mm) {
  for (const VoxelPosition& e : expected) {
    const Eigen::Vector3d lps = volume.lps_of_voxel(Eigen::Vector3d(e.ijk[0], e.ijk[1], e.ijk[2]));
    for (int axis = 0; axis < 3; ++axis)
      EXPECT_NEAR(lps[axis], e.lps[axis], tolerance_mm)
          << volume.source << " voxel (" << e.ijk[0] << ", " << e.ijk[1] << ", " << e.ijk[2]
          << ") axis " << axis;
  }
}

}  // namespace pf::test
