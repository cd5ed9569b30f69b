// Where the outlines of a binary slice run: a rectangle's one closed contour through the
// mid-points between inside and outside pixels (its corners cut by the 0.5 level), and the
// areas a ring's outer and inner outlines enclose. (Counts of outlines, diagonal neighbours,
// empty slices and bad sizes: test_boundary_sampling.cpp.)
#include "core/imaging/slice_contours.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace pf {
namespace {

struct Image {
  int width, height;
  std::vector<std::uint8_t> pixels;
  Image(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, 0) {}
  void fill(int x0, int y0, int x1, int y1, std::uint8_t value = 1) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) pixels[static_cast<std::size_t>(y) * width + x] = value;
  }
  std::vector<Contour2d> contours() const { return binary_contours(pixels, width, height); }
};

double enclosed_area(const Contour2d& c) {
  double twice = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Eigen::Vector2d& a = c[i];
    const Eigen::Vector2d& b = c[(i + 1) % c.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return std::abs(twice) / 2;
}

// Pixels x = 2..5, y = 2..4: the 4 x 3 pixel rectangle whose 0.5-level outline is the box
// [1.5, 5.5] x [1.5, 4.5] with each corner cut by a triangle of legs 0.5.
TEST(SliceContourGeometry, ARectangleHasOneOutlineBetweenItsPixelsAndTheOutside) {
  Image image(10, 8);
  image.fill(2, 2, 5, 4);
  const std::vector<Contour2d> contours = image.contours();
  ASSERT_EQ(contours.size(), 1u);
  for (const Eigen::Vector2d& p : contours[0]) {
    EXPECT_GE(p.x(), 1.5);
    EXPECT_LE(p.x(), 5.5);
    EXPECT_GE(p.y(), 1.5);
    EXPECT_LE(p.y(), 4.5);
    const bool on_side = p.x() == 1.5 || p.x() == 5.5 || p.y() == 1.5 || p.y() == 4.5;
    EXPECT_TRUE(on_side) << p.transpose();
  }
  EXPECT_NEAR(enclosed_area(contours[0]), 12.0 - 4 * 0.125, 1e-12);
}

TEST(SliceContourGeometry, ARingsOutlinesEncloseItAndItsHole) {
  Image image(12, 12);
  image.fill(2, 2, 9, 9);
  image.fill(5, 5, 6, 6, 0);
  const std::vector<Contour2d> contours = image.contours();
  ASSERT_EQ(contours.size(), 2u);
  std::vector<double> areas{enclosed_area(contours[0]), enclosed_area(contours[1])};
  std::sort(areas.begin(), areas.end());
  // The hole's outline runs through the mid-points around its 2 x 2 outside pixels.
  EXPECT_NEAR(areas[0], 4.0 - 4 * 0.125, 1e-12);
  EXPECT_NEAR(areas[1], 64.0 - 4 * 0.125, 1e-12);
}

}  // namespace
}  // namespace pf
