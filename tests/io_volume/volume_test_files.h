#pragma once
// Test helpers for the volume readers: byte-level copies of the shared scans and expected voxel
// positions. Paths into the shared data and each test's scratch folder come from tests/support.
#include "core/types/volume.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <array>
#include <string>
#include <vector>

namespace pf::test {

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
