// `labelmap`, `evaluate` and `sample-boundary` on real scans: what they write re-reads with the
// scan's geometry, the figures are right where they are known, broken inputs name the file.
#include "io/markers/marker_io.h"
#include "io/volume/volume_reader.h"
#include "tests/support/cli_run.h"
#include "tests/support/obj_text.h"
#include "tests/support/test_files.h"
#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;
using pf::test::CliRun;
using pf::test::run_cli;
using pf::test::test_data;

// A small real T1 (33 x 41 x 25 voxels of 2 mm, L,A,S) whose grid the label maps take.
std::string scan() { return test_data("volumes/orientation/anatomical.nii"); }
std::string skull_strip() {
  return test_data("volumes/kmeans-t1/KmeansTest_T1RawSkullStrip.nii.gz");
}

// A sphere of radius 15 mm around the scan's centre voxel, moved by `shift` mm.
std::string sphere_file(const fs::path& folder, const Eigen::Vector3d& shift = {0, 0, 0}) {
  const pf::Volume grid = pf::read_volume(scan());
  pf::Mesh sphere = pf::test::icosphere(3, 15.0);
  const Eigen::Vector3d centre = grid.lps_of_voxel(Eigen::Vector3d(16, 20, 12)) + shift;
  sphere.vertices.rowwise() += centre.transpose();
  return pf::test::write_obj_text(folder / "sphere.obj", sphere).string();
}

void expect_error_naming(const CliRun& run, const std::string& path, const std::string& problem) {
  EXPECT_EQ(run.exit_code, 1) << run.out;
  EXPECT_NE(run.err.find(path), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(problem), std::string::npos) << run.err;
}

TEST(EvaluationCli, LabelmapTakesTheScansGrid) {
  const fs::path folder = pf::test::fresh_folder("labelmap");
  const std::string output = (folder / "labels.nii.gz").string();
  const CliRun run = run_cli({"labelmap", sphere_file(folder), "--like", scan(), "-o", output});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const pf::Volume grid = pf::read_volume(scan());
  const pf::Volume labels = pf::read_volume(output);
  EXPECT_EQ(labels.size, grid.size);
  EXPECT_LT((labels.voxel_to_lps - grid.voxel_to_lps).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_TRUE(labels.warnings.empty());
  double inside = 0;
  for (const float value : labels.voxels) {
    EXPECT_TRUE(value == 0.0f || value == 1.0f) << value;
    inside += value;
  }
  EXPECT_NEAR(inside * 8.0 / (4.0 / 3.0 * M_PI * std::pow(15.0, 3)), 1.0, 0.03);
}

TEST(EvaluationCli, EvaluateAgainstALabelMap) {
  const fs::path folder = pf::test::fresh_folder("evaluate");
  const std::string sphere = sphere_file(folder);
  const std::string labels = (folder / "labels.nii.gz").string();
  ASSERT_EQ(run_cli({"labelmap", sphere, "--like", scan(), "-o", labels}).exit_code, 0);

  const std::string json_path = (folder / "same.json").string();
  const CliRun same = run_cli({"evaluate", sphere, "--mask", labels, "--json", json_path});
  ASSERT_EQ(same.exit_code, 0) << same.err;
  EXPECT_NE(same.out.find("Dice 1.0000"), std::string::npos) << same.out;
  const nlohmann::json json = nlohmann::json::parse(pf::test::read_text(json_path));
  EXPECT_EQ(json["dice"].get<double>(), 1.0);
  // Only the voxels' staircase separates the sphere from its own label map (2 mm voxels).
  EXPECT_LT(json["surface_distance_mm"]["mean"].get<double>(), 0.8);
  EXPECT_LT(json["surface_distance_mm"]["max"].get<double>(), 2.0);

  const fs::path moved_folder = folder / "moved";
  const std::string moved = sphere_file(moved_folder, {4, 0, 0});
  const std::string moved_json = (folder / "moved.json").string();
  ASSERT_EQ(run_cli({"evaluate", moved, "--mask", labels, "--json", moved_json}).exit_code, 0);
  const nlohmann::json shifted = nlohmann::json::parse(pf::test::read_text(moved_json));
  EXPECT_LT(shifted["dice"].get<double>(), 0.85);
  EXPECT_GT(shifted["dice"].get<double>(), 0.7);
  EXPECT_GT(shifted["surface_distance_mm"]["mean"].get<double>(), 1.5);
  EXPECT_GT(shifted["surface_distance_mm"]["max"].get<double>(), 3.5);
}

TEST(EvaluationCli, SampleBoundaryOfTheSubjectsBrain) {
  const fs::path folder = pf::test::fresh_folder("sample");
  const std::string output = (folder / "icp.csv").string();
  const CliRun run = run_cli({"sample-boundary", skull_strip(), "-n", "300", "-o", output});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<pf::MarkerPoint> points = pf::read_point_csv(output);
  ASSERT_EQ(points.size(), 300u);
  int axial = 0, coronal = 0, sagittal = 0;
  for (const pf::MarkerPoint& point : points) {
    axial += point.label.rfind("axial", 0) == 0;
    coronal += point.label.rfind("coronal", 0) == 0;
    sagittal += point.label.rfind("sagittal", 0) == 0;
  }
  EXPECT_EQ(axial + coronal + sagittal, 300);
  EXPECT_GT(std::min({axial, coronal, sagittal}), 50);
}

TEST(EvaluationCli, BrokenInputsNameTheFile) {
  const fs::path folder = pf::test::fresh_folder("broken");
  const std::string sphere = sphere_file(folder);
  const std::string missing = (folder / "missing.obj").string();
  expect_error_naming(
      run_cli({"labelmap", missing, "--like", scan(), "-o", (folder / "a.nii.gz").string()}),
      missing, "cannot open");
  // A scan is not a mask.
  expect_error_naming(run_cli({"evaluate", sphere, "--mask", scan()}), scan(), "not a mask");
  expect_error_naming(run_cli({"sample-boundary", scan(), "-o", (folder / "icp.csv").string()}),
                      scan(), "not a mask");
  // An open surface has no inside.
  pf::Mesh open = pf::test::icosphere(2, 10.0);
  open.triangles.conservativeResize(open.triangles.rows() - 1, 3);
  const std::string open_path = pf::test::write_obj_text(folder / "open.obj", open).string();
  expect_error_naming(
      run_cli({"labelmap", open_path, "--like", scan(), "-o", (folder / "b.nii.gz").string()}),
      open_path, "not closed");
  const std::string unwritable = (folder / "no folder" / "labels.nii.gz").string();
  expect_error_naming(run_cli({"labelmap", sphere, "--like", scan(), "-o", unwritable}), unwritable,
                      "cannot create");
  // A surface far outside the grid gives an empty label map, which has no boundary.
  const std::string away = sphere_file(folder / "away", {500, 0, 0});
  const std::string empty = (folder / "empty.nii.gz").string();
  ASSERT_EQ(run_cli({"labelmap", away, "--like", scan(), "-o", empty}).exit_code, 0);
  expect_error_naming(run_cli({"sample-boundary", empty, "-o", (folder / "c.csv").string()}), empty,
                      "empty");
}

}  // namespace
