// The project file as the app saves and opens it: a re-read gives back the same project, paths
// stay right when the project folder moves, and every broken file gets a message naming it.
#include "io/file_error.h"
#include "io/markers/marker_io.h"
#include "io/project/project.h"
#include "tests/io_project/project_test_case.h"
#include "tests/support/file_errors.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace pf {
namespace {

namespace fs = std::filesystem;
using test::expect_file_error;
using test::fresh_folder;
using test::read_text;
using test::write_text;

TEST(ProjectFile, ReReadsIdenticallyAndRewritesTheSameText) {
  const fs::path dir = fresh_folder("hand");
  Project project = test::project_in(dir);
  const std::string file = (dir / "hand.plasticfit").string();
  save_project(file, project);
  EXPECT_TRUE(fs::exists(dir / "biceps.landmarks.mrk.json"));
  EXPECT_TRUE(fs::exists(dir / "biceps.icp.mrk.json"));
  EXPECT_TRUE(fs::exists(dir / "biceps.attachments.mrk.json"));
  EXPECT_TRUE(fs::exists(dir / "triceps_longus.icp.mrk.json"));
  EXPECT_FALSE(fs::exists(dir / "triceps_longus.landmarks.mrk.json"));  // none to save

  std::vector<std::string> warnings;
  const Project read = read_project(file, warnings);
  EXPECT_TRUE(warnings.empty());
  test::expect_same_project(project, read);
  EXPECT_EQ(read.organs[0].marker_files.icp, (dir / "biceps.icp.mrk.json").string());
  EXPECT_EQ(project_file_text(file, read), read_text(file));
  // A colour is kept as given; an organ without one has none (the viewer then picks one).
  ASSERT_TRUE(read.organs[0].color);
  EXPECT_EQ(*read.organs[0].color, (std::array<std::uint8_t, 3>{0x12, 0xab, 0xff}));
  EXPECT_FALSE(read.organs[1].color);

  const std::string text = read_text(file);
  EXPECT_NE(text.find("\"version\": 1"), std::string::npos);
  EXPECT_NE(text.find("\"templates/biceps.obj\""), std::string::npos);  // relative
  EXPECT_NE(text.find("\"high_resolution_surface\": \"templates/biceps_skin.obj\""),
            std::string::npos);
  EXPECT_NE(text.find("\"#12abff\""), std::string::npos);
  // The landmark waiting for its scan point is no marker of the fit, but it is not lost.
  EXPECT_NE(text.find("\"unfinished_landmark\""), std::string::npos);
  ASSERT_TRUE(read.organs[1].unfinished_landmark.has_value());
  EXPECT_EQ(read.organs[1].unfinished_landmark->position, Eigen::Vector3d(1.5, -2, 3.125));
  EXPECT_FALSE(read.organs[0].unfinished_landmark.has_value());
}

// The .mrk.json files have no place for an attachment's bone vertex: the project keeps it, so a
// patient bone loaded after reopening still moves the attachments.
TEST(ProjectFile, AttachmentsKeepTheirBoneVertices) {
  const fs::path dir = fresh_folder("bone_vertices");
  Project project = test::project_in(dir);
  const std::string file = (dir / "hand.plasticfit").string();
  save_project(file, project);
  const std::string text = read_text(file);
  EXPECT_NE(text.find("\"attachment_bone_vertices\""), std::string::npos);
  const Project read = read_project(file);
  const std::vector<BoneVertex>& vertices = read.organs[0].attachment_bone_vertices;
  ASSERT_EQ(vertices.size(), 3u);
  EXPECT_EQ(vertices[0].bone, "humerus");
  EXPECT_EQ(vertices[1].vertex, 813);
  EXPECT_FALSE(vertices[2].known());
  EXPECT_TRUE(read.organs[1].attachment_bone_vertices.empty());  // none to keep: none written

  // A project written before bone vertices were kept opens as it did.
  const std::size_t from = text.find("\"attachment_bone_vertices\"");
  const std::size_t to = text.find("\"settings\"", from);
  const std::string old_file =
      write_text(dir / "old.plasticfit", text.substr(0, from) + text.substr(to));
  const Project old = read_project(old_file);
  EXPECT_TRUE(old.organs[0].attachment_bone_vertices.empty());
  EXPECT_EQ(old.organs[0].markers.attachments.size(), 3u);
}

TEST(ProjectFile, BoneVerticesOfAnAttachmentsFileEditedElsewhereAreDroppedWithAWarning) {
  const fs::path dir = fresh_folder("bone_vertices_stale");
  Project project = test::project_in(dir);
  const std::string file = (dir / "hand.plasticfit").string();
  save_project(file, project);
  project.organs[0].markers.attachments.pop_back();
  write_markups_json(project.organs[0].marker_files.attachments,
                     MarkerSet{{}, {}, project.organs[0].markers.attachments});
  std::vector<std::string> warnings;
  const Project read = read_project(file, warnings);
  EXPECT_EQ(read.organs[0].markers.attachments.size(), 2u);
  EXPECT_TRUE(read.organs[0].attachment_bone_vertices.empty());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("names bone vertices for 3 attachments"), std::string::npos);
  EXPECT_NE(warnings[0].find("biceps.attachments.mrk.json holds 2"), std::string::npos);
}

