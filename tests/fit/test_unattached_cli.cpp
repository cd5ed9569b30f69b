// `plasticfit-cli fit` on a case folder without attachments.csv, as a user runs it: a sphere
// template, ICP markers and landmarks on a kidney-like target. The report's "before" is the
// similarity alignment, the outputs are those of an attached fit.
#include "kidney_case.h"

#include "core/types/markers.h"
#include "core/types/mesh.h"
#include "io/markers/marker_io.h"
#include "io/mesh/mesh_io.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_files.h"
#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace pf {
namespace {

namespace fs = std::filesystem;

TEST(UnattachedFitCommand, FitsASphereToAKidneyFromAFolderWithoutAttachments) {
  const fs::path dir = test::fresh_folder("kidney");
  const fs::path case_dir = dir / "case";
  fs::create_directories(case_dir);
  const Mesh sphere = test::icosphere(2, 25.0);
  write_mesh((case_dir / "template.obj").string(), sphere);
  const Mesh truth = test::mapped_mesh(sphere, test::kidney_map);
  std::vector<MarkerPoint> icp;
  for (const Eigen::Vector3d& z : test::surface_samples(truth, 150, 5))
    icp.push_back({"icp " + std::to_string(icp.size() + 1), z, false});
  write_point_csv((case_dir / "icp.csv").string(), icp);
  std::vector<MarkerPair> landmarks;
  for (const MarkerPair& l : test::extreme_landmarks(sphere.vertices, test::kidney_map))
    landmarks.push_back({l.label, l.template_point, l.target, false});
  write_pair_csv((case_dir / "landmarks.csv").string(), landmarks);
  const fs::path out = dir / "out";

  const test::CliRun run = test::run_cli({"fit", case_dir.string(), "-o", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_NE(run.err.find("ICP markers iteration"), std::string::npos) << run.err;

  const Mesh surface = read_mesh((out / "result.obj").string());
  ASSERT_EQ(surface.vertices.rows(), sphere.vertices.rows());
  EXPECT_EQ(surface.triangles, sphere.triangles);
  const nlohmann::json report = nlohmann::json::parse(test::read_text(out / "report.json"));
  EXPECT_EQ(report["status"], "finished");
  const nlohmann::json& errors = report["errors"]["icp"];
  EXPECT_EQ(errors["count"], 150);
  EXPECT_LE(errors["mean_after_mm"].get<double>(), 0.25) << report.dump(2);
  EXPECT_LE(errors["max_after_mm"].get<double>(), 1.3) << report.dump(2);
  // "before" is the similarity alignment: close in position, far in shape, not the sphere
  // where it was given (over 100 mm away).
  EXPECT_GT(errors["max_before_mm"].get<double>(), 5.0);
  EXPECT_LT(errors["mean_before_mm"].get<double>(), 20.0);
  const Mesh tets = read_mesh((out / "result.vtu").string());
  EXPECT_EQ(tets.cell_data.at("s").rows(), tets.tets.rows());
}

TEST(UnattachedFitCommand, SaysWhenTheMarkersLieOnOnePlane) {
  const fs::path dir = test::fresh_folder("flat");
  write_mesh((dir / "template.obj").string(), test::icosphere(2, 25.0));
  std::vector<MarkerPoint> icp;
  for (int i = 0; i < 40; ++i)
    icp.push_back(
        {"", Eigen::Vector3d(30 * std::cos(0.3 * i), 20 * std::sin(0.7 * i), 5.0), false});
  write_point_csv((dir / "icp.csv").string(), icp);
  const test::CliRun run = test::run_cli({"fit", dir.string(), "-o", (dir / "out").string()});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("lie on one plane"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(dir.string()), std::string::npos) << run.err;
}

}  // namespace
}  // namespace pf
