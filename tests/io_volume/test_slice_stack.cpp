// Slice stacking on synthetic positions, where the right answer is known exactly.
#include "io/volume/slice_stack.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace pf {
namespace {

const Eigen::Vector3d kRow(1, 0, 0), kColumn(0, 1, 0);

TEST(SliceStack, EvenSlicesInAnyOrderGiveAnExactGridWithoutWarning) {
  const std::vector<Eigen::Vector3d> positions = {{5, 6, 10}, {5, 6, 4}, {5, 6, 7}};
  const SliceStack stack = stack_slices(positions, kRow, kColumn, {0.5, 0.75});
  EXPECT_EQ(stack.order, (std::vector<std::size_t>{1, 2, 0}));
  EXPECT_FALSE(stack.irregular());
  EXPECT_NEAR(stack.max_position_error_mm, 0.0, 1e-12);
  Eigen::Matrix4d expected;
  expected << 0.5, 0, 0, 5,  //
      0, 0.75, 0, 6,         //
      0, 0, 3, 4,            //
      0, 0, 0, 1;
  EXPECT_LT((stack.voxel_to_lps - expected).cwiseAbs().maxCoeff(), 1e-12);
}

// Steps 2 and 4 along z: mean 3, the middle slice is 1 mm off the grid; first slice exact.
TEST(SliceStack, UnevenSlicesUseTheMeanStepAndReportTheError) {
  const std::vector<Eigen::Vector3d> positions = {{0, 0, 0}, {0, 0, 2}, {0, 0, 6}};
  const SliceStack stack = stack_slices(positions, kRow, kColumn, {1, 1});
  EXPECT_TRUE(stack.irregular());
  EXPECT_DOUBLE_EQ(stack.min_step_mm, 2.0);
  EXPECT_DOUBLE_EQ(stack.max_step_mm, 4.0);
  EXPECT_DOUBLE_EQ(stack.mean_step_mm, 3.0);
  EXPECT_NEAR(stack.max_position_error_mm, 1.0, 1e-12);
  EXPECT_EQ((stack.voxel_to_lps.topRightCorner<3, 1>().norm()), 0.0);
  const std::string warning = stack.irregular_spacing_warning();
  EXPECT_NE(warning.find("2.000 to 4.000 mm"), std::string::npos) << warning;
  EXPECT_NE(warning.find("up to 1.000 mm"), std::string::npos) << warning;
}

// Slices shifted in-plane by 1 mm per slice (a gantry tilt): even steps, yet off the grid.
TEST(SliceStack, InPlaneShiftsAreReportedAsPositionError) {
  const std::vector<Eigen::Vector3d> positions = {{0, 0, 0}, {0, 1, 5}, {0, 2, 10}};
  const SliceStack stack = stack_slices(positions, kRow, kColumn, {1, 1});
  EXPECT_TRUE(stack.irregular());
  EXPECT_NEAR(stack.max_position_error_mm, 2.0, 1e-12);
  EXPECT_NE(stack.irregular_spacing_warning().find("tilt"), std::string::npos);
}

// Row x column is the slice normal: here row = y, column = z, normal = x.
TEST(SliceStack, SortsAlongTheNormalOfAnyOrientation) {
  const std::vector<Eigen::Vector3d> positions = {{-3, 0, 0}, {-9, 0, 0}, {-6, 0, 0}};
  const SliceStack stack = stack_slices(positions, {0, 1, 0}, {0, 0, 1}, {1, 1});
  EXPECT_EQ(stack.order, (std::vector<std::size_t>{1, 2, 0}));
  EXPECT_LT((stack.voxel_to_lps.col(2).head<3>() - Eigen::Vector3d(3, 0, 0)).norm(), 1e-12);
}

TEST(SliceStack, CoincidentSlicesAreRefused) {
  EXPECT_THROW(stack_slices({{0, 0, 0}, {0, 0, 0}}, kRow, kColumn, {1, 1}), std::invalid_argument);
}

TEST(SliceStack, NonOrthogonalOrientationIsRefused) {
  EXPECT_THROW(stack_slices({{0, 0, 0}}, kRow, {0.5, 0.866, 0}, {1, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace pf
