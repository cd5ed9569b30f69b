// Dice and surface distances against answers worked out by hand.
#include "core/imaging/overlap_metrics.h"
#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using pf::BinaryMask;
using pf::Mesh;

// Voxels of 1 mm whose faces lie on integer coordinates (centres at half-integers), holding
// the box [low, low + side]^3.
BinaryMask box_mask(int grid, int side, const Eigen::Vector3i& low) {
  BinaryMask mask;
  mask.size = {grid, grid, grid};
  mask.voxel_to_lps = Eigen::Matrix4d::Identity();
  mask.voxel_to_lps.topRightCorner<3, 1>().setConstant(0.5);
  mask.inside.assign(static_cast<std::size_t>(grid) * grid * grid, 0);
  for (int k = low.z(); k < low.z() + side; ++k)
    for (int j = low.y(); j < low.y() + side; ++j)
      for (int i = low.x(); i < low.x() + side; ++i) mask.inside[i + grid * (j + grid * k)] = 1;
  return mask;
}

Mesh cube(double side, const Eigen::Vector3d& low) {
  Mesh box = pf::test::box_surface(Eigen::Vector3d::Constant(side), 4);
  box.vertices.rowwise() += low.transpose();
  return box;
}

// Boxes [0, L]^3 and [d, L + d] x [0, L]^2 (d < L / 2): per box, the face left behind is d
// away (L^2 d), the face inside the other box is min(d, distance to its square's edge) away
// ((L^3 - (L - 2d)^3) / 6), the four side faces are d - x away over a strip of width d
// (4 L d^2 / 2); divided by the 6 L^2 of area.
double shifted_boxes_mean(double L, double d) {
  return (L * L * d + (std::pow(L, 3) - std::pow(L - 2 * d, 3)) / 6 + 2 * L * d * d) / (6 * L * L);
}

TEST(OverlapMetrics, DiceOfShiftedBoxes) {
  const BinaryMask a = box_mask(20, 10, {2, 2, 2});
  const BinaryMask b = box_mask(20, 10, {5, 2, 2});
  EXPECT_DOUBLE_EQ(pf::dice_overlap(a, a), 1.0);
  EXPECT_DOUBLE_EQ(pf::dice_overlap(a, b), 0.7);
  EXPECT_DOUBLE_EQ(pf::dice_overlap(a, box_mask(20, 3, {15, 15, 15})), 0.0);
  EXPECT_THROW(pf::dice_overlap(a, box_mask(21, 10, {2, 2, 2})), std::invalid_argument);
  BinaryMask moved = b;
  moved.voxel_to_lps(0, 3) += 1.0;
  EXPECT_THROW(pf::dice_overlap(a, moved), std::invalid_argument);
}

TEST(OverlapMetrics, ConcentricSpheresAreTheirRadiiApart) {
  const pf::SurfaceDistances d =
      pf::surface_distances(pf::test::icosphere(4, 10.0), pf::test::icosphere(4, 12.0), 0.3);
  EXPECT_NEAR(d.mean, 2.0, 0.02);
  EXPECT_NEAR(d.p95, 2.0, 0.02);
  EXPECT_NEAR(d.max, 2.0, 0.02);
}

TEST(OverlapMetrics, ShiftedBoxSurfaces) {
  const pf::SurfaceDistances d =
      pf::surface_distances(cube(10, {0, 0, 0}), cube(10, {2, 0, 0}), 0.1);
  EXPECT_NEAR(d.mean, shifted_boxes_mean(10, 2), 0.005);  // 0.684
  EXPECT_NEAR(d.max, 2.0, 1e-9);
  EXPECT_GT(d.p95, d.mean);
  EXPECT_LE(d.p95, d.max);
}

// A mask's boundary is its voxel faces: a box surface on those faces is 0 mm away, and moved by
// 2 mm it is as far as the shifted surfaces above.
TEST(OverlapMetrics, SurfaceToMaskBoundary) {
  const BinaryMask mask = box_mask(20, 10, {3, 3, 3});
  const pf::SurfaceDistances same = pf::surface_to_mask_distances(cube(10, {3, 3, 3}), mask, 0.5);
  EXPECT_NEAR(same.mean, 0.0, 1e-9);
  EXPECT_NEAR(same.max, 0.0, 1e-9);
  const pf::SurfaceDistances moved = pf::surface_to_mask_distances(cube(10, {5, 3, 3}), mask, 0.1);
  EXPECT_NEAR(moved.mean, shifted_boxes_mean(10, 2), 0.005);
  EXPECT_NEAR(moved.max, 2.0, 1e-9);
}

// An organ cut by the scan's last slices: the mask's faces on the grid's border are where the
// scan ends. The box [3, 13]^3 on a grid that ends at z = 8 matches its cut mask inside the
// field of view, while over the whole boundary the cut face is 5 mm from the box's sides.
TEST(OverlapMetrics, InsideTheFieldOfViewTheCropFacesDoNotCount) {
  BinaryMask cut = box_mask(20, 10, {3, 3, 3});
  cut.size[2] = 8;
  cut.inside.resize(20 * 20 * 8);
  const Mesh organ = cube(10, {3, 3, 3});
  const pf::SurfaceDistances inside =
      pf::surface_to_mask_distances(organ, cut, 0.5, pf::MaskRegion::inside_field_of_view);
  EXPECT_NEAR(inside.mean, 0.0, 1e-9);
  EXPECT_NEAR(inside.max, 0.0, 1e-9);
  EXPECT_NEAR(pf::surface_to_mask_distances(organ, cut, 0.5).max, 5.0, 1e-9);
  const pf::SurfaceDistances moved = pf::surface_to_mask_distances(
      cube(10, {4, 3, 3}), cut, 0.1, pf::MaskRegion::inside_field_of_view);
  EXPECT_NEAR(moved.max, 1.0, 1e-9);
  EXPECT_THROW(pf::surface_to_mask_distances(organ, box_mask(20, 20, {0, 0, 0}), 0.5,
                                             pf::MaskRegion::inside_field_of_view),
               std::invalid_argument);
}

TEST(OverlapMetrics, BadInputsAreClearErrors) {
  const BinaryMask empty = box_mask(10, 0, {0, 0, 0});
  EXPECT_THROW(pf::surface_to_mask_distances(cube(1, {0, 0, 0}), empty, 0.5),
               std::invalid_argument);
  EXPECT_THROW(pf::surface_distances(Mesh{}, cube(1, {0, 0, 0}), 0.5), std::invalid_argument);
  EXPECT_THROW(pf::surface_distances(cube(1, {0, 0, 0}), cube(1, {0, 0, 0}), 0.0),
               std::invalid_argument);
}

}  // namespace
