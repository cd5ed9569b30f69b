// Every input the fuzzers (fuzz/) or a review of the parsers found to crash, hang, leak or
// misbehave, replayed through its reader: each must now give a clear FileError naming the file.
#include "tests/fault/file_replay.h"
#include "tests/support/file_errors.h"

#include <gtest/gtest.h>

#include <string>

namespace pf {
namespace {

struct Finding {
  const char* file;     // in fuzz_inputs/; a .node or .ele is read with its pair
  const char* problem;  // what the error must say
  const char* was;      // what the input did before the fix
};

const Finding kFindings[] = {
    {"nifti_nan_vox_offset.nii", "invalid NIfTI header: vox_offset = nan",
     "UBSan: NaN converted to an integer (the size check of the voxel data)"},
    {"nifti_huge_vox_offset.nii", "invalid NIfTI header: vox_offset = 1e+30",
     "UBSan: 1e30 converted to a 64-bit integer"},
    {"nifti_7d_volume_count_overflow.nii", "holds 1152780773560811521 volumes (a 7-D NIfTI",
     "UBSan: int overflow multiplying the sizes of dimensions 4 to 7"},
    {"tetgen_huge_node_count.node",
     "line 1: the header announces 999999999999 nodes, more than the 27 bytes",
     "ASan: a 24 TB allocation for the announced nodes"},
    {"tetgen_huge_tet_count.ele",
     "line 1: the header announces 88888888888 tetrahedra, more than the 26 bytes",
     "ASan: a 1.4 TB allocation for the announced tetrahedra"},
    {"tetgen_largest_first_node_number.node",
     "line 2: node numbers start at 9223372036854775807; TetGen numbers from 0 or 1",
     "UBSan: signed overflow computing the next node number"},
    {"veg_huge_vertex_count.veg",
     "line 2: the header announces 77777777777 vertices, more than the 36 bytes",
     "ASan: a 1.9 TB allocation for the announced vertices"},
    {"ply_endless_element_without_properties.ply",
     "element 'junk' announces 99999999999 rows, more than the 72 bytes",
     "a hang: 1e11 rows of nothing checked one by one"},
    {"markups_number_overflow.mrk.json", "invalid JSON: number overflow parsing '2e999'",
     "nlohmann's out_of_range exception escaped the reader (not a FileError)"},
    {"vtk_tetrahedron_of_three_points.vtk", "cell 0 is a tetrahedron of 3 points",
     "ASan in the reader's child: the fourth corner read past VTK's point list"},
    {"vtu_boundary_triangle_beyond_int.vtu",
     "boundary triangle 0 refers to point 1e+30, not a point number",
     "UBSan in the reader's child: 1e30 converted to an int"},
    {"case_iterations_beyond_int.json",
     "setting 'max_iterations_per_stage' must be a whole number in the range of an int",
     "1e19 iterations silently wrapped to a negative int"},
    {"case_iterations_below_int.json",
     "setting 'max_iterations_per_stage' must be a whole number in the range of an int",
     "-3e9 iterations silently wrapped to a positive int"},
};

class FuzzFinding : public ::testing::TestWithParam<Finding> {};

TEST_P(FuzzFinding, IsAClearFileErrorNamingTheFile) {
  const std::string path = std::string(PLASTICFIT_FUZZ_INPUTS) + "/" + GetParam().file;
  test::expect_file_error([&] { test::read_as_the_app_does(path); }, path, GetParam().problem);
}

INSTANTIATE_TEST_SUITE_P(Replayed, FuzzFinding, ::testing::ValuesIn(kFindings),
                         [](const auto& info) { return test::test_name_of_file(info.param.file); });

}  // namespace
}  // namespace pf
