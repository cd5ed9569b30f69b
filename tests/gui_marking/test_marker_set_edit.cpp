// The journal records one small edit per marker action, and replaying it gives the markers.
#include "app/gui/session/marker_set_edit.h"

#include <gtest/gtest.h>

namespace pf {
namespace {

Organ brain(const MarkerSet& markers, std::vector<BoneVertex> bone_vertices = {}) {
  Organ organ;
  organ.name = "brain";
  organ.markers = markers;
  organ.attachment_bone_vertices = std::move(bone_vertices);
  return organ;
}

MarkerSet three_icp() {
  MarkerSet set;
  for (int k = 0; k < 3; ++k)
    set.icp.push_back({"I" + std::to_string(k + 1), {1.0 * k, 2.0 * k, 1.5}, false});
  return set;
}

// Applies the edit to a project holding `before` and checks it gives `after`.
void expect_replays(const Organ& before, const Organ& after) {
  const auto edit = marker_set_edit(before, after);
  ASSERT_TRUE(edit.has_value());
  Project project;
  project.organs.push_back(before);
  apply_edit(project, *edit);
  const Organ& got = project.organs[0];
  ASSERT_EQ(got.markers.icp.size(), after.markers.icp.size());
  for (std::size_t k = 0; k < after.markers.icp.size(); ++k) {
    EXPECT_EQ(got.markers.icp[k].label, after.markers.icp[k].label);
    EXPECT_EQ(got.markers.icp[k].position, after.markers.icp[k].position);
  }
  ASSERT_EQ(got.markers.landmarks.size(), after.markers.landmarks.size());
  ASSERT_EQ(got.markers.attachments.size(), after.markers.attachments.size());
  ASSERT_EQ(got.attachment_bone_vertices.size(), after.attachment_bone_vertices.size());
  for (std::size_t k = 0; k < after.attachment_bone_vertices.size(); ++k)
    EXPECT_EQ(got.attachment_bone_vertices[k], after.attachment_bone_vertices[k]);
}

TEST(MarkerSetEdit, OneMarkerChangedIsOneSmallEdit) {
  const Organ before = brain(three_icp());
  EXPECT_FALSE(marker_set_edit(before, before).has_value());

  Organ inserted = before;
  inserted.markers.icp.insert(inserted.markers.icp.begin() + 1,
                              MarkerPoint{"new", {9, 9, 9}, false});
  const auto insert = marker_set_edit(before, inserted);
  ASSERT_TRUE(insert && std::holds_alternative<InsertMarker>(*insert));
  EXPECT_EQ(std::get<InsertMarker>(*insert).index, 1u);
  expect_replays(before, inserted);

  Organ removed = before;
  removed.markers.icp.erase(removed.markers.icp.begin());
  const auto remove = marker_set_edit(before, removed);
  ASSERT_TRUE(remove && std::holds_alternative<RemoveMarker>(*remove));
  EXPECT_EQ(std::get<RemoveMarker>(*remove).index, 0u);
  expect_replays(before, removed);

  Organ moved = before;
  moved.markers.icp[2].position.x() += 0.25;
  const auto replace = marker_set_edit(before, moved);
  ASSERT_TRUE(replace && std::holds_alternative<ReplaceMarker>(*replace));
  EXPECT_EQ(std::get<ReplaceMarker>(*replace).index, 2u);
  expect_replays(before, moved);
}

TEST(MarkerSetEdit, SeveralChangesSetAllMarkers) {
  const Organ before = brain(three_icp());
  Organ after = before;
  after.markers.icp[0].label = "a";
  after.markers.icp[1].label = "b";
  after.markers.landmarks.push_back({"L1", {1, 2, 3}, {4, 5, 6}, false});
  const auto edit = marker_set_edit(before, after);
  ASSERT_TRUE(edit && std::holds_alternative<SetMarkers>(*edit));
  expect_replays(before, after);
}

TEST(MarkerSetEdit, AnAttachmentKeepsItsBoneVertex) {
  MarkerSet one;
  one.attachments = {{"A1", {0, 0, 0}, {0, 0, 1}, false}};
  const Organ before = brain(one, {{"femur.ply", 11}});
  Organ painted = before;
  painted.markers.attachments.push_back({"A2", {1, 0, 0}, {1, 0, 1}, false});
  painted.attachment_bone_vertices.push_back({"femur.ply", 12});
  const auto insert = marker_set_edit(before, painted);
  ASSERT_TRUE(insert && std::holds_alternative<InsertMarker>(*insert));
  EXPECT_EQ(std::get<InsertMarker>(*insert).bone_vertex, (BoneVertex{"femur.ply", 12}));
  expect_replays(before, painted);

  // Only a bone vertex differs: no single marker edit says that.
  Organ other_vertex = before;
  other_vertex.attachment_bone_vertices[0].vertex = 5;
  const auto set = marker_set_edit(before, other_vertex);
  ASSERT_TRUE(set && std::holds_alternative<SetMarkers>(*set));
  expect_replays(before, other_vertex);

  // An organ without bone vertices and one whose attachments' are all unknown hold the same.
  EXPECT_FALSE(marker_set_edit(brain(one), brain(one, {BoneVertex{}})).has_value());
}

// Between the landmark tool's two clicks the pair is half placed: the journal keeps it too.
TEST(MarkerSetEdit, AHalfPlacedLandmarkIsItsOwnEditAndCompletingItOne) {
  const Organ before = brain(three_icp());
  Organ half = before;
  half.unfinished_landmark = MarkerPoint{"L1", {1, 2, 3}, false};
  const auto placed = marker_set_edit(before, half);
  ASSERT_TRUE(placed && std::holds_alternative<SetUnfinishedLandmark>(*placed));
  EXPECT_EQ(std::get<SetUnfinishedLandmark>(*placed).landmark->position, Eigen::Vector3d(1, 2, 3));

  Organ completed = before;
  completed.markers.landmarks.push_back({"L1", {1, 2, 3}, {4, 5, 6}, false});
  const auto complete = marker_set_edit(half, completed);
  ASSERT_TRUE(complete && std::holds_alternative<SetMarkers>(*complete));
  Project project;
  project.organs.push_back(half);
  apply_edit(project, *complete);
  EXPECT_FALSE(project.organs[0].unfinished_landmark.has_value());
  ASSERT_EQ(project.organs[0].markers.landmarks.size(), 1u);
  EXPECT_EQ(project.organs[0].markers.landmarks[0].target, Eigen::Vector3d(4, 5, 6));
}

}  // namespace
}  // namespace pf