TEST(ProjectFile, PathsFollowTheProjectFolderWhenItMoves) {
  const fs::path root = fresh_folder("moves");
  const fs::path before = root / "before";
  Project project = test::project_in(before);
  save_project((before / "hand.plasticfit").string(), project);
  const fs::path after = root / "elsewhere" / "after";
  fs::create_directories(after.parent_path());
  fs::rename(before, after);

  const Project moved = read_project((after / "hand.plasticfit").string());
  EXPECT_EQ(moved.scan.path, (after / "scan" / "t1.nii").string());
  EXPECT_EQ(moved.organs[1].template_path, (after / "templates" / "triceps.vtu").string());
  EXPECT_EQ(moved.bones[0].patient_mesh, (after / "bones" / "humerus_patient.obj").string());
  EXPECT_EQ(moved.organs[0].markers.landmarks.size(), 2u);
  EXPECT_EQ(moved.organs[0].markers.landmarks[1].target, Eigen::Vector3d(10.1, 10.2, 10.3));
}

TEST(ProjectFile, FilesFarAwayAreWrittenAbsoluteAndFilesBesideItRelative) {
  const fs::path dir = fresh_folder("far");
  Project project = test::project_in(dir);
  project.bones[1].mesh = "/dev/null";  // shares only the root with the project
  const std::string file = (dir / "hand.plasticfit").string();
  const std::string text = project_file_text(file, project);
  EXPECT_NE(text.find("\"mesh\": \"/dev/null\""), std::string::npos);
  EXPECT_NE(text.find("\"path\": \"scan/t1.nii\""), std::string::npos);
  save_project(file, project);
  EXPECT_EQ(read_project(file).bones[1].mesh, "/dev/null");
}

TEST(ProjectFile, AMissingResultIsDroppedWithAWarning) {
  const fs::path dir = fresh_folder("result");
  Project project = test::project_in(dir);
  const std::string file = (dir / "hand.plasticfit").string();
  save_project(file, project);
  fs::remove_all(dir / "results");
  std::vector<std::string> warnings;
  const Project read = read_project(file, warnings);
  EXPECT_TRUE(read.organs[0].result.surface.empty());
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_NE(warnings[0].find("result.obj"), std::string::npos);
}

TEST(ProjectFile, SaveNamesMarkerFilesOfOrgansWhoseNamesClash) {
  const fs::path dir = fresh_folder("clash");
  Project project = test::project_in(dir);
  project.organs[0].name = "a b";
  project.organs[1].name = "a_b";
  project.organs[0].markers.icp = {{"x", {1, 1, 1}, false}};
  const std::string file = (dir / "p.plasticfit").string();
  save_project(file, project);
  EXPECT_NE(project.organs[0].marker_files.icp, project.organs[1].marker_files.icp);
  const Project read = read_project(file);
  EXPECT_EQ(read.organs[0].markers.icp[0].label, "x");
  EXPECT_EQ(read.organs[1].markers.icp[0].label, "only");
}

TEST(ProjectFile, OrganByNameListsTheOrgansWhenThereIsNone) {
  const Project project = test::project_in(fresh_folder("names"));
  EXPECT_EQ(project.organ("triceps longus").markers.icp.size(), 1u);
  try {
    project.organ("deltoid");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'biceps', 'triceps longus'"), std::string::npos);
  }
}

// A valid project file of `dir` whose text then gets `from` replaced by `to`.
std::string broken_project(const fs::path& dir, const std::string& from, const std::string& to) {
  Project project = test::project_in(dir);
  const std::string file = (dir / "hand.plasticfit").string();
  save_project(file, project);
  std::string text = read_text(file);
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return write_text(file, text);
}

