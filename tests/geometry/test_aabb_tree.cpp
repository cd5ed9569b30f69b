// The bounding-volume hierarchy behind point location and nearest-primitive queries: on random
// boxes it finds exactly the boxes a brute-force scan finds, and the nearest primitive by
// branch and bound is the brute-force nearest.
#include "core/geometry/aabb_tree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace pf {
namespace {

// Random boxes of 0.5-5 mm around centres in a 100 mm cube.
std::vector<Eigen::AlignedBox3d> random_boxes(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> centre(0.0, 100.0), half(0.25, 2.5);
  std::vector<Eigen::AlignedBox3d> boxes;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d c(centre(rng), centre(rng), centre(rng));
    const Eigen::Vector3d h(half(rng), half(rng), half(rng));
    boxes.emplace_back(c - h, c + h);
  }
  return boxes;
}

std::vector<Eigen::Vector3d> random_points(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(-10.0, 110.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i)
    points.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
  return points;
}

TEST(AabbTree, FindsExactlyTheBoxesThatContainAPoint) {
  const std::vector<Eigen::AlignedBox3d> boxes = random_boxes(2000, 1);
  const AabbTree tree(boxes);
  int hits = 0;
  for (const Eigen::Vector3d& p : random_points(500, 2)) {
    std::vector<int> found;
    tree.for_each_containing(p, [&](int i) { found.push_back(i); });
    std::sort(found.begin(), found.end());
    std::vector<int> expected;
    for (int i = 0; i < static_cast<int>(boxes.size()); ++i)
      if (boxes[i].contains(p)) expected.push_back(i);
    EXPECT_EQ(found, expected);
    hits += static_cast<int>(found.size());
  }
  EXPECT_GT(hits, 0);  // the query points do land in boxes
}

// Primitives are points (the boxes' centres): the nearest is the brute-force nearest.
TEST(AabbTree, NearestPrimitiveIsTheBruteForceNearest) {
  std::vector<Eigen::AlignedBox3d> boxes = random_boxes(1500, 3);
  std::vector<Eigen::Vector3d> centres;
  for (Eigen::AlignedBox3d& b : boxes) {
    centres.push_back(b.center());
    b = Eigen::AlignedBox3d(b.center(), b.center());
  }
  const AabbTree tree(boxes);
  for (const Eigen::Vector3d& p : random_points(300, 4)) {
    const auto [nearest, squared] =
        tree.nearest(p, [&](int i) { return (centres[i] - p).squaredNorm(); });
    double best = INFINITY;
    for (const Eigen::Vector3d& c : centres) best = std::min(best, (c - p).squaredNorm());
    ASSERT_GE(nearest, 0);
    EXPECT_EQ(squared, best);
    EXPECT_EQ((centres[nearest] - p).squaredNorm(), best);
  }
}

TEST(AabbTree, AnEmptyTreeFindsNothing) {
  const AabbTree tree({});
  int visits = 0;
  tree.for_each_containing(Eigen::Vector3d::Zero(), [&](int) { ++visits; });
  EXPECT_EQ(visits, 0);
  const auto [nearest, squared] = tree.nearest(Eigen::Vector3d::Zero(), [](int) { return 0.0; });
  EXPECT_EQ(nearest, -1);
  EXPECT_TRUE(std::isinf(squared));
}

}  // namespace
}  // namespace pf
