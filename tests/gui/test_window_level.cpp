// Window/level presets and the MR "auto" contrast from the intensity percentiles.
#include "viewers/window_level.h"

#include <gtest/gtest.h>

namespace pf {
namespace {

// 10 000 voxels with intensities spread uniformly over 0..999.
Volume uniform_volume() {
  Volume volume;
  volume.size = {100, 10, 10};
  volume.voxels.resize(10000);
  for (std::size_t i = 0; i < volume.voxels.size(); ++i)
    volume.voxels[i] = static_cast<float>(i % 1000);
  return volume;
}

TEST(WindowLevel, AutoSpansThe1stTo99thPercentile) {
  Volume volume = uniform_volume();
  volume.voxels[0] = 1e6f;  // one outlier must not widen the window
  const WindowLevel wl = percentile_window_level(volume);
  EXPECT_NEAR(wl.level, 0.5 * (10 + 989), 2.0);
  EXPECT_NEAR(wl.window, 989 - 10, 4.0);
}

TEST(WindowLevel, CtPresetsAreTheStandardWindows) {
  const auto& presets = ct_window_level_presets();
  ASSERT_GE(presets.size(), 2u);
  EXPECT_EQ(presets[0].name, "CT soft tissue");
  EXPECT_DOUBLE_EQ(presets[0].value.window, 400);
  EXPECT_DOUBLE_EQ(presets[0].value.level, 40);
  EXPECT_EQ(presets[1].name, "CT bone");
  EXPECT_DOUBLE_EQ(presets[1].value.window, 1800);
  EXPECT_DOUBLE_EQ(presets[1].value.level, 400);
}

TEST(WindowLevel, MrPresetsArePercentileWindowsOfTheScan) {
  const Volume volume = uniform_volume();
  const auto& presets = mr_window_level_presets();
  ASSERT_EQ(presets.size(), 2u);
  EXPECT_EQ(presets[1].name, "MR tight");
  const WindowLevel tight =
      percentile_window_level(volume, presets[1].low_percent, presets[1].high_percent);
  EXPECT_NEAR(tight.window, 949 - 50, 4.0);
  EXPECT_NEAR(tight.level, 0.5 * (50 + 949), 2.0);
  const WindowLevel full =
      percentile_window_level(volume, presets[0].low_percent, presets[0].high_percent);
  EXPECT_NEAR(full.window, 998 - 1, 4.0);
}

TEST(WindowLevel, TextShowsWindowAndLevel) {
  EXPECT_EQ(window_level_text({400, 40}), "W 400  L 40");
  EXPECT_EQ(window_level_text({1500, -600}), "W 1500  L -600");
  EXPECT_EQ(window_level_text({1234.567, 0.25}), "W 1234.6  L 0.25");
}

TEST(WindowLevel, DragRightWidensAndUpBrightens) {
  const WindowLevel start{100, 50};
  const WindowLevel wl = dragged_window_level(start, 50, 25, 1000);  // 2 units per pixel
  EXPECT_DOUBLE_EQ(wl.window, 200);
  EXPECT_DOUBLE_EQ(wl.level, 50 - 50);
  EXPECT_GT(dragged_window_level(start, -1e6, 0, 1000).window, 0.0);
}

}  // namespace
}  // namespace pf
