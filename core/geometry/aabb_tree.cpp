#include "core/geometry/aabb_tree.h"

#include <algorithm>
#include <numeric>

namespace pf {

namespace {
constexpr int kLeafSize = 4;
}

AabbTree::AabbTree(std::vector<Eigen::AlignedBox3d> boxes)
    : boxes_(std::move(boxes)), order_(boxes_.size()) {
  std::iota(order_.begin(), order_.end(), 0);
  if (!boxes_.empty()) {
    nodes_.reserve(2 * boxes_.size() / kLeafSize + 2);
    build(0, static_cast<int>(order_.size()));
  }
}

int AabbTree::build(int begin, int end) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::AlignedBox3d box;
  Eigen::AlignedBox3d centres;
  for (int i = begin; i < end; ++i) {
    box.extend(boxes_[order_[i]]);
    centres.extend(boxes_[order_[i]].center());
  }
  nodes_[index].box = box;
  if (end - begin <= kLeafSize) {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  // Median split of the box centres along their widest axis.
  Eigen::Index axis = 0;
  centres.sizes().maxCoeff(&axis);
  const int middle = begin + (end - begin) / 2;
  std::nth_element(
      order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
      [&](int a, int b) { return boxes_[a].center()[axis] < boxes_[b].center()[axis]; });
  const int left = build(begin, middle);
  const int right = build(middle, end);
  nodes_[index].first = left;
  nodes_[index].count = -1;
  nodes_[index].right = right;
  return index;
}

}  // namespace pf
