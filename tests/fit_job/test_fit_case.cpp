// Fit cases as users hand them over: a folder of fixed file names, or a JSON file naming files
// (Slicer markups included) and settings; broken cases give errors naming the file at fault.
#include "io/file_error.h"
#include "io/fit_case/fit_case.h"
#include "io/markers/marker_io.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>

#include <functional>

namespace pf {
namespace {

namespace fs = std::filesystem;
using test::fresh_folder;
using test::write_text;

constexpr const char* kLandmarks =
    "template_x,template_y,template_z,target_x,target_y,target_z,label\n"
    "1,2,3,1.5,2.5,3.5,apex\n"
    "4,5,6,4.25,5,6,base\n";
constexpr const char* kIcp = "x,y,z,label\n0.5,0,0,p1\n0,0.75,0,p2\n0,0,1,p3\n";
constexpr const char* kAttachments =
    "template_x,template_y,template_z,target_x,target_y,target_z\n"
    "0,0,0,-1,0,0\n";

// The message of the FileError `read` throws (empty when it throws none).
std::string file_error(const std::function<void()>& read) {
  try {
    read();
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

void expect_error_naming(const std::string& message, const std::string& file,
                         const std::string& problem) {
  EXPECT_NE(message.find(file), std::string::npos) << message;
  EXPECT_NE(message.find(problem), std::string::npos) << message;
}

TEST(FitCaseFolder, ReadsTemplateMarkersAndSettings) {
  const fs::path dir = fresh_folder("folder_full");
  write_text(dir / "template.obj", "not read by the case loader");
  write_text(dir / "landmarks.csv", kLandmarks);
  write_text(dir / "icp.csv", kIcp);
  write_text(dir / "attachments.csv", kAttachments);
  write_text(dir / "plasticfit.json",
             R"({"max_iterations_per_stage": 7, "keep_landmarks_in_icp_stage": false,
                 "landmark_stage": false,
                 "alpha": 500, "icp_max_error_stop": 0.25, "stall_iterations": 6,
                 "stall_relative_decrease": 0.01})");
  const FitCase c = read_fit_case(dir.string());
  EXPECT_EQ(c.path, dir.string());
  EXPECT_EQ(fs::path(c.template_path), dir / "template.obj");
  ASSERT_EQ(c.markers.landmarks.size(), 2u);
  EXPECT_EQ(c.markers.landmarks[1].label, "base");
  EXPECT_EQ(c.markers.landmarks[1].target, Eigen::Vector3d(4.25, 5, 6));
  ASSERT_EQ(c.markers.icp.size(), 3u);
  EXPECT_EQ(c.markers.icp[1].position, Eigen::Vector3d(0, 0.75, 0));
  ASSERT_EQ(c.markers.attachments.size(), 1u);
  EXPECT_EQ(c.markers.attachments[0].target, Eigen::Vector3d(-1, 0, 0));
  EXPECT_EQ(c.settings.max_iterations_per_stage, 7);
  EXPECT_FALSE(c.settings.keep_landmarks_in_icp_stage);
  EXPECT_FALSE(c.settings.landmark_stage);
  EXPECT_EQ(c.settings.alpha, 500.0);
  EXPECT_EQ(c.settings.icp_max_error_stop, 0.25);
  EXPECT_EQ(c.settings.stall_iterations, 6);
  EXPECT_EQ(c.settings.stall_relative_decrease, 0.01);
  EXPECT_EQ(c.settings.eta_stop, FitSettings{}.eta_stop);  // unnamed settings keep defaults
  EXPECT_TRUE(c.high_resolution_surface.empty());
  EXPECT_TRUE(c.resume_from.empty());
}

TEST(FitCaseFolder, AnyTemplateFormatAndOnlySomeMarkerFiles) {
  const fs::path dir = fresh_folder("folder_vtu");
  write_text(dir / "template.vtu", "");
  write_text(dir / "icp.csv", kIcp);
  const FitCase c = read_fit_case(dir.string());
  EXPECT_EQ(fs::path(c.template_path), dir / "template.vtu");
  EXPECT_EQ(c.markers.icp.size(), 3u);
  EXPECT_TRUE(c.markers.landmarks.empty());
  EXPECT_TRUE(c.markers.attachments.empty());
}

TEST(FitCaseFile, ReadsFilesRelativeToItselfIncludingSlicerMarkups) {
  const fs::path dir = fresh_folder("json_case");
  MarkerSet marked;
  marked.landmarks.push_back({"tip", {1, 1, 1}, {2, 2, 2}, false});
  marked.icp.push_back({"edge", {3, 3, 3}, false});
  marked.attachments.push_back({"bone", {0, 0, 1}, {0, 0, 1.5}, false});
  fs::create_directories(dir / "marks");
  write_markups_json((dir / "marks" / "all.mrk.json").string(), marked);
  write_text(dir / "marks" / "icp.csv", kIcp);
  write_text(dir / "meshes" / "muscle.stl", "");
  write_text(dir / "meshes" / "skin.obj", "");
  write_text(dir / "old" / "result.vtu", "");
  const std::string case_file = write_text(dir / "case.json", R"({
    "template": "meshes/muscle.stl",
    "markers": "marks/all.mrk.json",
    "icp": ["marks/icp.csv"],
    "landmarks": ["marks/all.mrk.json"],
    "settings": {"beta": 12.5, "eta_stop": 0.001},
    "high_resolution_surface": "meshes/skin.obj",
    "resume_from": "old/result.vtu"
  })");
  const FitCase c = read_fit_case(case_file);
  EXPECT_EQ(c.path, case_file);
  EXPECT_EQ(fs::path(c.template_path), dir / "meshes" / "muscle.stl");
  EXPECT_EQ(fs::path(c.high_resolution_surface), dir / "meshes" / "skin.obj");
  EXPECT_EQ(fs::path(c.resume_from), dir / "old" / "result.vtu");
  // The markups file gives every kind once through "markers" and its landmarks again through
  // "landmarks"; the CSV adds its three ICP markers.
  ASSERT_EQ(c.markers.landmarks.size(), 2u);
  EXPECT_EQ(c.markers.landmarks[0].label, "tip");
  EXPECT_EQ(c.markers.landmarks[0].target, Eigen::Vector3d(2, 2, 2));
  ASSERT_EQ(c.markers.icp.size(), 4u);
  EXPECT_EQ(c.markers.icp[0].label, "edge");
  EXPECT_EQ(c.markers.icp[3].label, "p3");
  ASSERT_EQ(c.markers.attachments.size(), 1u);
  EXPECT_EQ(c.markers.attachments[0].target, Eigen::Vector3d(0, 0, 1.5));
  EXPECT_EQ(c.settings.beta, 12.5);
  EXPECT_EQ(c.settings.eta_stop, 0.001);
}

TEST(FitCaseFile, FitInputCarriesMarkersAndLabels) {
  const fs::path dir = fresh_folder("fit_input");
  write_text(dir / "template.obj", "");
  write_text(dir / "landmarks.csv", kLandmarks);
  write_text(dir / "icp.csv", kIcp);
  write_text(dir / "attachments.csv", kAttachments);
  const FitCase c = read_fit_case(dir.string());
  SimulationMesh mesh;
  mesh.tets.vertices = Vertices::Zero(4, 3);
  mesh.tets.tets = Tetrahedra(1, 4);
  mesh.tets.tets << 0, 1, 2, 3;
  mesh.report.remeshed = true;
  const FitInput input = fit_input(c, mesh, Eigen::VectorXd::Ones(6));
  ASSERT_EQ(input.landmarks.size(), 2u);
  EXPECT_EQ(input.landmarks[0].label, "apex");
  EXPECT_EQ(input.landmarks[0].template_point, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(input.landmarks[0].target, Eigen::Vector3d(1.5, 2.5, 3.5));
  ASSERT_EQ(input.icp_targets.size(), 3u);
  EXPECT_EQ(input.icp_labels, (std::vector<std::string>{"p1", "p2", "p3"}));
  EXPECT_EQ(input.icp_targets[2], Eigen::Vector3d(0, 0, 1));
  ASSERT_EQ(input.attachments.size(), 1u);
  EXPECT_EQ(input.tet_mesh.tets.rows(), 1);
  EXPECT_TRUE(input.meshing.remeshed);
  EXPECT_EQ(input.initial_s.size(), 6);
}

TEST(FitCaseErrors, MissingCaseTemplateOrMarkersNameTheCase) {
  const fs::path missing = test::test_folder() / "no_such_case";
  expect_error_naming(file_error([&] { read_fit_case(missing.string()); }), missing.string(),
                      "no such case");

  const fs::path no_template = fresh_folder("no_template");
  write_text(no_template / "icp.csv", kIcp);
  expect_error_naming(file_error([&] { read_fit_case(no_template.string()); }),
                      no_template.string(), "no template");

  const fs::path two = fresh_folder("two_templates");
  write_text(two / "template.obj", "");
  write_text(two / "template.stl", "");
  write_text(two / "icp.csv", kIcp);
  expect_error_naming(file_error([&] { read_fit_case(two.string()); }), two.string(),
                      "several templates");

  const fs::path no_markers = fresh_folder("no_markers");
  write_text(no_markers / "template.obj", "");
  expect_error_naming(file_error([&] { read_fit_case(no_markers.string()); }), no_markers.string(),
                      "no markers");

  const fs::path dir = fresh_folder("json_missing_template");
  write_text(dir / "icp.csv", kIcp);
  const std::string named = write_text(dir / "case.json", R"({"template": "gone.obj",
                                                              "icp": "icp.csv"})");
  const std::string message = file_error([&] { read_fit_case(named); });
  expect_error_naming(message, named, "no such file");
  EXPECT_NE(message.find("gone.obj"), std::string::npos) << message;
  const std::string unnamed = write_text(dir / "case2.json", R"({"icp": "icp.csv"})");
  expect_error_naming(file_error([&] { read_fit_case(unnamed); }), unnamed, "no template");
}

TEST(FitCaseErrors, BadJsonUnknownKeysAndSettingsNameTheFile) {
  const fs::path dir = fresh_folder("bad_json");
  write_text(dir / "template.obj", "");
  write_text(dir / "icp.csv", kIcp);
  const std::string broken = write_text(dir / "broken.json", "{\"template\": \"template.obj\",");
  expect_error_naming(file_error([&] { read_fit_case(broken); }), broken, "not valid JSON");

  const std::string not_object = write_text(dir / "list.json", "[1, 2]");
  expect_error_naming(file_error([&] { read_fit_case(not_object); }), not_object, "JSON object");

  const std::string unknown_key = write_text(
      dir / "key.json", R"({"template": "template.obj", "icp": "icp.csv", "temp1ate": "x"})");
  expect_error_naming(file_error([&] { read_fit_case(unknown_key); }), unknown_key,
                      "unknown key 'temp1ate'");

  const std::string unknown_setting =
      write_text(dir / "setting.json",
                 R"({"template": "template.obj", "icp": "icp.csv", "settings": {"aplha": 3}})");
  const std::string message = file_error([&] { read_fit_case(unknown_setting); });
  expect_error_naming(message, unknown_setting, "unknown setting 'aplha'");
  EXPECT_NE(message.find("alpha"), std::string::npos) << "lists the known settings: " << message;

  const std::string wrong_type = write_text(dir / "type.json",
                                            R"({"template": "template.obj", "icp": "icp.csv",
          "settings": {"max_iterations_per_stage": 2.5}})");
  expect_error_naming(file_error([&] { read_fit_case(wrong_type); }), wrong_type,
                      "'max_iterations_per_stage' must be a whole number");

