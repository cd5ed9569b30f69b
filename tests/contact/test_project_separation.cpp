// The separation step on a project (app/fit_job/muscle_separation.h, what the app runs): the
// organs with fit results in project order and the fixed bones, new result files beside the old
// ones that never replace a file, and a clear error when there is nothing to separate.
#include "app/fit_job/muscle_separation.h"
#include "io/mesh/mesh_io.h"
#include "separation_cases.h"
#include "tests/support/test_files.h"
#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>

namespace pf {
namespace {

namespace fs = std::filesystem;

constexpr int kLengthCells = 16;
constexpr int kCrossCells = 4;

// An organ whose fit result is `mesh`, written as <dir>/<name>/result.vtu.
Organ fitted_organ(const fs::path& dir, const std::string& name, const Mesh& mesh) {
  Organ organ;
  organ.name = name;
  organ.template_path = (dir / "template.obj").string();
  fs::create_directories(dir / name);
  organ.result.tet_mesh = (dir / name / "result.vtu").string();
  organ.result.surface = (dir / name / "result.obj").string();
  organ.result.report = (dir / name / "report.json").string();
  write_mesh(organ.result.tet_mesh, mesh);
  return organ;
}

TEST(ProjectSeparation, SeparatesTheFittedOrgansInProjectOrderAgainstFixedBones) {
  const fs::path dir = test::fresh_folder("project");
  Project project;
  project.organs.push_back(
      fitted_organ(dir, "flexor", test::spindle_at({0, 0, 0}, kLengthCells, kCrossCells)));
  Organ unfitted;
  unfitted.name = "extensor";
  project.organs.push_back(unfitted);
  project.organs.push_back(fitted_organ(
      dir, "lumbrical",
      test::spindle_at({0, test::overlapping_axis_distance(2.5), 0}, kLengthCells, kCrossCells)));
  // A bone that may move is no obstacle; a fixed one far away costs nothing.
  Mesh ball = test::icosphere(2, 5.0);
  ball.vertices.rowwise() += Eigen::RowVector3d(60, -40, 0);
  write_mesh((dir / "ball.obj").string(), ball);
  project.bones.push_back({"ulna", (dir / "ball.obj").string(), "", true});
  project.bones.push_back({"loose", (dir / "ball.obj").string(), "", false});
  ASSERT_TRUE(can_separate(project));

  std::ostringstream notes;
  const ProjectSeparation separation =
      separate_project_organs(project, SeparationSettings{}, notes);
  ASSERT_EQ(separation.input.muscles.size(), 2u);
  EXPECT_EQ(separation.input.muscles[0].name, "flexor");
  EXPECT_EQ(separation.input.muscles[1].name, "lumbrical");
  ASSERT_EQ(separation.input.bones.size(), 1u);
  EXPECT_EQ(separation.input.bones[0].name, "ulna");
  EXPECT_NE(notes.str().find("extensor: no fit result"), std::string::npos) << notes.str();
  EXPECT_NE(notes.str().find("loose: not a fixed bone"), std::string::npos) << notes.str();
  EXPECT_TRUE(separation.result.separated());
  const PairSeparation& pair = separation.result.pairs[0];
  EXPECT_GT(pair.before.first_triangles + pair.before.second_triangles, 0);
  EXPECT_FALSE(pair.after.any());

  Mesh a = separation.input.muscles[0].mesh, b = separation.input.muscles[1].mesh;
  a.vertices = separation.result.muscles[0].vertices;
  b.vertices = separation.result.muscles[1].vertices;
  EXPECT_EQ(test::surface_points_inside(a, b), 0);
  EXPECT_EQ(test::surface_points_inside(b, a), 0);
  const std::vector<std::string> lines =
      separation_summary_lines(separation.input, separation.result);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].rfind("flexor / lumbrical: ", 0), 0u) << lines[0];
}

TEST(ProjectSeparation, NewResultFilesNeverReplaceAFile) {
  const fs::path dir = test::fresh_folder("project");
  Project project;
  project.organs.push_back(fitted_organ(dir, "flexor", test::spindle_at({0, 0, 0}, 4, 2)));
  project.organs.push_back(fitted_organ(dir, "lumbrical", test::spindle_at({0, 40, 0}, 4, 2)));
  std::ostringstream notes;
  const SeparationInput input = project_separation_input(project, notes);
  test::write_text(dir / "lumbrical" / "result.separated.vtu", "a file from before\n");

  const std::vector<OrganResult> files = separated_result_files(project, input);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].surface, (dir / "flexor" / "result.separated.obj").string());
  EXPECT_EQ(files[0].tet_mesh, (dir / "flexor" / "result.separated.vtu").string());
  EXPECT_EQ(files[0].report, project.organs[0].result.report);
  EXPECT_EQ(files[1].surface, (dir / "lumbrical" / "result.separated-2.obj").string());
  EXPECT_EQ(separation_report_file(files), (dir / "flexor" / "separation_report.json").string());

  // A separated result separated again numbers on instead of growing its name.
  project.organs[0].result = files[0];
  write_separated_muscle(input.muscles[0], input.muscles[0].mesh.vertices,
                         {files[0].surface, files[0].tet_mesh});
  EXPECT_EQ(separated_result_files(project, input)[0].surface,
            (dir / "flexor" / "result.separated-2.obj").string());
  const Mesh written = read_mesh(files[0].surface);
  EXPECT_TRUE(written.triangles == input.muscles[0].mesh.triangles);
}

TEST(ProjectSeparation, NothingToSeparateSaysWhat) {
  const fs::path dir = test::fresh_folder("project");
  Project project;
  project.organs.push_back(fitted_organ(dir, "flexor", test::spindle_at({0, 0, 0}, 4, 2)));
  EXPECT_FALSE(can_separate(project));
  std::ostringstream notes;
  try {
    separate_project_organs(project, SeparationSettings{}, notes);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("nothing to separate: 1 organ(s) with a fit result"),
              std::string::npos)
        << e.what();
  }
}

TEST(ProjectSeparation, ABrokenResultIsNamed) {
  const fs::path dir = test::fresh_folder("project");
  Project project;
  project.organs.push_back(fitted_organ(dir, "flexor", test::spindle_at({0, 0, 0}, 4, 2)));
  project.organs.push_back(fitted_organ(dir, "lumbrical", test::spindle_at({0, 40, 0}, 4, 2)));
  test::write_text(project.organs[1].result.tet_mesh, "not a mesh\n");
  std::ostringstream notes;
  try {
    separate_project_organs(project, SeparationSettings{}, notes);
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(project.organs[1].result.tet_mesh), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pf
