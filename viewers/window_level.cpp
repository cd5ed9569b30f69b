#include "viewers/window_level.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pf {

const std::vector<WindowLevelPreset>& ct_window_level_presets() {
  static const std::vector<WindowLevelPreset> presets{
      {"CT soft tissue", {400.0, 40.0}},
      {"CT bone", {1800.0, 400.0}},
      {"CT lung", {1500.0, -600.0}},
      {"CT brain", {80.0, 40.0}},
  };
  return presets;
}

const std::vector<PercentileWindowPreset>& mr_window_level_presets() {
  static const std::vector<PercentileWindowPreset> presets{
      {"MR full range", 0.1, 99.9},
      {"MR tight", 5.0, 95.0},
  };
  return presets;
}

std::string window_level_text(const WindowLevel& wl) {
  char text[64];
  std::snprintf(text, sizeof text, "W %.5g  L %.5g", wl.window, wl.level);
  return text;
}

WindowLevel percentile_window_level(const Volume& volume, double low_percent, double high_percent) {
  if (volume.voxels.empty()) return {};
  const std::size_t stride = std::max<std::size_t>(1, volume.voxels.size() / 1000000);
  std::vector<float> values;
  values.reserve(volume.voxels.size() / stride + 1);
  for (std::size_t i = 0; i < volume.voxels.size(); i += stride) values.push_back(volume.voxels[i]);
  const auto at_percent = [&values](double percent) {
    const auto rank = static_cast<std::size_t>(
        std::clamp(percent / 100.0, 0.0, 1.0) * static_cast<double>(values.size() - 1) + 0.5);
    std::nth_element(values.begin(), values.begin() + rank, values.end());
    return static_cast<double>(values[rank]);
  };
  const double low = at_percent(low_percent);
  const double high = at_percent(high_percent);
  WindowLevel wl;
  wl.window = std::max(high - low, 1e-6);
  wl.level = 0.5 * (high + low);
  return wl;
}

WindowLevel dragged_window_level(const WindowLevel& start, double dx, double dy, double range) {
  const double per_pixel = std::max(range, 1e-6) / 500.0;
  WindowLevel wl;
  wl.window = std::max(start.window + dx * per_pixel, 1e-6);
  wl.level = start.level - dy * per_pixel;
  return wl;
}

}  // namespace pf
