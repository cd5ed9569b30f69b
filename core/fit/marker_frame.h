#pragma once
// A frame that moves with a point set, for fits that must move with a rigidly moved scan: its
// origin is the points' centroid and its axes their principal axes, each pointing to the side
// of the larger third moment. Rigidly moved points give the same frame moved by that motion, so
// the points' coordinates in it are the same for every rigid motion of them to round-off; snapped
// to a fine grid, they are the same bit for bit, and so is every decision a fit takes from them.
#include "core/geometry/rigid_motion.h"

#include <Eigen/Core>

#include <vector>

namespace pf {

// Spacing of the grid the points are snapped to in their frame (mm): far below any scan's
// accuracy, far above the round-off of moving points of a 30 cm organ.
constexpr double kMarkerFrameGrid = 1.0 / (1 << 20);

// The rigid motion from the points' frame to theirs (frame coordinates -> given coordinates).
// Throws std::invalid_argument for no points or non-finite ones. Points whose principal axes or
// third moments are (nearly) degenerate, e.g. a sphere's, still get a frame, only not one that
// moves with them exactly.
RigidMotion principal_frame(const std::vector<Eigen::Vector3d>& points);

// Each coordinate rounded to the nearest multiple of kMarkerFrameGrid.
Eigen::Vector3d snapped_to_marker_grid(const Eigen::Vector3d& p);

}  // namespace pf
