// `plasticfit-cli fit` run as a user runs it, on a tiny attached case with a known answer: a
// 20 x 10 x 10 mm box whose ends are attached to a copy stretched 1.25x along x, with ICP
// markers sampled on that copy. A uniform Fp = diag(1.25, 1, 1) reaches it without stress.
#include "core/fit/plastic_fit.h"
#include "core/types/mesh.h"
#include "io/markers/marker_io.h"
#include "io/mesh/mesh_io.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_files.h"
#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace pf {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using test::fresh_folder;
using test::read_text;
using test::run_cli;
using test::write_text;

const Eigen::Vector3d kSize(20, 10, 10);
constexpr double kStretch = 1.25;

Eigen::Vector3d stretched(const Eigen::Vector3d& p) { return {kStretch * p.x(), p.y(), p.z()}; }

// The closed surface of the box [0, kSize], a grid of `spacing` on each face.
Mesh box_surface(double spacing) {
  return test::box_surface(kSize, (kSize / spacing).array().round().cast<int>());
}

// Texture coordinates per vertex: any map will do, they must only survive.
Mesh with_uvs(Mesh mesh) {
  mesh.uvs.resize(mesh.vertices.rows(), 2);
  mesh.uvs.col(0) = mesh.vertices.col(0) / kSize.x();
  mesh.uvs.col(1) = (mesh.vertices.col(1) + mesh.vertices.col(2)) / (kSize.y() + kSize.z());
  mesh.uv_triangles = mesh.triangles;
  return mesh;
}

// Attachments on both end faces, ICP markers on the four long faces of the stretched copy.
// `far_end_shift` moves the attachment targets of the end at x = 20 along x.
void write_markers(const fs::path& dir, double far_end_shift = 0.0) {
  std::vector<MarkerPair> attachments;
  for (const double x : {0.0, kSize.x()}) {
    for (const auto& [y, z] : std::vector<std::pair<double, double>>{
             {2.5, 2.5}, {7.5, 2.5}, {2.5, 7.5}, {7.5, 7.5}, {5, 5}}) {
      const Eigen::Vector3d p(x, y, z);
      const Eigen::Vector3d shift(x > 0 ? far_end_shift : 0.0, 0, 0);
      attachments.push_back(
          {"end " + std::to_string(attachments.size() + 1), p, stretched(p) + shift, false});
    }
  }
  write_pair_csv((dir / "attachments.csv").string(), attachments);
  std::vector<MarkerPoint> icp;
  for (const double x : {3.0, 7.0, 11.0, 14.0, 18.0, 22.0}) {
    for (const double t : {2.8, 6.9}) {
      for (const Eigen::Vector3d& p : {Eigen::Vector3d(x, 0, t), Eigen::Vector3d(x, 10, t),
                                       Eigen::Vector3d(x, t, 0), Eigen::Vector3d(x, t, 10)}) {
        icp.push_back({"icp " + std::to_string(icp.size() + 1), p, false});
      }
    }
  }
  write_point_csv((dir / "icp.csv").string(), icp);
}

double mean_distance_to_stretched(const Vertices& result, const Vertices& rest) {
  double sum = 0.0;
  for (Eigen::Index v = 0; v < rest.rows(); ++v) {
    sum += (result.row(v).transpose() - stretched(rest.row(v).transpose())).norm();
  }
  return sum / static_cast<double>(rest.rows());
}

