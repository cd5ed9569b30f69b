#pragma once
// Geometry of the three anatomical slice views in patient LPS space (mm), independent of how
// the volume is stored. Plain Eigen: no Qt, no VTK, so it is unit-tested without a display.
#include "core/types/volume.h"

#include <Eigen/Core>

#include <array>
#include <string>

namespace pf {

enum class SliceOrientation { Axial, Coronal, Sagittal };

inline constexpr std::array<SliceOrientation, 3> all_slice_orientations{
    SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal};

const char* slice_orientation_name(SliceOrientation orientation);

// The LPS coordinate (0 = x, 1 = y, 2 = z) that is constant on a slice of this orientation.
int lps_axis_across(SliceOrientation orientation);

// The view's title line, e.g. "Sagittal  LPS x = 127.0 mm": the slice's LPS coordinate, so it
// reads as the status bar's "LPS (x, y, z)" does for the same point.
std::string slice_title(SliceOrientation orientation, const Eigen::Vector3d& point);

// The screen frame of a view in LPS, with 3D Slicer's radiological conventions:
//   axial    right = Left (+x), up = Anterior (-y)  (seen from the feet)
//   coronal  right = Left (+x), up = Superior (+z)  (seen from the front)
//   sagittal right = Posterior (+y), up = Superior  (seen from the patient's left)
// toward_viewer = right x up (the camera sits on that side of the plane); `scroll` is the
// direction a slice moves for "next slice" (Slicer's increasing offset: S, A, R).
struct SliceAxes {
  Eigen::Vector3d right;
  Eigen::Vector3d up;
  Eigen::Vector3d toward_viewer;
  Eigen::Vector3d scroll;
};

SliceAxes slice_axes(SliceOrientation orientation);

// Distance between neighbouring slices along `normal`: the spacing of the voxel axis closest to
// that direction, measured along it (equal to the voxel spacing for a non-oblique volume).
double slice_step(const Volume& volume, const Eigen::Vector3d& normal);

// The LPS corners of the volume's voxel-centre box, grown by `margin` voxels on every side
// (0.5 gives the box the voxels fill).
std::array<Eigen::Vector3d, 8> volume_corners(const Volume& volume, double margin = 0.0);

// The centre of the volume in LPS (mm).
Eigen::Vector3d volume_centre(const Volume& volume);

// A regular 2D grid on the slice plane through `point` that covers the whole volume (the box
// its voxels fill), for
// resampling: pixel (a, b) lies at plane_to_lps * (u0 + a*spacing, v0 + b*spacing, 0, 1).
struct SliceGrid {
  Eigen::Matrix4d plane_to_lps;  // columns right, up, toward_viewer, origin on the plane
  Eigen::Vector2d uv_origin;     // (u0, v0) in mm, in the plane's frame
  double spacing = 1.0;          // the smallest voxel spacing
  int columns = 1;
  int rows = 1;
};

SliceGrid slice_grid(const Volume& volume, SliceOrientation orientation,
                     const Eigen::Vector3d& point);

// Moves `point` onto the volume's extent along `normal` (the slice cannot leave the volume).
Eigen::Vector3d clamp_to_volume_along(const Volume& volume, const Eigen::Vector3d& point,
                                      const Eigen::Vector3d& normal);

}  // namespace pf

namespace pf {

// The anatomical letter (L, R, P, A, S, I) of the LPS axis closest to `direction`.
char anatomical_letter(const Eigen::Vector3d& direction);

}  // namespace pf
