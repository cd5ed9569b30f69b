#pragma once
// Window/level (display contrast) presets. Plain C++: no Qt, no VTK.
#include "core/types/volume.h"

#include <string>
#include <vector>

namespace pf {

struct WindowLevel {
  double window = 1.0;  // width of the intensity range mapped from black to white
  double level = 0.5;   // intensity shown as mid-grey
};

struct WindowLevelPreset {
  std::string name;
  WindowLevel value;
};

// The usual CT windows in Hounsfield units (the values of Radiopaedia's "windowing" table):
// soft tissue W400/L40, bone W1800/L400, lung W1500/L-600, brain W80/L40.
const std::vector<WindowLevelPreset>& ct_window_level_presets();

// "Auto" (what MR needs, whose intensities have no fixed scale): the 1st to 99th percentile of
// the voxel values. Large volumes are subsampled to about a million voxels.
WindowLevel percentile_window_level(const Volume& volume, double low_percent = 1.0,
                                    double high_percent = 99.0);

// MR windows as ITK-SNAP and 3D Slicer make them, from percentiles of the scan's own
// intensities (MR has no fixed scale): 0.1-99.9 % (Slicer's auto window/level) and a tighter
// 5-95 %, beside "Auto" (1-99 %).
struct PercentileWindowPreset {
  std::string name;
  double low_percent;
  double high_percent;
};
const std::vector<PercentileWindowPreset>& mr_window_level_presets();

// "W 400  L 40", for the status bar; five significant digits.
std::string window_level_text(const WindowLevel& wl);

// Window/level after a mouse drag of dx pixels to the right and dy pixels up: right widens the
// window (less contrast), up brightens the image (lowers the level); a 500-pixel drag spans
// `range` (the volume's value range).
WindowLevel dragged_window_level(const WindowLevel& start, double dx, double dy, double range);

}  // namespace pf
