#include "viewers/slice_geometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace pf {

const char* slice_orientation_name(SliceOrientation orientation) {
  switch (orientation) {
    case SliceOrientation::Axial:
      return "Axial";
    case SliceOrientation::Coronal:
      return "Coronal";
    case SliceOrientation::Sagittal:
      return "Sagittal";
  }
  return "";
}

int lps_axis_across(SliceOrientation orientation) {
  switch (orientation) {
    case SliceOrientation::Axial:
      return 2;
    case SliceOrientation::Coronal:
      return 1;
    case SliceOrientation::Sagittal:
      return 0;
  }
  return 0;
}

std::string slice_title(SliceOrientation orientation, const Eigen::Vector3d& point) {
  const int axis = lps_axis_across(orientation);
  char text[64];
  std::snprintf(text, sizeof text, "%s  LPS %c = %.1f mm", slice_orientation_name(orientation),
                "xyz"[axis], point[axis]);
  return text;
}

SliceAxes slice_axes(SliceOrientation orientation) {
  const Eigen::Vector3d L(1, 0, 0), P(0, 1, 0), S(0, 0, 1);
  SliceAxes axes;
  switch (orientation) {
    case SliceOrientation::Axial:
      axes.right = L;
      axes.up = -P;
      axes.scroll = S;
      break;
    case SliceOrientation::Coronal:
      axes.right = L;
      axes.up = S;
      axes.scroll = -P;
      break;
    case SliceOrientation::Sagittal:
      axes.right = P;
      axes.up = S;
      axes.scroll = -L;
      break;
  }
  axes.toward_viewer = axes.right.cross(axes.up);
  return axes;
}

double slice_step(const Volume& volume, const Eigen::Vector3d& normal) {
  const Eigen::Matrix3d direction = volume.direction();
  const Eigen::Vector3d spacing = volume.spacing();
  const Eigen::Vector3d n = normal.normalized();
  int best = 0;
  for (int axis = 1; axis < 3; ++axis)
    if (std::abs(direction.col(axis).dot(n)) > std::abs(direction.col(best).dot(n))) best = axis;
  return spacing[best] * std::abs(direction.col(best).dot(n));
}

std::array<Eigen::Vector3d, 8> volume_corners(const Volume& volume, double margin) {
  std::array<Eigen::Vector3d, 8> corners;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d ijk((c & 1) ? volume.size[0] - 1 + margin : -margin,
                              (c & 2) ? volume.size[1] - 1 + margin : -margin,
                              (c & 4) ? volume.size[2] - 1 + margin : -margin);
    corners[c] = volume.lps_of_voxel(ijk);
  }
  return corners;
}

Eigen::Vector3d volume_centre(const Volume& volume) {
  const Eigen::Vector3d ijk(0.5 * (volume.size[0] - 1), 0.5 * (volume.size[1] - 1),
                            0.5 * (volume.size[2] - 1));
  return volume.lps_of_voxel(ijk);
}

SliceGrid slice_grid(const Volume& volume, SliceOrientation orientation,
                     const Eigen::Vector3d& point) {
  if (volume.size[0] < 1 || volume.size[1] < 1 || volume.size[2] < 1)
    throw std::invalid_argument("slice_grid: the volume is empty");
  const SliceAxes axes = slice_axes(orientation);
  SliceGrid grid;
  grid.plane_to_lps.setIdentity();
  grid.plane_to_lps.col(0).head<3>() = axes.right;
  grid.plane_to_lps.col(1).head<3>() = axes.up;
  grid.plane_to_lps.col(2).head<3>() = axes.toward_viewer;
  // The plane's origin is the foot of the perpendicular from LPS (0,0,0), so the grid does not
  // slide sideways as the slice moves.
  grid.plane_to_lps.col(3).head<3>() = axes.toward_viewer * axes.toward_viewer.dot(point);

  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector2d hi = -lo;
  for (const Eigen::Vector3d& corner : volume_corners(volume, 0.5)) {
    const Eigen::Vector2d uv(axes.right.dot(corner), axes.up.dot(corner));
    lo = lo.cwiseMin(uv);
    hi = hi.cwiseMax(uv);
  }
  grid.spacing = volume.spacing().minCoeff();
  grid.uv_origin = lo;
  // Round up so the last row and column reach the far side of the volume.
  grid.columns = static_cast<int>(std::ceil((hi.x() - lo.x()) / grid.spacing - 1e-6)) + 1;
  grid.rows = static_cast<int>(std::ceil((hi.y() - lo.y()) / grid.spacing - 1e-6)) + 1;
  return grid;
}

Eigen::Vector3d clamp_to_volume_along(const Volume& volume, const Eigen::Vector3d& point,
                                      const Eigen::Vector3d& normal) {
  const Eigen::Vector3d n = normal.normalized();
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (const Eigen::Vector3d& corner : volume_corners(volume)) {
    lo = std::min(lo, n.dot(corner));
    hi = std::max(hi, n.dot(corner));
  }
  const double t = n.dot(point);
  return point + n * (std::clamp(t, lo, hi) - t);
}

}  // namespace pf

namespace pf {

char anatomical_letter(const Eigen::Vector3d& direction) {
  static constexpr char positive[] = {'L', 'P', 'S'};
  static constexpr char negative[] = {'R', 'A', 'I'};
  Eigen::Index axis = 0;
  direction.cwiseAbs().maxCoeff(&axis);
  return direction[axis] >= 0 ? positive[axis] : negative[axis];
}

}  // namespace pf