  const std::string not_bool = write_text(dir / "bool.json",
                                          R"({"template": "template.obj", "icp": "icp.csv",
          "settings": {"keep_landmarks_in_icp_stage": "yes"}})");
  expect_error_naming(file_error([&] { read_fit_case(not_bool); }), not_bool,
                      "'keep_landmarks_in_icp_stage' must be true or false");

  const std::string wrong_kind =
      write_text(dir / "kind.json", R"({"template": "template.obj", "markers": "icp.csv"})");
  expect_error_naming(file_error([&] { read_fit_case(wrong_kind); }), "icp.csv", ".mrk.json");
}

TEST(FitCaseErrors, UnknownSettingInTheFolderNamesPlasticfitJson) {
  const fs::path dir = fresh_folder("folder_bad_setting");
  write_text(dir / "template.obj", "");
  write_text(dir / "icp.csv", kIcp);
  const std::string settings = write_text(dir / "plasticfit.json", R"({"max_iterations": 5})");
  expect_error_naming(file_error([&] { read_fit_case(dir.string()); }), settings,
                      "unknown setting 'max_iterations'");
  write_text(dir / "plasticfit.json", R"({"alpha": )");
  expect_error_naming(file_error([&] { read_fit_case(dir.string()); }), settings, "not valid JSON");
}

