// `plasticfit-cli info`: the JSON a user gets for real scans, and its errors.
// Expected positions: see tests/io_volume (derived from the raw NIfTI headers and the DICOM tags).
#include "tests/support/cli_run.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using pf::test::CliRun;
using pf::test::run_cli;
using pf::test::test_data;

nlohmann::json info(const std::vector<std::string>& args) {
  const CliRun run = run_cli(args);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return nlohmann::json::parse(run.out);
}

void expect_vector(const nlohmann::json& actual, const std::vector<double>& expected,
                   double tolerance) {
  ASSERT_EQ(actual.size(), expected.size()) << actual;
  for (std::size_t n = 0; n < expected.size(); ++n)
    EXPECT_NEAR(actual[n].get<double>(), expected[n], tolerance) << actual;
}

// Exit code 1 and one line on stderr that names `path`.
void expect_error_naming(const CliRun& run, const std::string& path, const std::string& problem) {
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_NE(run.err.find(path), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(problem), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "one line: " << run.err;
}

// anatomical.nii: sform diag(-2, 2, 2) + (32, -40, -16) in RAS; raw word at (32, 40, 24) = 2971.
TEST(InfoCommand, NiftiGeometryAndVoxel) {
  const std::string path = test_data("volumes/orientation/anatomical.nii");
  const nlohmann::json json = info({"info", path, "--voxel", "32", "40", "24"});
  EXPECT_EQ(json["file"], path);
  EXPECT_EQ(json["size"], nlohmann::json({33, 41, 25}));
  expect_vector(json["spacing"], {2, 2, 2}, 1e-9);
  expect_vector(json["origin"], {-32, 40, -16}, 1e-9);
  const std::vector<std::vector<double>> direction = {{1, 0, 0}, {0, -1, 0}, {0, 0, 1}};
  for (int r = 0; r < 3; ++r) expect_vector(json["direction"][r], direction[r], 1e-9);
  const std::vector<std::vector<double>> matrix = {
      {2, 0, 0, -32}, {0, -2, 0, 40}, {0, 0, 2, -16}, {0, 0, 0, 1}};
  for (int r = 0; r < 4; ++r) expect_vector(json["voxel_to_lps"][r], matrix[r], 1e-9);
  EXPECT_EQ(json["pixel_type"], "int16");
  EXPECT_TRUE(json["warnings"].empty());
  EXPECT_EQ(json["voxel"], nlohmann::json({32, 40, 24}));
  expect_vector(json["lps"], {32, -40, 32}, 1e-9);
  EXPECT_EQ(json["value"].get<double>(), 2971.0);
}

TEST(InfoCommand, LsaOrientedNifti) {
  const nlohmann::json json = info({"info", pf::test::demo_scan(), "--voxel", "42", "64", "15"});
  expect_vector(json["lps"], {84, 209, 128}, 1e-4);
  expect_vector(json["spacing"], {2, 2, 3}, 1e-6);
}

// First slice exact (IPP of brain_001); the uneven gaps are reported.
TEST(InfoCommand, UnevenDicomSeries) {
  const nlohmann::json json =
      info({"info", test_data("dicom/brain-series"), "--voxel", "0", "0", "0"});
  EXPECT_EQ(json["size"], nlohmann::json({256, 256, 20}));
  expect_vector(json["lps"], {-110.5, -78.3063, -72.7575}, 1e-9);
  ASSERT_EQ(json["warnings"].size(), 1u);
  EXPECT_NE(json["warnings"][0].get<std::string>().find("uneven"), std::string::npos);
}

// MR_small: IPP -83.9063\-91.2\6.6406, identity orientation, 0.3125 mm pixels.
TEST(InfoCommand, SingleDicomFile) {
  const nlohmann::json json =
      info({"info", test_data("dicom/single/MR_small.dcm"), "--voxel", "10", "20", "0"});
  expect_vector(json["lps"], {-83.9063 + 3.125, -91.2 + 6.25, 6.6406}, 1e-4);
  EXPECT_TRUE(json["value"].is_number());
}

fs::path mixed_folder() {
  const fs::path folder = pf::test::fresh_folder("mixed_series");
  for (const char* name : {"brain_002.dcm", "brain_003.dcm", "brain_004.dcm"})
    fs::copy_file(test_data("dicom/brain-series/") + name, folder / name);
  fs::copy_file(test_data("dicom/single/CT_small.dcm"), folder / "ct.dcm");
  return folder;
}

TEST(InfoCommand, SeveralSeriesNeedAChoice) {
  const std::string folder = mixed_folder().string();
  const CliRun run = run_cli({"info", folder});
  expect_error_naming(run, folder, "2 DICOM series");
  EXPECT_NE(run.err.find("0.0.0.0.3.8811.2.20010413115754.12432"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("1.3.6.1.4.1.5962.1.3.1.1.20040119072730.12322"), std::string::npos)
      << run.err;
  const nlohmann::json json =
      info({"info", folder, "--series", "0.0.0.0.3.8811.2.20010413115754.12432"});
  EXPECT_EQ(json["size"], nlohmann::json({256, 256, 3}));
}

TEST(InfoCommand, MissingFile) {
  const std::string path = test_data("volumes/no_such_scan.nii.gz");
  expect_error_naming(run_cli({"info", path}), path, "no such file");
}

TEST(InfoCommand, TruncatedDicom) {
  const std::string path = test_data("dicom/single/MR_truncated.dcm");
  expect_error_naming(run_cli({"info", path}), path, "truncated");
}

TEST(InfoCommand, VoxelOutsideTheVolume) {
  const std::string path = test_data("volumes/orientation/anatomical.nii");
  expect_error_naming(run_cli({"info", path, "--voxel", "33", "0", "0"}), path, "outside");
}

}  // namespace
