// Geometry of the slice views: the screen frames follow 3D Slicer's radiological conventions in
// LPS whatever the storage order of the volume, and the resampling grid covers the volume.
#include "viewers/slice_geometry.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

namespace pf {
namespace {

const Eigen::Vector3d L(1, 0, 0), P(0, 1, 0), S(0, 0, 1);

void expect_near(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected) {
  EXPECT_NEAR((actual - expected).norm(), 0.0, 1e-12)
      << actual.transpose() << " vs " << expected.transpose();
}

// The demo scan's storage: i -> Left, j -> Superior, k -> Anterior, 1 x 1.5 x 2 mm.
Volume lsa_volume() {
  Volume volume;
  volume.size = {128, 128, 62};
  Eigen::Matrix3d direction;
  direction.col(0) = L;
  direction.col(1) = S;
  direction.col(2) = -P;
  volume.voxel_to_lps =
      voxel_to_lps_matrix(Eigen::Vector3d(-60, 40, -70), Eigen::Vector3d(1.0, 1.5, 2.0), direction);
  volume.voxels.assign(128 * 128 * 62, 0.0f);
  return volume;
}

TEST(SliceAxes, AreOrthonormalAndRightHanded) {
  for (SliceOrientation orientation : all_slice_orientations) {
    const SliceAxes axes = slice_axes(orientation);
    Eigen::Matrix3d frame;
    frame << axes.right, axes.up, axes.toward_viewer;
    EXPECT_NEAR((frame.transpose() * frame - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12)
        << slice_orientation_name(orientation);
    EXPECT_NEAR(frame.determinant(), 1.0, 1e-12) << slice_orientation_name(orientation);
    // Scrolling moves along the plane's normal.
    EXPECT_NEAR(std::abs(axes.scroll.dot(axes.toward_viewer)), 1.0, 1e-12);
  }
}

TEST(SliceAxes, FollowSlicerRadiologicalConventions) {
  const SliceAxes axial = slice_axes(SliceOrientation::Axial);
  expect_near(axial.right, L);           // patient's left on the screen's right
  expect_near(axial.up, -P);             // anterior (nose) up
  expect_near(axial.toward_viewer, -S);  // seen from the feet
  expect_near(axial.scroll, S);

  const SliceAxes coronal = slice_axes(SliceOrientation::Coronal);
  expect_near(coronal.right, L);
  expect_near(coronal.up, S);
  expect_near(coronal.toward_viewer, -P);  // seen from the front
  expect_near(coronal.scroll, -P);

  const SliceAxes sagittal = slice_axes(SliceOrientation::Sagittal);
  expect_near(sagittal.right, P);  // nose on the left of the screen
  expect_near(sagittal.up, S);
  expect_near(sagittal.toward_viewer, L);  // seen from the patient's left
  expect_near(sagittal.scroll, -L);
}

TEST(SliceAxes, ScreenEdgesCarryTheAnatomicalLetters) {
  const SliceAxes axial = slice_axes(SliceOrientation::Axial);
  EXPECT_EQ(anatomical_letter(axial.up), 'A');
  EXPECT_EQ(anatomical_letter(-axial.right), 'R');
  const SliceAxes sagittal = slice_axes(SliceOrientation::Sagittal);
  EXPECT_EQ(anatomical_letter(-sagittal.right), 'A');
  EXPECT_EQ(anatomical_letter(sagittal.up), 'S');
  EXPECT_EQ(anatomical_letter(Eigen::Vector3d(0.2, -0.1, -0.9)), 'I');
}

TEST(SliceTitle, ShowsTheLpsCoordinateAcrossTheSlice) {
  const Eigen::Vector3d point(127.04, -33.26, 5.0);
  EXPECT_EQ(slice_title(SliceOrientation::Sagittal, point), "Sagittal  LPS x = 127.0 mm");
  EXPECT_EQ(slice_title(SliceOrientation::Coronal, point), "Coronal  LPS y = -33.3 mm");
  EXPECT_EQ(slice_title(SliceOrientation::Axial, point), "Axial  LPS z = 5.0 mm");
  for (SliceOrientation orientation : all_slice_orientations)
    EXPECT_NEAR(std::abs(slice_axes(orientation).toward_viewer[lps_axis_across(orientation)]), 1.0,
                1e-12);
}

TEST(SliceStep, IsTheVoxelSpacingAlongTheNormalWhateverTheStorageOrder) {
  const Volume volume = lsa_volume();
  EXPECT_NEAR(slice_step(volume, slice_axes(SliceOrientation::Axial).scroll), 1.5, 1e-12);
  EXPECT_NEAR(slice_step(volume, slice_axes(SliceOrientation::Coronal).scroll), 2.0, 1e-12);
  EXPECT_NEAR(slice_step(volume, slice_axes(SliceOrientation::Sagittal).scroll), 1.0, 1e-12);
}

TEST(SliceStep, ProjectsObliqueAxesOnTheNormal) {
  Volume volume = lsa_volume();
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(M_PI / 6, L).toRotationMatrix();
  volume.voxel_to_lps.topLeftCorner<3, 3>() = tilt * volume.voxel_to_lps.topLeftCorner<3, 3>();
  // The j axis (1.5 mm, superior) is tilted by 30 degrees: slices are 1.5 cos(30) apart.
  EXPECT_NEAR(slice_step(volume, S), 1.5 * std::cos(M_PI / 6), 1e-12);
}

TEST(SliceGrid, CoversTheVolumeAtTheSmallestSpacingOnThePlaneThroughThePoint) {
  const Volume volume = lsa_volume();
  const Eigen::Vector3d point(3, -7, 11);
  for (SliceOrientation orientation : all_slice_orientations) {
    const SliceGrid grid = slice_grid(volume, orientation, point);
    const SliceAxes axes = slice_axes(orientation);
    EXPECT_DOUBLE_EQ(grid.spacing, 1.0);
    // The plane passes through the point.
    const Eigen::Vector3d origin = grid.plane_to_lps.col(3).head<3>();
    EXPECT_NEAR(axes.toward_viewer.dot(point - origin), 0.0, 1e-12);
    // Every corner of the volume's voxels projects inside the grid.
    for (const Eigen::Vector3d& corner : volume_corners(volume, 0.5)) {
      const double u = axes.right.dot(corner), v = axes.up.dot(corner);
      EXPECT_GE(u, grid.uv_origin.x() - 1e-9);
      EXPECT_LE(u, grid.uv_origin.x() + grid.spacing * (grid.columns - 1) + 1e-9);
      EXPECT_GE(v, grid.uv_origin.y() - 1e-9);
      EXPECT_LE(v, grid.uv_origin.y() + grid.spacing * (grid.rows - 1) + 1e-9);
    }
  }
  // Axial: the voxels span 128 x 1 mm from left to right and 62 x 2 mm from front to back.
  const SliceGrid axial = slice_grid(volume, SliceOrientation::Axial, point);
  EXPECT_EQ(axial.columns, 129);
  EXPECT_EQ(axial.rows, 125);
}

TEST(SliceGrid, MapsPixelsToLpsThroughThePlaneAxes) {
  const Volume volume = lsa_volume();
  const Eigen::Vector3d point = volume_centre(volume);
  const SliceGrid grid = slice_grid(volume, SliceOrientation::Sagittal, point);
  const Eigen::Vector4d pixel(grid.uv_origin.x() + 5 * grid.spacing,
                              grid.uv_origin.y() + 7 * grid.spacing, 0, 1);
  const Eigen::Vector3d lps = (grid.plane_to_lps * pixel).head<3>();
  EXPECT_NEAR(lps.x(), point.x(), 1e-12);                 // sagittal plane: fixed x
  EXPECT_NEAR(lps.y(), grid.uv_origin.x() + 5.0, 1e-12);  // right = +y
  EXPECT_NEAR(lps.z(), grid.uv_origin.y() + 7.0, 1e-12);  // up = +z
}

TEST(ClampToVolume, KeepsTheSliceInsideTheVolume) {
  const Volume volume = lsa_volume();
  const Eigen::Vector3d outside(0, 0, 1000);
  const Eigen::Vector3d clamped = clamp_to_volume_along(volume, outside, S);
  EXPECT_NEAR(clamped.z(), -70 + 127 * 1.5, 1e-9);
  EXPECT_NEAR(clamped.x(), 0, 1e-12);
}

TEST(SliceGrid, RejectsAnEmptyVolume) {
  EXPECT_THROW(slice_grid(Volume{}, SliceOrientation::Axial, Eigen::Vector3d::Zero()),
               std::invalid_argument);
}

}  // namespace
}  // namespace pf
