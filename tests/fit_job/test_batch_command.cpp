// `plasticfit-cli batch PROJECT -j N` and `fit PROJECT --organ NAME` run as a user runs them, on
// a project of tiny organs with known answers: boxes whose ends are attached to a copy stretched
// along x, with ICP markers sampled on that copy (a uniform Fp reaches it without stress).
#include "core/types/mesh.h"
#include "io/mesh/mesh_io.h"
#include "io/project/project.h"
#include "tests/support/cli_run.h"
#include "tests/support/stretched_box.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <string>

namespace pf {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using test::fresh_folder;
using test::read_text;
using test::run_cli;
using test::StretchedBox;

const StretchedBox kLong{0, 20, 1.25};
const StretchedBox kShort{40, 12, 0.9};

Organ box_organ(const std::string& name, const StretchedBox& box, const fs::path& dir,
                double spacing = 3.0) {
  Organ organ;
  organ.name = name;
  organ.template_path = (dir / (organ_file_stem(name) + ".obj")).string();
  write_mesh(organ.template_path, box.surface(spacing));
  organ.markers = box.markers();
  organ.settings.max_iterations_per_stage = 20;
  return organ;
}

nlohmann::json batch_report(const fs::path& results) {
  return nlohmann::json::parse(read_text(results / "batch_report.json"));
}

TEST(BatchCommand, FitsEveryOrganInParallelAndReportsTheOneThatFails) {
  const fs::path dir = fresh_folder("batch");
  Project project;
  project.organs = {box_organ("long box", kLong, dir), box_organ("short box", kShort, dir),
                    box_organ("open box", kLong, dir)};
  Mesh open = kLong.surface(3.0);
  open.triangles.conservativeResize(open.triangles.rows() - 2, 3);  // a hole: cannot be meshed
  write_mesh(project.organs[2].template_path, open);
  const std::string file = (dir / "arm.plasticfit").string();
  save_project(file, project);
  const fs::path out = dir / "out";

  const CliRun run = run_cli({"batch", file, "-j", "2", "-o", out.string()});
  EXPECT_EQ(run.exit_code, 1) << "an organ failed\n" << run.out << run.err;
  EXPECT_NE(run.err.find("long box: fit: "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("short box: fit: "), std::string::npos) << run.err;

  const nlohmann::json report = batch_report(out);
  ASSERT_EQ(report["organs"].size(), 3u) << report.dump(2);
  EXPECT_EQ(report["jobs"], 2);
  const nlohmann::json& failed = report["organs"][2];
  EXPECT_EQ(failed["name"], "open box");
  EXPECT_EQ(failed["status"], "failed");
  EXPECT_NE(failed["error"].get<std::string>().find(project.organs[2].template_path),
            std::string::npos)
      << failed.dump();
  for (int i : {0, 1}) {
    const nlohmann::json& organ = report["organs"][i];
    EXPECT_EQ(organ["status"], "finished") << organ.dump();
    EXPECT_GE(organ["iterations"].get<int>(), 1);
    EXPECT_LT(organ["icp_max_mm"].get<double>(), 0.1) << organ.dump();
    EXPECT_GT(organ["seconds"].get<double>(), 0.0);
    const StretchedBox& box = i == 0 ? kLong : kShort;
    const Mesh result = read_mesh((fs::path(organ["output"]) / "result.obj").string());
    EXPECT_LT(box.mean_error(result, read_mesh(project.organs[i].template_path)), 0.5);
    EXPECT_EQ(nlohmann::json::parse(read_text(organ["report"].get<std::string>()))["status"],
              "finished");
  }
  EXPECT_EQ(report["organs"][0]["output"], (out / "long_box").string());
  EXPECT_NE(run.out.find("short box"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("failed"), std::string::npos) << run.out;
}

TEST(BatchCommand, FitsOneOrganOfAProjectIntoItsResultsFolder) {
  const fs::path dir = fresh_folder("project_fit");
  Project project;
  project.organs = {box_organ("long box", kLong, dir), box_organ("short box", kShort, dir)};
  // The organ's own surface as its high-resolution surface: carried exactly like the result.
  project.organs[1].high_resolution_surface = project.organs[1].template_path;
  const std::string file = (dir / "arm.plasticfit").string();
  save_project(file, project);

  const CliRun run = run_cli({"fit", file, "--organ", "short box"});
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const Mesh result = read_mesh((dir / "results" / "short_box" / "result.obj").string());
  EXPECT_LT(kShort.mean_error(result, read_mesh(project.organs[1].template_path)), 0.5);
  const Mesh carried = read_mesh((dir / "results" / "short_box" / "result_highres.obj").string());
  ASSERT_EQ(carried.vertices.rows(), result.vertices.rows());
  EXPECT_LT((carried.vertices - result.vertices).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_FALSE(fs::exists(dir / "results" / "long_box"));

  const CliRun unknown = run_cli({"fit", file, "--organ", "deltoid"});
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.err.find(file + ": no organ 'deltoid' in the project (organs: 'long box', "
                                    "'short box')"),
            std::string::npos)
      << unknown.err;
  const CliRun unnamed = run_cli({"fit", file});
  EXPECT_EQ(unnamed.exit_code, 1);
  EXPECT_NE(unnamed.err.find("--organ NAME (long box, short box)"), std::string::npos)
      << unnamed.err;
  const CliRun batch_unknown = run_cli({"batch", file, "--organ", "deltoid"});
  EXPECT_EQ(batch_unknown.exit_code, 1);
  EXPECT_NE(batch_unknown.err.find("no organ 'deltoid'"), std::string::npos) << batch_unknown.err;
}

TEST(BatchCommand, CtrlCStopsAllFitsAndWritesWhatFinished) {
  const fs::path dir = fresh_folder("batch_cancel");
  Project project;
  // Fine meshes: iterations long enough that the fit is still running at the signal.
  project.organs = {box_organ("first", kLong, dir, 1.25), box_organ("second", kShort, dir, 1.25),
                    box_organ("third", kLong, dir, 1.25)};
  const std::string file = (dir / "arm.plasticfit").string();
  save_project(file, project);
  const CliRun run = test::run_cli_interrupted_at({"batch", file, "-j", "1"}, " iteration 1:");
  EXPECT_EQ(run.exit_code, 2) << run.err;

  const nlohmann::json report = batch_report(dir / "results");
  ASSERT_EQ(report["organs"].size(), 3u);
  EXPECT_EQ(report["organs"][0]["status"], "cancelled") << report.dump(2);
  EXPECT_TRUE(fs::exists(dir / "results" / "first" / "result.obj"));
  EXPECT_EQ(report["organs"][1]["status"], "not run");
  EXPECT_EQ(report["organs"][2]["status"], "not run");
  EXPECT_FALSE(fs::exists(dir / "results" / "second" / "result.obj"));
  EXPECT_NE(run.out.find("not run"), std::string::npos) << run.out;
}

// `organs`: what a cohort workflow expands a project into, one task per organ.
TEST(OrgansCommand, ListsTheOrgansTheirFoldersInputsAndTheFixedBones) {
  const fs::path dir = fresh_folder("organs");
  Project project;
  project.organs = {box_organ("long box", kLong, dir), box_organ("short box", kShort, dir)};
  project.organs[1].high_resolution_surface = project.organs[1].template_path;
  Bone humerus{"humerus", (dir / "humerus.obj").string(), (dir / "humerus_patient.obj").string()};
  Bone radius{"radius", (dir / "radius.obj").string(), "", false};
  for (const std::string& file : {humerus.mesh, humerus.patient_mesh, radius.mesh})
    write_mesh(file, kShort.surface(5.0));
  project.bones = {humerus, radius};
  const std::string file = (dir / "arm.plasticfit").string();
  save_project(file, project);

  const CliRun names = run_cli({"organs", file});
  ASSERT_EQ(names.exit_code, 0) << names.err;
  EXPECT_EQ(names.out, "long box\nshort box\n");

  const CliRun json = run_cli({"organs", "--json", file});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json listing = nlohmann::json::parse(json.out);
  EXPECT_EQ(listing["project"], file);
  ASSERT_EQ(listing["organs"].size(), 2u);
  const Project saved = read_project(file);
  for (int i : {0, 1}) {
    const nlohmann::json& organ = listing["organs"][i];
    EXPECT_EQ(organ["name"], saved.organs[i].name);
    EXPECT_EQ(organ["folder"], i == 0 ? "long_box" : "short_box");
    const std::vector<std::string> inputs = organ["inputs"];
    EXPECT_EQ(inputs.front(), file);
    for (const std::string& input :
         {saved.organs[i].template_path, saved.organs[i].marker_files.icp,
          saved.organs[i].marker_files.attachments}) {
      EXPECT_NE(std::find(inputs.begin(), inputs.end(), input), inputs.end()) << input;
    }
  }
  ASSERT_EQ(listing["fixed_bones"].size(), 1u) << "the radius may move";
  EXPECT_EQ(listing["fixed_bones"][0]["name"], "humerus");
  EXPECT_EQ(listing["fixed_bones"][0]["mesh"], humerus.patient_mesh);

  const std::string broken = test::write_text(dir / "broken.plasticfit", "{\"format\": 1}");
  const CliRun bad = run_cli({"organs", broken});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find(broken), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace pf
