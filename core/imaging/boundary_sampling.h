#pragma once
// ICP markers placed the way a clinician places them: on the organ's outline in a few axial,
// coronal and sagittal slices, evenly along each outline. Used to make fit cases from a
// reference segmentation (the brain demo) and to measure how a fit does from sparse clicks.
#include "core/imaging/binary_mask.h"
#include "core/types/markers.h"

#include <vector>

namespace pf {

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