TEST(ProjectFile, BrokenFilesGetAnErrorNamingTheFile) {
  const fs::path dir = fresh_folder("broken");
  const auto expect = [&](const std::string& from, const std::string& to,
                          std::initializer_list<std::string> fragments) {
    const std::string file = broken_project(dir, from, to);
    expect_file_error([&] { read_project(file); }, file, fragments);
  };
  expect("{", "[", {"not valid JSON"});
  expect("\"plasticfit-project\"", "\"slicer-scene\"", {"not a PlasticFit project"});
  expect("\"version\": 1", "\"version\": 2", {"version 2", "newer PlasticFit"});
  expect("\"version\": 1", "\"version\": \"1\"", {"'version' must be a whole number"});
  expect("\"organs\"", "\"organ\"", {"unknown key 'organ'", "allowed: format, version"});
  expect("\"name\": \"biceps\",", "", {"missing key 'organs[0].name'"});
  expect("\"name\": \"biceps\"", "\"name\": 3", {"'organs[0].name' must be a non-empty string"});
  expect("\"fixed\": true", "\"fixed\": 1", {"'bones[0].fixed' must be true or false"});
  expect("\"#12abff\"", "\"red\"", {"'organs[0].color' must be \"#rrggbb\""});
  expect("\"max_iterations_per_stage\": 7", "\"max_iterations_per_stage\": 7.5",
         {"max_iterations_per_stage", "whole number"});
  expect("\"name\": \"triceps longus\"", "\"name\": \"biceps\"", {"two organs are called"});
  expect("\"label\": \"half\"", "\"label\": 3",
         {"'organs[1].unfinished_landmark.label' must be a string"});
  expect("3.125", "\"x\"", {"'organs[1].unfinished_landmark.template' must be [x, y, z]"});
  expect("812", "\"812\"",
         {"'organs[0].attachment_bone_vertices[0].vertices' must be a vertex number"});
  expect("\"bone\": \"humerus\"", "\"bone\": \"humerus\", \"vertex\": 1",
         {"unknown key 'vertex' in organs[0].attachment_bone_vertices[0]"});
  const std::string not_a_list = write_text(
      dir / "list.plasticfit", R"({"format": "plasticfit-project", "version": 1, "organs": {}})");
  expect_file_error([&] { read_project(not_a_list); }, not_a_list, "'organs' must be a list");
  expect_file_error([&] { read_project((dir / "none.plasticfit").string()); },
                    (dir / "none.plasticfit").string(), "");
}

TEST(ProjectFile, MissingFilesAreListedInOneMessage) {
  const fs::path dir = fresh_folder("missing");
  Project project = test::project_in(dir);
  const std::string file = (dir / "hand.plasticfit").string();
  save_project(file, project);
  fs::remove(dir / "templates" / "triceps.vtu");
  fs::remove(dir / "templates" / "biceps_skin.obj");
  fs::remove(dir / "biceps.icp.mrk.json");
  fs::remove(dir / "bones" / "humerus_patient.obj");
  expect_file_error([&] { read_project(file); }, file,
                    {"missing", "templates/triceps.vtu (the template of organ 'triceps longus')",
                     "biceps_skin.obj (the high-resolution surface of organ 'biceps')",
                     "biceps.icp.mrk.json (the ICP markers of organ 'biceps')",
                     "humerus_patient.obj (the patient mesh of bone 'humerus')"});
}

TEST(ProjectFile, ABrokenMarkerFileIsNamed) {
  const fs::path dir = fresh_folder("markers");
  Project project = test::project_in(dir);
  const std::string file = (dir / "hand.plasticfit").string();
  save_project(file, project);
  const std::string icp = project.organs[0].marker_files.icp;
  write_text(icp, "{ not json");
  expect_file_error([&] { read_project(file); }, icp, "");
  // A landmarks file that holds ICP markers would lose them on the next save.
  fs::copy_file(project.organs[1].marker_files.icp, project.organs[0].marker_files.landmarks,
                fs::copy_options::overwrite_existing);
  write_text(icp, read_text(project.organs[1].marker_files.icp));
  expect_file_error([&] { read_project(file); }, project.organs[0].marker_files.landmarks,
                    {"holds 1 ICP markers", "landmarks file"});
}

TEST(ProjectFile, SavingOverADeviceIsRefused) {
  Project project = test::project_in(fresh_folder("device"));
  expect_file_error([&] { save_project("/dev/full", project); }, "/dev/full", "");
}

}  // namespace
}  // namespace pf