std::vector<nlohmann::json> log_lines(const fs::path& log) {
  std::istringstream text(read_text(log));
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(text, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

TEST(FitCommand, FitsAStretchedBoxFromAFolderCase) {
  const fs::path dir = fresh_folder("cli_box");
  const fs::path case_dir = dir / "case";
  fs::create_directories(case_dir);
  const Mesh box = box_surface(2.5);
  write_mesh((case_dir / "template.obj").string(), box);
  write_markers(case_dir);
  const fs::path out = dir / "out" / "nested";  // created by the command

  const CliRun run = run_cli({"fit", case_dir.string(), "-o", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_NE(run.err.find("iteration"), std::string::npos) << "progress on stderr: " << run.err;

  const Mesh surface = read_mesh((out / "result.obj").string());
  ASSERT_EQ(surface.vertices.rows(), box.vertices.rows());
  EXPECT_EQ(surface.triangles, box.triangles);
  EXPECT_LT(mean_distance_to_stretched(surface.vertices, box.vertices), 0.5);

  const nlohmann::json report = nlohmann::json::parse(read_text(out / "report.json"));
  EXPECT_EQ(report["status"], "finished");
  const nlohmann::json& icp = report["errors"]["icp"];
  EXPECT_EQ(icp["count"], 48);
  EXPECT_LE(icp["mean_after_mm"].get<double>(), 0.1) << report.dump(2);
  EXPECT_LE(icp["max_after_mm"].get<double>(), 0.1) << report.dump(2);
  EXPECT_GT(icp["max_before_mm"].get<double>(), 1.0) << "the template starts 5 mm short";
  ASSERT_EQ(report["markers"]["icp"].size(), 48u);
  EXPECT_EQ(report["markers"]["icp"][47]["label"], "icp 48");
  EXPECT_EQ(report["markers"]["attachments"][0]["label"], "end 1");
  EXPECT_GE(report["iterations"].get<int>(), 1);
  EXPECT_GT(report["tet_quality"]["after"]["min_dihedral_degrees"].get<double>(), 0.0);
  const nlohmann::json& given = report["settings"]["given"];
  const nlohmann::json& used = report["settings"]["used"];
  EXPECT_EQ(given["max_iterations_per_stage"], FitSettings{}.max_iterations_per_stage);
  EXPECT_EQ(used["eta_stop"], FitSettings{}.eta_stop);
  // No plasticfit.json: the weights were derived from the template, and the report says how.
  for (const char* derived : {"alpha", "beta", "attachment_stiffness", "icp_max_error_stop"}) {
    EXPECT_EQ(given[derived], 0.0) << derived;
    EXPECT_GT(used[derived].get<double>(), 0.0) << derived;
  }
  EXPECT_LT(used["icp_max_error_stop"].get<double>(), 0.1) << "1e-3 of the 25 mm box";

  const Mesh tets = read_mesh((out / "result.vtu").string());
  ASSERT_GT(tets.tets.rows(), 0);
  EXPECT_EQ(tets.cell_data.at("s").cols(), 6);
  EXPECT_EQ(tets.cell_data.at("s").rows(), tets.tets.rows());
  ASSERT_EQ(tets.cell_data.at("principal_stretches").cols(), 3);
  EXPECT_EQ(tets.cell_data.at("stretch_ratio").cols(), 1);
  const Eigen::MatrixXd& stretches = tets.cell_data.at("principal_stretches");
  EXPECT_TRUE(((stretches.col(0) - stretches.col(1)).array() >= 0).all());
  EXPECT_TRUE(((stretches.col(1) - stretches.col(2)).array() >= 0).all());

  // One line per iteration, then how the fit ended.
  const std::vector<nlohmann::json> lines = log_lines(out / "fit.log");
  ASSERT_EQ(lines.size(), report["iterations"].get<std::size_t>() + 1);
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
    const nlohmann::json& entry = lines[i];
    EXPECT_TRUE(entry.contains("stage") && entry.contains("objective") && entry.contains("eta"));
  }
  EXPECT_EQ(lines.back()["status"], "finished");
  EXPECT_EQ(lines.back()["iterations"], report["iterations"]);
  EXPECT_EQ(lines.back()["icp_max_mm"], icp["max_after_mm"]);
}

TEST(FitCommand, CarriesAHighResolutionSurfaceWithItsUvs) {
  const fs::path dir = fresh_folder("cli_highres");
  write_mesh((dir / "box.obj").string(), box_surface(2.5));
  const Mesh skin = with_uvs(box_surface(1.25));
  write_mesh((dir / "skin.obj").string(), skin);
  write_markers(dir);
  const std::string case_file = write_text(dir / "case.json", R"({
    "template": "box.obj", "attachments": "attachments.csv", "icp": "icp.csv",
    "high_resolution_surface": "skin.obj", "settings": {"max_iterations_per_stage": 20}})");
  const fs::path out = dir / "out";
  const CliRun run = run_cli({"fit", case_file, "-o", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const Mesh carried = read_mesh((out / "result_highres.obj").string());
  ASSERT_EQ(carried.vertices.rows(), skin.vertices.rows());
  EXPECT_EQ(carried.triangles, skin.triangles);
  ASSERT_TRUE(carried.has_uvs());
  EXPECT_LT((carried.uvs - skin.uvs).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_EQ(carried.uv_triangles, skin.uv_triangles);
  EXPECT_LT(mean_distance_to_stretched(carried.vertices, skin.vertices), 0.5);
  const nlohmann::json report = nlohmann::json::parse(read_text(out / "report.json"));
  EXPECT_EQ(report["high_resolution_surface"]["vertices"], skin.vertices.rows());
}

TEST(FitCommand, ResumesFromAPreviousResultsPlasticStrain) {
  const fs::path dir = fresh_folder("cli_resume");
  write_mesh((dir / "template.obj").string(), box_surface(2.5));
  write_markers(dir);
  const CliRun first = run_cli({"fit", dir.string(), "-o", (dir / "first").string()});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string case_file = write_text(dir / "resume.json", R"({
    "template": "template.obj", "attachments": "attachments.csv", "icp": "icp.csv",
    "resume_from": "first/result.vtu"})");
  const CliRun second = run_cli({"fit", case_file, "-o", (dir / "second").string()});
  ASSERT_EQ(second.exit_code, 0) << second.err;
  const nlohmann::json report = nlohmann::json::parse(read_text(dir / "second" / "report.json"));
  EXPECT_EQ(fs::path(report["resumed_from"].get<std::string>()), dir / "first" / "result.vtu");
  EXPECT_LE(report["errors"]["icp"]["max_after_mm"].get<double>(), 0.1);

  // A file without the template's s is refused, naming it.
  const std::string wrong = write_text(dir / "wrong.json", R"({
    "template": "template.obj", "icp": "icp.csv", "resume_from": "template.obj"})");
  const CliRun refused = run_cli({"fit", wrong, "-o", (dir / "third").string()});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find((dir / "template.obj").string()), std::string::npos) << refused.err;
}

TEST(FitCommand, CtrlCStopsAndWritesTheBestResultSoFar) {
  const fs::path dir = fresh_folder("cli_cancel");
  const Mesh box = box_surface(2.5);
  write_mesh((dir / "template.obj").string(), box);
  write_markers(dir);
  const fs::path out = dir / "out";
  // A few thousand tets: iterations long enough that the fit is still running at the signal.
  const CliRun run = test::run_cli_interrupted_at(
      {"fit", dir.string(), "-o", out.string(), "--max-volume", "0.5"}, " iteration 1:");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("cancelled"), std::string::npos) << run.err;
  const nlohmann::json report = nlohmann::json::parse(read_text(out / "report.json"));
  EXPECT_EQ(report["status"], "cancelled");
  EXPECT_EQ(read_mesh((out / "result.obj").string()).vertices.rows(), box.vertices.rows());
  EXPECT_TRUE(fs::exists(out / "result.vtu"));
}

// Attachments that contradict each other: the far end's are pulled 20 mm past the near end,
// which would turn the box inside out. The fit says it diverged, exits with 2 and still writes
// its best shape, the report and the log.
TEST(FitCommand, ADivergingFitSaysSoAndStillWritesItsResult) {
  const fs::path dir = fresh_folder("cli_diverged");
  const Mesh box = box_surface(2.5);
  write_mesh((dir / "template.obj").string(), box);
  write_markers(dir, -kStretch * kSize.x() - 20.0);
  const fs::path out = dir / "out";
  const CliRun run = run_cli({"fit", dir.string(), "-o", out.string()});
  EXPECT_EQ(run.exit_code, 2) << run.out << run.err;
  EXPECT_NE(run.err.find("the fit diverged"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("wrote the best result so far to " + out.string()), std::string::npos)
      << run.err;

  const nlohmann::json report = nlohmann::json::parse(read_text(out / "report.json"));
  EXPECT_EQ(report["status"], "diverged");
  EXPECT_NE(report["stop_reason"].get<std::string>().find("equilibrium"), std::string::npos)
      << report["stop_reason"];
  EXPECT_EQ(report["markers"]["attachments"].size(), 10u);
  const Mesh surface = read_mesh((out / "result.obj").string());
  ASSERT_EQ(surface.vertices.rows(), box.vertices.rows());
  EXPECT_EQ(surface.triangles, box.triangles);
  EXPECT_TRUE(surface.vertices.allFinite());
  const Mesh tets = read_mesh((out / "result.vtu").string());
  EXPECT_EQ(tets.cell_data.at("s").rows(), tets.tets.rows());
  EXPECT_TRUE(fs::exists(out / "fit.log"));
}

TEST(FitCommand, ABrokenCaseExitsWithOneAndNamesTheFile) {
  const fs::path dir = fresh_folder("cli_broken");
  write_mesh((dir / "template.obj").string(), box_surface(5.0));
  const std::string icp = write_text(dir / "icp.csv", "x,y,z\n1,2\n");
  const CliRun run = run_cli({"fit", dir.string(), "-o", (dir / "out").string()});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(icp), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "report.json"));
  // The task's outcome, for a workflow that summarizes its tasks.
  const std::vector<nlohmann::json> lines = log_lines(dir / "out" / "fit.log");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0]["status"], "failed");
  EXPECT_NE(lines[0]["error"].get<std::string>().find(icp), std::string::npos) << lines[0];
}

