#pragma once
// ICP markers placed the way a clinician places them: on the organ's outline in a few axial,
// coronal and sagittal slices, evenly along each outline. Used to make fit cases from a
// reference segmentation (the brain demo) and to measure how a fit does from sparse clicks.
#include "core/imaging/binary_mask.h"
#include "core/types/markers.h"

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace pf {

// One closed outline of a slice of a mask, through the mid-points between its inside voxels
// and their outside neighbours in the slice (on the voxel faces), in LPS mm.
struct SliceOutline {
  std::string name;                  // e.g. "axial-k31"
  std::vector<Eigen::Vector3d> lps;  // closed polyline
  double length = 0.0;               // mm
};

// The outlines of slice `slice` across voxel axis `axis` (0-2) at least `min_length` mm long,
// in the fixed order of binary_contours (its in-plane axes in increasing order).
std::vector<SliceOutline> slice_outlines(const BinaryMask& mask, int axis, int slice,
                                         double min_length);

// The first and last slice index along voxel axis `axis` holding an inside voxel ((size, -1)
// for an empty mask).
std::pair<int, int> extent_along(const BinaryMask& mask, int axis);

struct BoundarySamplingOptions {
  int max_points = 300;
  // Slices per voxel axis through the organ, evenly spaced over its extent (every k-th slice).
  int slices_per_orientation = 8;
  // Outlines shorter than this (specks, the tips of the organ) get no points.
  double min_contour_mm = 10.0;
};

// Points on the outlines (voxel-face mid-points between inside and outside, so on the mask's
// boundary) of the chosen slices along each voxel axis, in LPS mm, at one arc spacing over all
// outlines together: the total outline length divided by max_points, so exactly max_points
// points unless there is no outline. Labelled by orientation (axial, coronal, sagittal: the LPS
// axis nearest to the slice normal), slice index and number, e.g. "axial-k31-4". Deterministic.
// Throws std::invalid_argument for an empty mask or options out of range.
std::vector<MarkerPoint> sample_boundary_points(const BinaryMask& organ,
                                                const BoundarySamplingOptions& options = {});

}  // namespace pf
