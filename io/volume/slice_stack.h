#pragma once
// The geometry of a stack of DICOM slices, computed from each slice's ImagePositionPatient and
// ImageOrientationPatient rather than from ITK's series reader.
//
// Decision for unevenly spaced series (e.g. slice steps 6.96-7.07 mm): the slices are NOT
// resampled. Slices are sorted along the slice normal (row x column direction), the origin is
// the first slice's position (so the first slice is exact), and the slice spacing is the mean
// step. The resulting grid misplaces the other slices by up to `max_position_error_mm`, which a
// warning reports together with the smallest and largest step.
#include <Eigen/Core>

#include <string>
#include <vector>

namespace pf {

struct SliceStack {
  std::vector<std::size_t> order;  // indices into the input positions, along the normal
  Eigen::Matrix4d voxel_to_lps = Eigen::Matrix4d::Identity();
  double min_step_mm = 0.0, max_step_mm = 0.0, mean_step_mm = 0.0;
  // The largest distance between a slice's own position and where the mean-step grid puts it.
  double max_position_error_mm = 0.0;

  // True when the grid misplaces some slice by more than 0.1 % of a step (a warning is due).
  bool irregular() const;
  // What the user must be told about an irregular stack: min/max step and the position error.
  std::string irregular_spacing_warning() const;
};

// `row_direction` is the first ImageOrientationPatient triplet (along i, the columns),
// `column_direction` the second (along j); `pixel_spacing_ij` the in-plane steps along i and j
// (DICOM's PixelSpacing in reverse order). Throws std::invalid_argument when the directions are
// not orthogonal unit vectors or two slices share a position.
SliceStack stack_slices(const std::vector<Eigen::Vector3d>& positions,
                        const Eigen::Vector3d& row_direction,
                        const Eigen::Vector3d& column_direction,
                        const Eigen::Vector2d& pixel_spacing_ij);

}  // namespace pf
