// The journal records one small edit per marker action, and replaying it gives the markers.
#include "app/gui/session/marker_set_edit.h"

#include <gtest/gtest.h>

namespace pf {
namespace {

MarkerSet three_icp() {
  MarkerSet set;
  for (int k = 0; k < 3; ++k)
    set.icp.push_back({"I" + std::to_string(k + 1), {1.0 * k, 2.0 * k, 1.5}, false});
  return set;
}

// Applies the edit to a project holding `before` and checks it gives `after`.
void expect_replays(const MarkerSet& before, const MarkerSet& after) {
  const auto edit = marker_set_edit("brain", before, after);
  ASSERT_TRUE(edit.has_value());
  Project project;
  project.organs.push_back(Organ{});
  project.organs[0].name = "brain";
  project.organs[0].markers = before;
  apply_edit(project, *edit);
  const MarkerSet& got = project.organs[0].markers;
  ASSERT_EQ(got.icp.size(), after.icp.size());
  for (std::size_t k = 0; k < after.icp.size(); ++k) {
    EXPECT_EQ(got.icp[k].label, after.icp[k].label);
    EXPECT_EQ(got.icp[k].position, after.icp[k].position);
  }
  ASSERT_EQ(got.landmarks.size(), after.landmarks.size());
}

TEST(MarkerSetEdit, OneMarkerChangedIsOneSmallEdit) {
  const MarkerSet before = three_icp();
  EXPECT_FALSE(marker_set_edit("brain", before, before).has_value());

  MarkerSet inserted = before;
  inserted.icp.insert(inserted.icp.begin() + 1, MarkerPoint{"new", {9, 9, 9}, false});
  const auto insert = marker_set_edit("brain", before, inserted);
  ASSERT_TRUE(insert && std::holds_alternative<InsertMarker>(*insert));
  EXPECT_EQ(std::get<InsertMarker>(*insert).index, 1u);
  expect_replays(before, inserted);

  MarkerSet removed = before;
  removed.icp.erase(removed.icp.begin());
  const auto remove = marker_set_edit("brain", before, removed);
  ASSERT_TRUE(remove && std::holds_alternative<RemoveMarker>(*remove));
  EXPECT_EQ(std::get<RemoveMarker>(*remove).index, 0u);
  expect_replays(before, removed);

  MarkerSet moved = before;
  moved.icp[2].position.x() += 0.25;
  const auto replace = marker_set_edit("brain", before, moved);
  ASSERT_TRUE(replace && std::holds_alternative<ReplaceMarker>(*replace));
  EXPECT_EQ(std::get<ReplaceMarker>(*replace).index, 2u);
  expect_replays(before, moved);
}

TEST(MarkerSetEdit, SeveralChangesSetAllMarkers) {
  const MarkerSet before = three_icp();
  MarkerSet after = before;
  after.icp[0].label = "a";
  after.icp[1].label = "b";
  after.landmarks.push_back({"L1", {1, 2, 3}, {4, 5, 6}, false});
  const auto edit = marker_set_edit("brain", before, after);
  ASSERT_TRUE(edit && std::holds_alternative<SetMarkers>(*edit));
  expect_replays(before, after);
}

}  // namespace
}  // namespace pf