// A rerun into the folder of a finished fit that then fails must not leave the old report
// saying "finished" beside the failure: a task counts as finished by its report.json.
TEST(FitCommand, ARerunThatFailsLeavesNoReportOfTheRunBefore) {
  const fs::path dir = fresh_folder("cli_rerun");
  write_mesh((dir / "template.obj").string(), box_surface(5.0));
  write_markers(dir);
  const std::string out = (dir / "out").string();
  ASSERT_EQ(run_cli({"fit", dir.string(), "-o", out}).exit_code, 0);
  ASSERT_TRUE(fs::exists(dir / "out" / "report.json"));
  Mesh open = box_surface(5.0);
  open.triangles.conservativeResize(open.triangles.rows() - 1, 3);
  write_mesh((dir / "template.obj").string(), open);

  const CliRun rerun = run_cli({"fit", dir.string(), "-o", out});
  EXPECT_EQ(rerun.exit_code, 1) << rerun.err;
  EXPECT_NE(rerun.err.find((dir / "template.obj").string()), std::string::npos) << rerun.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "report.json"));
  const std::vector<nlohmann::json> lines = log_lines(dir / "out" / "fit.log");
  ASSERT_EQ(lines.size(), 1u) << "the previous run's iterations are gone";
  EXPECT_EQ(lines[0]["status"], "failed");
}

