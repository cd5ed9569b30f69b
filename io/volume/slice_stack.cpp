#include "io/volume/slice_stack.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace pf {
namespace {

// DICOM writes directions as decimal strings with ~6 digits.
constexpr double kDirectionTolerance = 1e-3;
// Positions closer than this along the normal are the same slice (echoes, time points).
constexpr double kCoincidentSlicesMm = 1e-3;

}  // namespace

bool SliceStack::irregular() const { return max_position_error_mm > 1e-3 * mean_step_mm; }

std::string SliceStack::irregular_spacing_warning() const {
  char text[512];
  const bool uneven_steps = max_step_mm - min_step_mm > 1e-3 * mean_step_mm;
  if (uneven_steps)
    std::snprintf(text, sizeof text,
                  "uneven DICOM slice gaps (steps %.3f to %.3f mm along the slice normal); not "
                  "resampled: the volume uses the mean step %.4f mm from the first slice, which "
                  "is exact, and misplaces other slices by up to %.3f mm",
                  min_step_mm, max_step_mm, mean_step_mm, max_position_error_mm);
  else
    std::snprintf(text, sizeof text,
                  "DICOM slices are not stacked along their normal (shifted in-plane, e.g. a "
                  "gantry tilt); not resampled: the volume uses the step %.4f mm along the "
                  "normal from the first slice, which is exact, and misplaces other slices by "
                  "up to %.3f mm",
                  mean_step_mm, max_position_error_mm);
  return text;
}

SliceStack stack_slices(const std::vector<Eigen::Vector3d>& positions,
                        const Eigen::Vector3d& row_direction,
                        const Eigen::Vector3d& column_direction,
                        const Eigen::Vector2d& pixel_spacing_ij) {
  if (positions.empty()) throw std::invalid_argument("no slices");
  // NaN would pass every tolerance test below and break the sort along the normal.
  bool finite = row_direction.allFinite() && column_direction.allFinite();
  for (const Eigen::Vector3d& p : positions) finite = finite && p.allFinite();
  if (!finite)
    throw std::invalid_argument(
        "ImagePositionPatient or ImageOrientationPatient holds numbers that are not finite");
  if (!(pixel_spacing_ij.minCoeff() > 0.0 && pixel_spacing_ij.allFinite()))
    throw std::invalid_argument("PixelSpacing must hold two positive numbers");
  if (std::abs(row_direction.norm() - 1.0) > kDirectionTolerance ||
      std::abs(column_direction.norm() - 1.0) > kDirectionTolerance ||
      std::abs(row_direction.dot(column_direction)) > kDirectionTolerance)
    throw std::invalid_argument(
        "ImageOrientationPatient does not hold two orthogonal unit vectors");
  const Eigen::Vector3d row = row_direction.normalized();
  // Gram-Schmidt: the stored decimals are only nearly orthogonal.
  const Eigen::Vector3d column = (column_direction - column_direction.dot(row) * row).normalized();
  const Eigen::Vector3d normal = row.cross(column);

  SliceStack stack;
  stack.order.resize(positions.size());
  std::iota(stack.order.begin(), stack.order.end(), std::size_t{0});
  std::stable_sort(stack.order.begin(), stack.order.end(), [&](std::size_t a, std::size_t b) {
    return normal.dot(positions[a]) < normal.dot(positions[b]);
  });
  const Eigen::Vector3d& first = positions[stack.order.front()];
  const std::size_t count = positions.size();
  if (count > 1) {
    stack.min_step_mm = std::numeric_limits<double>::infinity();
    for (std::size_t k = 1; k < count; ++k) {
      const double step = normal.dot(positions[stack.order[k]] - positions[stack.order[k - 1]]);
      stack.min_step_mm = std::min(stack.min_step_mm, step);
      stack.max_step_mm = std::max(stack.max_step_mm, step);
    }
    if (stack.min_step_mm < kCoincidentSlicesMm)
      throw std::invalid_argument(
          "two slices share a position (several echoes or time points in one series?)");
    stack.mean_step_mm =
        normal.dot(positions[stack.order.back()] - first) / static_cast<double>(count - 1);
  }
  // A single slice has no step; 1 mm keeps the matrix invertible.
  const double slice_step = count > 1 ? stack.mean_step_mm : 1.0;
  stack.voxel_to_lps.block<3, 1>(0, 0) = row * pixel_spacing_ij.x();
  stack.voxel_to_lps.block<3, 1>(0, 1) = column * pixel_spacing_ij.y();
  stack.voxel_to_lps.block<3, 1>(0, 2) = normal * slice_step;
  stack.voxel_to_lps.block<3, 1>(0, 3) = first;
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Vector3d on_grid = first + normal * (slice_step * static_cast<double>(k));
    stack.max_position_error_mm =
        std::max(stack.max_position_error_mm, (positions[stack.order[k]] - on_grid).norm());
  }
  return stack;
}

}  // namespace pf
