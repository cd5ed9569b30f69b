#include "tests/io_project/project_test_case.h"

#include "tests/support/test_files.h"

#include <gtest/gtest.h>

namespace pf::test {

namespace fs = std::filesystem;

Project project_in(const fs::path& dir) {
  Project project;
  project.scan = {write_text(dir / "scan" / "t1.nii", "scan"), "1.2.840.113619.2.1"};
  Organ biceps;
  biceps.name = "biceps";
  biceps.template_path = write_text(dir / "templates" / "biceps.obj", "template");
  biceps.high_resolution_surface = write_text(dir / "templates" / "biceps_skin.obj", "skin");
  biceps.markers.landmarks = {{"tip", {1.5, 2.25, -3}, {11.5, 12.25, -13}, false},
                              {"base", {0.1, 0.2, 0.3}, {10.1, 10.2, 10.3}, true}};
  biceps.markers.icp = {{"p1", {4, 5, 6}, false}, {"p2", {-4.125, 5e-3, 6e6}, true}};
  biceps.markers.attachments = {{"origin", {0, 0, 0}, {0.5, 0, 0}, false},
                                {"origin 2", {0, 1, 0}, {0.5, 1, 0}, false},
                                {"read", {0, 2, 0}, {0.5, 2, 0}, true}};
  biceps.attachment_bone_vertices = {{"humerus", 812}, {"humerus", 813}, {"", -1}};
  biceps.settings.max_iterations_per_stage = 7;
  biceps.settings.alpha = 2500.5;
  biceps.settings.keep_landmarks_in_icp_stage = false;
  biceps.settings.landmark_stage = false;
  biceps.result = {write_text(dir / "results" / "biceps" / "result.obj", "o"),
                   write_text(dir / "results" / "biceps" / "result.vtu", "v"),
                   write_text(dir / "results" / "biceps" / "report.json", "{}")};
  biceps.color = {0x12, 0xab, 0xff};
  Organ triceps;
  triceps.name = "triceps longus";
  triceps.template_path = write_text(dir / "templates" / "triceps.vtu", "template");
  triceps.markers.icp = {{"only", {7, 8, 9}, false}};
  triceps.unfinished_landmark = MarkerPoint{"half", {1.5, -2, 3.125}, false};
  project.organs = {biceps, triceps};
  project.bones = {{"humerus", write_text(dir / "bones" / "humerus.obj", "bone"),
                    write_text(dir / "bones" / "humerus_patient.obj", "bone"), true},
                   {"radius", write_text(dir / "bones" / "radius.obj", "bone"), "", false}};
  return project;
}

namespace {

void expect_same_pairs(const std::vector<MarkerPair>& a, const std::vector<MarkerPair>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].label, b[i].label);
    EXPECT_EQ(a[i].template_point, b[i].template_point);
    EXPECT_EQ(a[i].target, b[i].target);
    EXPECT_EQ(a[i].locked, b[i].locked);
  }
}

}  // namespace

void expect_same_project(const Project& a, const Project& b) {
  EXPECT_EQ(a.scan.path, b.scan.path);
  EXPECT_EQ(a.scan.series_uid, b.scan.series_uid);
  ASSERT_EQ(a.organs.size(), b.organs.size());
  for (std::size_t o = 0; o < a.organs.size(); ++o) {
    const Organ& x = a.organs[o];
    const Organ& y = b.organs[o];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.template_path, y.template_path);
    EXPECT_EQ(x.high_resolution_surface, y.high_resolution_surface);
    expect_same_pairs(x.markers.landmarks, y.markers.landmarks);
    expect_same_pairs(x.markers.attachments, y.markers.attachments);
    ASSERT_EQ(x.attachment_bone_vertices.size(), y.attachment_bone_vertices.size());
    for (std::size_t i = 0; i < x.attachment_bone_vertices.size(); ++i) {
      EXPECT_EQ(x.attachment_bone_vertices[i].bone, y.attachment_bone_vertices[i].bone);
      EXPECT_EQ(x.attachment_bone_vertices[i].vertex, y.attachment_bone_vertices[i].vertex);
    }
    ASSERT_EQ(x.unfinished_landmark.has_value(), y.unfinished_landmark.has_value());
    if (x.unfinished_landmark) {
      EXPECT_EQ(x.unfinished_landmark->label, y.unfinished_landmark->label);
      EXPECT_EQ(x.unfinished_landmark->position, y.unfinished_landmark->position);
      EXPECT_EQ(x.unfinished_landmark->locked, y.unfinished_landmark->locked);
    }
    ASSERT_EQ(x.markers.icp.size(), y.markers.icp.size());
    for (std::size_t i = 0; i < x.markers.icp.size(); ++i) {
      EXPECT_EQ(x.markers.icp[i].label, y.markers.icp[i].label);
      EXPECT_EQ(x.markers.icp[i].position, y.markers.icp[i].position);
      EXPECT_EQ(x.markers.icp[i].locked, y.markers.icp[i].locked);
    }
    EXPECT_EQ(x.settings.max_iterations_per_stage, y.settings.max_iterations_per_stage);
    EXPECT_EQ(x.settings.alpha, y.settings.alpha);
    EXPECT_EQ(x.settings.keep_landmarks_in_icp_stage, y.settings.keep_landmarks_in_icp_stage);
    EXPECT_EQ(x.settings.landmark_stage, y.settings.landmark_stage);
    EXPECT_EQ(x.result.surface, y.result.surface);
    EXPECT_EQ(x.result.tet_mesh, y.result.tet_mesh);
    EXPECT_EQ(x.result.report, y.result.report);
    EXPECT_EQ(x.color, y.color);
  }
  ASSERT_EQ(a.bones.size(), b.bones.size());
  for (std::size_t i = 0; i < a.bones.size(); ++i) {
    EXPECT_EQ(a.bones[i].name, b.bones[i].name);
    EXPECT_EQ(a.bones[i].mesh, b.bones[i].mesh);
    EXPECT_EQ(a.bones[i].patient_mesh, b.bones[i].patient_mesh);
    EXPECT_EQ(a.bones[i].fixed, b.bones[i].fixed);
  }
}

}  // namespace pf::test
