// plasticfit-cli separate, run as a user would on spindle muscles written by the test: the
// outputs re-read with the inputs' vertex order and faces and no overlap left; bad inputs give
// one clear line naming the file.
#include "core/geometry/tet_quality.h"
#include "io/mesh/mesh_io.h"
#include "separation_cases.h"
#include "tests/support/cli_run.h"
#include "tests/support/obj_text.h"
#include "tests/support/test_files.h"
#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace pf {
namespace {

namespace fs = std::filesystem;
using test::run_cli;
using test::test_folder;

constexpr int kLengthCells = 24;
constexpr int kCrossCells = 6;

// The spindle's boundary alone, with its vertices renumbered in order of first use (a template
// surface has no interior points).
Mesh surface_of(const Mesh& tet_mesh) {
  std::vector<int> index(tet_mesh.vertices.rows(), -1);
  std::vector<int> order;
  Mesh surface;
  surface.triangles = tet_mesh.triangles;
  for (Eigen::Index t = 0; t < surface.triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) {
      int& i = index[surface.triangles(t, k)];
      if (i < 0) i = static_cast<int>(order.size()), order.push_back(surface.triangles(t, k));
      surface.triangles(t, k) = i;
    }
  surface.vertices.resize(static_cast<Eigen::Index>(order.size()), 3);
  for (std::size_t v = 0; v < order.size(); ++v)
    surface.vertices.row(v) = tet_mesh.vertices.row(order[v]);
  return surface;
}

nlohmann::json read_report(const fs::path& dir) {
  return nlohmann::json::parse(test::read_text(dir / "report.json"));
}

TEST(SeparateCommand, WritesSeparatedMusclesInTheirInputsOrder) {
  const Mesh a = test::spindle_at({0, 0, 0}, kLengthCells, kCrossCells);
  const Mesh b_tets =
      test::spindle_at({0, test::overlapping_axis_distance(2.0), 0}, kLengthCells, kCrossCells);
  const std::string a_path = (test_folder() / "flexor.vtu").string();
  write_mesh(a_path, a);
  const Mesh b = surface_of(b_tets);
  const std::string b_path = test::write_obj_text(test_folder() / "lumbrical.obj", b).string();
  const fs::path out = test::absent_path("out");

  const test::CliRun run = run_cli({"separate", a_path, b_path, "-o", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("flexor / lumbrical"), std::string::npos) << run.out;

  const Mesh a_obj = read_mesh((out / "flexor.obj").string());
  const Mesh a_vtu = read_mesh((out / "flexor.vtu").string());
  const Mesh b_obj = read_mesh((out / "lumbrical.obj").string());
  const Mesh b_vtu = read_mesh((out / "lumbrical.vtu").string());
  EXPECT_TRUE(a_obj.triangles == a.triangles);
  EXPECT_TRUE(a_vtu.tets == a.tets);
  ASSERT_EQ(b_obj.vertices.rows(), b.vertices.rows());
  EXPECT_TRUE(b_obj.triangles == b.triangles);
  // TetGen's tets of the spindle's surface are slivers: the lumbrical's tets are those of a
  // remeshed surface, which carry the surface it was given.
  EXPECT_NE(run.out.find(b_path + ": remeshed the surface"), std::string::npos) << run.out;
  EXPECT_GE(tet_quality(b_vtu.vertices, b_vtu.tets).min_dihedral_degrees, 5.0);
  // Surface vertices away from the contact keep their input positions.
  const Eigen::VectorXd moved = (b_obj.vertices - b.vertices).rowwise().norm();
  EXPECT_GT(moved.maxCoeff(), 0.5);
  EXPECT_GT((moved.array() == 0.0).count(), b.vertices.rows() / 3);

  Mesh a_after = a;
  a_after.vertices = a_vtu.vertices;
  EXPECT_EQ(test::surface_points_inside(a_after, b_obj), 0);
  EXPECT_EQ(test::surface_points_inside(b_obj, a_after), 0);

  const nlohmann::json report = read_report(out);
  EXPECT_TRUE(report["separated"].get<bool>());
  ASSERT_EQ(report["pairs"].size(), 1u);
  const nlohmann::json& pair = report["pairs"][0];
  EXPECT_EQ(pair["first"], "flexor");
  EXPECT_EQ(pair["second"], "lumbrical");
  EXPECT_GT(pair["before"]["first_triangles_inside"].get<int>(), 0);
  EXPECT_NEAR(pair["before"]["max_depth_mm"].get<double>(), 2.0, 0.1);
  EXPECT_EQ(pair["after"]["first_triangles_inside"].get<int>(), 0);
  EXPECT_EQ(pair["after"]["second_triangles_inside"].get<int>(), 0);
  EXPECT_GT(pair["tets_moved"].get<long>(), 0);
  EXPECT_GT(pair["min_dihedral_degrees_after"].get<double>(), 0.0);
  for (const nlohmann::json& m : report["muscles"]) EXPECT_EQ(m["inverted_tets_after"], 0);
}

TEST(SeparateCommand, CopiesMusclesThatDoNotOverlapThrough) {
  const Mesh a = test::spindle_at({0, 0, 0}, kLengthCells, kCrossCells);
  const Mesh b = test::spindle_at({0, 0, 40.0}, kLengthCells, kCrossCells);
  const std::string a_path = (test_folder() / "a.vtu").string();
  const std::string b_path = (test_folder() / "b.vtu").string();
  write_mesh(a_path, a);
  write_mesh(b_path, b);
  const fs::path out = test::absent_path("out");
  const test::CliRun run = run_cli({"separate", a_path, b_path, "-o", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(read_mesh((out / "a.vtu").string()).vertices == a.vertices);
  EXPECT_TRUE(read_mesh((out / "b.vtu").string()).vertices == b.vertices);
  const nlohmann::json report = read_report(out);
  EXPECT_TRUE(report["separated"].get<bool>());
  EXPECT_EQ(report["pairs"][0]["before"]["first_triangles_inside"], 0);
  EXPECT_EQ(report["pairs"][0]["tets_moved"], 0);
}

TEST(SeparateCommand, NamesTheFileThatCannotBeUsed) {
  const Mesh a = test::spindle_at({0, 0, 0}, kLengthCells, kCrossCells);
  const std::string a_path = (test_folder() / "a.vtu").string();
  write_mesh(a_path, a);
  Mesh open = test::icosphere(2, 10.0);
  open.triangles.conservativeResize(open.triangles.rows() - 1, 3);
  const std::string open_path = test::write_obj_text(test_folder() / "open.obj", open).string();
  const std::string missing = (test_folder() / "missing.vtu").string();

  const test::CliRun open_muscle =
      run_cli({"separate", a_path, open_path, "-o", (test_folder() / "o1").string()});
  EXPECT_EQ(open_muscle.exit_code, 1);
  EXPECT_NE(open_muscle.err.find(open_path), std::string::npos) << open_muscle.err;
  EXPECT_NE(open_muscle.err.find("hole"), std::string::npos) << open_muscle.err;

  const test::CliRun open_bone = run_cli(
      {"separate", a_path, a_path, "--fixed", open_path, "-o", (test_folder() / "o2").string()});
  EXPECT_EQ(open_bone.exit_code, 1);
  EXPECT_NE(open_bone.err.find("two muscles are named a"), std::string::npos) << open_bone.err;

  const std::string b_path = (test_folder() / "b.vtu").string();
  write_mesh(b_path, a);
  const test::CliRun bone = run_cli(
      {"separate", a_path, b_path, "--fixed", open_path, "-o", (test_folder() / "o3").string()});
  EXPECT_EQ(bone.exit_code, 1);
  EXPECT_NE(bone.err.find(open_path + ": a fixed bone must be a closed surface"), std::string::npos)
      << bone.err;

  const test::CliRun absent =
      run_cli({"separate", a_path, missing, "-o", (test_folder() / "o4").string()});
  EXPECT_EQ(absent.exit_code, 1);
  EXPECT_NE(absent.err.find(missing), std::string::npos) << absent.err;
}

// Fit results are all called result.vtu, each in its organ's folder: --name names them.
TEST(SeparateCommand, NamesMusclesAsToldAndTakesOneMuscleWithABone) {
  const Mesh a = test::spindle_at({0, 0, 0}, kLengthCells, kCrossCells);
  const Mesh b = test::spindle_at({0, 0, 40.0}, kLengthCells, kCrossCells);
  const std::string a_path = (test_folder() / "flexor" / "result.vtu").string();
  const std::string b_path = (test_folder() / "lumbrical" / "result.vtu").string();
  fs::create_directories(test_folder() / "flexor");
  fs::create_directories(test_folder() / "lumbrical");
  write_mesh(a_path, a);
  write_mesh(b_path, b);
  const fs::path out = test::absent_path("out");

  const test::CliRun same = run_cli({"separate", a_path, b_path, "-o", out.string()});
  EXPECT_EQ(same.exit_code, 1);
  EXPECT_NE(same.err.find("two muscles are named result"), std::string::npos) << same.err;

  const test::CliRun named = run_cli({"separate", a_path, b_path, "--name", "flexor", "--name",
                                      "lumbrical brevis", "-o", out.string()});
  ASSERT_EQ(named.exit_code, 0) << named.err;
  EXPECT_TRUE(read_mesh((out / "flexor.vtu").string()).vertices == a.vertices);
  EXPECT_TRUE(read_mesh((out / "lumbrical_brevis.vtu").string()).vertices == b.vertices);
  EXPECT_EQ(read_report(out)["muscles"][1]["name"], "lumbrical_brevis");

  const test::CliRun counted =
      run_cli({"separate", a_path, b_path, "--name", "flexor", "-o", out.string()});
  EXPECT_EQ(counted.exit_code, 1);
  EXPECT_NE(counted.err.find("1 --name for 2 muscles"), std::string::npos) << counted.err;

  const test::CliRun alone = run_cli({"separate", a_path, "-o", out.string()});
  EXPECT_EQ(alone.exit_code, 1);
  EXPECT_NE(alone.err.find("one muscle has nothing to be separated from"), std::string::npos)
      << alone.err;

  // A bone clear of the muscle: checked, nothing moves.
  Mesh bone = test::icosphere(2, 3.0);
  bone.vertices.col(1).array() += 30.0;
  const std::string bone_path = test::write_obj_text(test_folder() / "bone.obj", bone).string();
  const fs::path with_bone = test::absent_path("with_bone");
  const test::CliRun one = run_cli(
      {"separate", a_path, "--name", "flexor", "--fixed", bone_path, "-o", with_bone.string()});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_TRUE(read_mesh((with_bone / "flexor.vtu").string()).vertices == a.vertices);
  const nlohmann::json report = read_report(with_bone);
  EXPECT_TRUE(report["separated"].get<bool>());
  ASSERT_EQ(report["pairs"].size(), 1u);
  EXPECT_TRUE(report["pairs"][0]["against_bone"].get<bool>());
}

}  // namespace
}  // namespace pf
