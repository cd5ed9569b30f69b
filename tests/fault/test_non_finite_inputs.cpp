// NaN and infinity in every kind of input file are refused with an error naming the file; none
// is silently dropped, merged or turned into a number.
#include "tests/fault/file_replay.h"
#include "tests/support/file_errors.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace pf {
namespace {

using test::expect_file_error;

struct NonFiniteFile {
  const char* name;  // read by the reader for its name (file_replay.h)
  std::string contents;
  const char* problem;
};

std::string float_bytes(float value) {
  std::string bytes(4, '\0');
  std::memcpy(bytes.data(), &value, 4);  // little-endian host, as STL and NIfTI here
  return bytes;
}

std::string binary_stl_with_corner(float x) {
  std::string data = std::string("binary").append(74, ' ') + std::string("\1\0\0\0", 4);
  data += float_bytes(0) + float_bytes(0) + float_bytes(1);  // normal
  data += float_bytes(x) + float_bytes(0) + float_bytes(0);
  data += float_bytes(1) + float_bytes(0) + float_bytes(0);
  data += float_bytes(0) + float_bytes(1) + float_bytes(0);
  return data + std::string(2, '\0');
}

// A 1 x 1 x 1 uint8 NIfTI whose sform translation holds `offset`.
std::string nifti_with_sform_offset(float offset) {
  std::string header(352, '\0');
  const auto put16 = [&](std::size_t at, std::int16_t v) { std::memcpy(&header[at], &v, 2); };
  const auto put32 = [&](std::size_t at, float v) { std::memcpy(&header[at], &v, 4); };
  const std::int32_t size = 348;
  std::memcpy(&header[0], &size, 4);
  for (int d = 0; d < 4; ++d) put16(40 + 2 * d, d == 0 ? 3 : 1);
  put16(70, 2);
  put16(72, 8);
  for (int d = 0; d < 4; ++d) put32(76 + 4 * d, 1.0f);
  put32(108, 352);
  put16(254, 1);  // sform_code
  for (int r = 0; r < 3; ++r) {
    put32(280 + 16 * r + 4 * r, 1.0f);
    put32(280 + 16 * r + 12, r == 1 ? offset : 0.0f);
  }
  std::memcpy(&header[344], "n+1", 4);
  return header + std::string(1, '\7');
}

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

const NonFiniteFile kFiles[] = {
    {"points.csv", "x,y,z\n1,2,3\n4,inf,6\n", "line 3: y is not a finite number"},
    {"pairs.csv", "template_x,template_y,template_z,target_x,target_y,target_z\n0,0,0,nan,0,0\n",
     "line 2: target_x is not a finite number"},
    {"points_overflow.csv", "x,y,z\n1e999,0,0\n", "line 2: x is out of range"},
    {"fiducials.fcsv",
     "# CoordinateSystem = LPS\nvtkMRMLMarkupsFiducialNode_1,1,NaN,3,0,0,0,1,1,1,0,F-1,,\n",
     "line 2: y is not a finite number"},
    {"markers.mrk.json",
     R"({"markups": [{"type": "Fiducial", "controlPoints": [{"label": "tip", "position": [1, 2e999, 3]}]}]})",
     "invalid JSON: number overflow parsing '2e999'"},
    {"mesh.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n", "NaN or infinity"},
    {"mesh_inf.obj", "v 0 0 0\nv 1 0 -inf\nv 0 1 0\nf 1 2 3\n", "NaN or infinity"},
    {"ascii.stl",
     "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 nan 0\n"
     "endloop\nendfacet\nendsolid s\n",
     "not a finite number"},
    {"binary_nan.stl", binary_stl_with_corner(kNaN), "not a finite number"},
    {"binary_inf.stl", binary_stl_with_corner(kInf), "not a finite number"},
    {"mesh.ply",
     "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float "
     "z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 "
     "nan\n3 0 1 2\n",
     "NaN or infinity"},
    {"mesh.vtk",
     "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 double\n0 0 0 1 0 0 0 nan "
     "0\nPOLYGONS 1 4\n3 0 1 2\n",
     "Error reading ascii data"},  // VTK's words for a "nan" it cannot parse
    {"tet.veg",
     "*VERTICES\n4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 inf\n*ELEMENTS\nTET\n1 4 0\n1 1 2 3 4\n",
     "NaN or infinity"},
    {"scan.nii", nifti_with_sform_offset(kNaN), "not finite"},
    {"scan_inf.nii", nifti_with_sform_offset(kInf), "not finite"},
};

class NonFiniteInput : public ::testing::TestWithParam<NonFiniteFile> {};

TEST_P(NonFiniteInput, IsRefusedNamingTheFile) {
  const NonFiniteFile& file = GetParam();
  const std::string path = test::write_text(test::fresh_folder("input") / file.name, file.contents);
  expect_file_error([&] { test::read_as_the_app_does(path); }, path, file.problem);
}

INSTANTIATE_TEST_SUITE_P(EveryFormat, NonFiniteInput, ::testing::ValuesIn(kFiles),
                         [](const auto& info) { return test::test_name_of_file(info.param.name); });

}  // namespace
}  // namespace pf
