// Clinician-like marker layouts on masks whose boundary is known exactly.
#include "core/imaging/mask_boundary_surface.h"
#include "core/imaging/surface_voxelization.h"
#include "tests/baselines/marker_layouts.h"
#include "tests/baselines/surface_projection.h"
#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <stdexcept>

namespace {

using pf::BinaryMask;
using pf::baselines::MarkerPlacement;

// An ellipsoid with half-axes 30 x 18 x 12 mm on a grid of 1.5 x 1 x 2 mm voxels.
pf::Mesh ellipsoid(double scale = 1.0) {
  pf::Mesh surface = pf::test::icosphere(4, 1.0);
  surface.vertices = surface.vertices * Eigen::DiagonalMatrix<double, 3>(30, 18, 12) * scale;
  return surface;
}

BinaryMask ellipsoid_mask() {
  Eigen::Matrix4d grid = Eigen::Matrix4d::Identity();
  grid.diagonal().head<3>() = Eigen::Vector3d(1.5, 1.0, 2.0);
  grid.topRightCorner<3, 1>() = Eigen::Vector3d(-36.7, -24.3, -17.1);
  const pf::Mesh surface = ellipsoid();
  return pf::voxelize_surface(surface.vertices, surface.triangles, {50, 50, 18}, grid);
}

double distance_to_boundary(const BinaryMask& mask, const Eigen::Vector3d& p) {
  const pf::Mesh boundary = pf::mask_boundary_surface(mask);
  return pf::baselines::SurfaceProjection(boundary.vertices, boundary.triangles)
      .nearest(p)
      .distance;
}

TEST(MarkerLayouts, SliceMarkersLieOnVoxelFacesOrAtBoundaryVoxelCentres) {
  const BinaryMask mask = ellipsoid_mask();
  pf::baselines::SliceLayout layout;
  layout.slice_spacing_mm = 6.0;
  const std::vector<Eigen::Vector3d> faces = pf::baselines::slice_contour_markers(mask, layout);
  // 10 slices across x (every 4th), 6 across y, 5 across z: about 10 points on each.
  EXPECT_GE(faces.size(), 150u);
  EXPECT_LE(faces.size(), 210u);
  const pf::Mesh boundary = pf::mask_boundary_surface(mask);
  const pf::baselines::SurfaceProjection on_boundary(boundary.vertices, boundary.triangles);
  for (const Eigen::Vector3d& p : faces) EXPECT_LT(on_boundary.nearest(p).distance, 1e-9);

  layout.placement = MarkerPlacement::voxel_centres;
  const std::vector<Eigen::Vector3d> centres = pf::baselines::slice_contour_markers(mask, layout);
  ASSERT_EQ(centres.size(), faces.size());
  const Eigen::Matrix4d lps_to_voxel = mask.voxel_to_lps.inverse();
  for (std::size_t k = 0; k < centres.size(); ++k) {
    const Eigen::Vector3d ijk = (lps_to_voxel * centres[k].homogeneous()).head<3>();
    EXPECT_LT((ijk - ijk.array().round().matrix()).norm(), 1e-9);  // a voxel centre
    const Eigen::Vector3i v = ijk.array().round().cast<int>();
    EXPECT_TRUE(mask.inside[v[0] + 50 * (v[1] + 50 * v[2])]);
    // Half a voxel inwards from its face marker (0.5-1 mm here).
    EXPECT_GE((centres[k] - faces[k]).norm(), 0.5 - 1e-9);
    EXPECT_LE((centres[k] - faces[k]).norm(), 1.0 + 1e-9);
  }
}

TEST(MarkerLayouts, FixedSeedsGiveFixedLayouts) {
  const BinaryMask mask = ellipsoid_mask();
  pf::baselines::SliceLayout layout;
  const auto first = pf::baselines::slice_contour_markers(mask, layout);
  EXPECT_TRUE(first == pf::baselines::slice_contour_markers(mask, layout));
  layout.seed = 2;
  EXPECT_FALSE(first == pf::baselines::slice_contour_markers(mask, layout));
  const auto sparse = pf::baselines::sparse_subset(first, 50, 7);
  ASSERT_EQ(sparse.size(), 50u);
  EXPECT_TRUE(sparse == pf::baselines::sparse_subset(first, 50, 7));
  for (const Eigen::Vector3d& p : sparse)
    EXPECT_TRUE(std::find(first.begin(), first.end(), p) != first.end());
  EXPECT_THROW(pf::baselines::slice_contour_markers(BinaryMask{}, layout), std::invalid_argument);
}

// The poles of a smaller, turned ellipsoid template pair with the mask's poles along the same
// axes: 30, 18 and 12 mm from the centre, on the voxel faces (or at the last voxel centre).
TEST(MarkerLayouts, PrincipalAxisLandmarksPairPolesAlongTheSameAxes) {
  const BinaryMask mask = ellipsoid_mask();
  pf::Mesh turned = ellipsoid(0.8);
  turned.vertices =
      turned.vertices *
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix().transpose();
  const double half_axes[3] = {30, 18, 12};
  for (const MarkerPlacement placement :
       {MarkerPlacement::voxel_faces, MarkerPlacement::voxel_centres}) {
    const std::vector<pf::MarkerPair> landmarks =
        pf::baselines::principal_axis_landmarks(turned, mask, placement);
    ASSERT_EQ(landmarks.size(), 6u);
    for (int k = 0; k < 6; ++k) {
      const int axis = k / 2;
      EXPECT_NEAR(landmarks[k].template_point.norm(), 0.8 * half_axes[axis], 0.1);
      const Eigen::Vector3d target = landmarks[k].target;
      EXPECT_NEAR(std::abs(target[axis]), half_axes[axis], 2.0);
      EXPECT_GT(target[axis] * landmarks[k].template_point[axis], 0.0);  // the same pole
      if (placement == MarkerPlacement::voxel_faces) {
        EXPECT_LT(distance_to_boundary(mask, target), 1e-6);
      }
    }
  }
}

// A scan that ends inside the organ: no marker on the crop (the grid's border), and the pole
// the crop cuts off is left out.
TEST(MarkerLayouts, NoMarkersWhereTheScanCutsTheOrgan) {
  BinaryMask cut = ellipsoid_mask();
  cut.size[2] = 9;  // z up to -0.1 mm: the +z half of the ellipsoid is gone
  cut.inside.resize(50 * 50 * 9);
  const pf::FieldOfView field_of_view(cut);
  const auto markers = pf::baselines::slice_contour_markers(cut, pf::baselines::SliceLayout{});
  ASSERT_GT(markers.size(), 50u);
  for (const Eigen::Vector3d& p : markers) EXPECT_TRUE(field_of_view.contains(p));
  const auto landmarks =
      pf::baselines::principal_axis_landmarks(ellipsoid(0.8), cut, MarkerPlacement::voxel_faces);
  ASSERT_EQ(landmarks.size(), 5u);
  for (const pf::MarkerPair& l : landmarks) EXPECT_LT(l.target.z(), -0.1 - 1e-9);
  EXPECT_LT(landmarks.back().target.z(), -10.0);  // the -z pole stays
}

// Scan and markers move together: a rigidly moved grid gives the same markers, moved.
TEST(MarkerLayouts, ARigidlyMovedScanGivesTheMovedLayout) {
  const BinaryMask mask = ellipsoid_mask();
  Eigen::Isometry3d motion = Eigen::Translation3d(31, -12, 7) *
                             Eigen::AngleAxisd(0.35, Eigen::Vector3d(2, -1, 1).normalized());
  BinaryMask moved = mask;
  moved.voxel_to_lps = motion.matrix() * mask.voxel_to_lps;
  for (const MarkerPlacement placement :
       {MarkerPlacement::voxel_faces, MarkerPlacement::voxel_centres}) {
    pf::baselines::SliceLayout layout;
    layout.placement = placement;
    const auto markers = pf::baselines::slice_contour_markers(mask, layout);
    const auto moved_markers = pf::baselines::slice_contour_markers(moved, layout);
    ASSERT_EQ(markers.size(), moved_markers.size());
    for (std::size_t k = 0; k < markers.size(); ++k)
      EXPECT_LT((motion * markers[k] - moved_markers[k]).norm(), 1e-9);
    const auto landmarks = pf::baselines::principal_axis_landmarks(ellipsoid(0.8), mask, placement);
    const auto moved_landmarks =
        pf::baselines::principal_axis_landmarks(ellipsoid(0.8), moved, placement);
    for (std::size_t k = 0; k < landmarks.size(); ++k)
      EXPECT_LT((motion * landmarks[k].target - moved_landmarks[k].target).norm(), 1e-6);
  }
}

}  // namespace