// The fit a cohort workflow runs with one thread per task: deterministic, so a rerun or a run
// on a cluster node gives the same result file.
TEST(FitCommand, OneThreadGivesTheSameResultEachRun) {
  const fs::path dir = fresh_folder("cli_threads");
  write_mesh((dir / "template.obj").string(), box_surface(2.5));
  write_markers(dir);
  for (const char* out : {"first", "second"}) {
    const CliRun run = run_cli({"fit", dir.string(), "-o", (dir / out).string(), "--threads", "1"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
  }
  const std::string first = read_text(dir / "first" / "result.obj");
  EXPECT_FALSE(first.empty());
  EXPECT_EQ(first, read_text(dir / "second" / "result.obj"));
}

nlohmann::json estimate_of(const std::vector<std::string>& args) {
  const CliRun run = run_cli(args);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return nlohmann::json::parse(run.out);
}

TEST(FitEstimate, CountsWhatTheFitWillUseAndGrowsWithTheMesh) {
  const fs::path dir = fresh_folder("estimate");
  write_mesh((dir / "template.obj").string(), box_surface(2.5));
  write_markers(dir);
  const nlohmann::json coarse = estimate_of({"fit", "--estimate", "--json", dir.string()});
  EXPECT_EQ(coarse["icp_markers"], 48);
  EXPECT_EQ(coarse["attachments"], 10);
  EXPECT_EQ(coarse["landmarks"], 0);
  EXPECT_EQ(coarse["marker_rows"], 3 * 10 + 48);
  EXPECT_EQ(coarse["stages"], 3) << "uniform, attachments, attachments + ICP markers";
  EXPECT_EQ(coarse["max_iterations_per_stage"], FitSettings{}.max_iterations_per_stage);
  EXPECT_GT(coarse["peak_memory_mb"].get<double>(), 0.0);
  EXPECT_GT(coarse["seconds_min"].get<double>(), 0.0);
  EXPECT_GT(coarse["seconds_max"].get<double>(), coarse["seconds_min"].get<double>());

  // The tets are those the fit meshes.
  ASSERT_EQ(run_cli({"fit", dir.string(), "-o", (dir / "out").string()}).exit_code, 0);
  const nlohmann::json report = nlohmann::json::parse(read_text(dir / "out" / "report.json"));
  EXPECT_EQ(coarse["tets"], report["mesh"]["tets"]);
  EXPECT_EQ(coarse["vertices"], report["mesh"]["vertices"]);

  const nlohmann::json fine =
      estimate_of({"fit", "--estimate", "--json", "--max-volume", "0.5", dir.string()});
  EXPECT_GT(fine["tets"].get<int>(), 2 * coarse["tets"].get<int>());
  EXPECT_GT(fine["peak_memory_mb"].get<double>(), coarse["peak_memory_mb"].get<double>());
  EXPECT_GT(fine["seconds_max"].get<double>(), coarse["seconds_max"].get<double>());

  const CliRun text = run_cli({"fit", "--estimate", dir.string()});
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find(std::to_string(coarse["tets"].get<int>()) + " tets"), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("peak memory: "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("time on one core: "), std::string::npos) << text.out;
  EXPECT_FALSE(fs::exists(dir / "result.obj")) << "an estimate fits nothing";
}

TEST(FitEstimate, ABrokenCaseNamesTheFile) {
  const fs::path dir = fresh_folder("estimate_broken");
  Mesh open = box_surface(5.0);
  open.triangles.conservativeResize(open.triangles.rows() - 1, 3);
  write_mesh((dir / "template.obj").string(), open);
  write_markers(dir);
  const CliRun run = run_cli({"fit", "--estimate", dir.string()});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find((dir / "template.obj").string()), std::string::npos) << run.err;
}

}  // namespace
}  // namespace pf