TEST(FitCaseErrors, BrokenMarkerFilesNameTheFile) {
  const fs::path dir = fresh_folder("bad_csv");
  write_text(dir / "template.obj", "");
  const std::string landmarks =
      write_text(dir / "landmarks.csv",
                 "template_x,template_y,template_z,target_x,target_y,target_z\n1,2,3,4,five,6\n");
  expect_error_naming(file_error([&] { read_fit_case(dir.string()); }), landmarks, "line 2");

  fs::remove(landmarks);
  const std::string icp = write_text(dir / "icp.csv", "x,y\n1,2\n");
  expect_error_naming(file_error([&] { read_fit_case(dir.string()); }), icp, "'z'");

  fs::remove(icp);
  const std::string attachments = write_text(dir / "attachments.csv", "x,y,z\n1,2,3\n");
  expect_error_naming(file_error([&] { read_fit_case(dir.string()); }), attachments, "template_x");

  fs::remove(attachments);
  write_text(dir / "icp.csv", kIcp);
  const std::string markups = write_text(dir / "marks.mrk.json", "{\"markups\": 3}");
  const std::string case_file = write_text(
      dir / "case.json", R"({"template": "template.obj", "markers": ["marks.mrk.json"]})");
  EXPECT_NE(file_error([&] { read_fit_case(case_file); }).find(markups), std::string::npos);
}

}  // namespace
}  // namespace pf
