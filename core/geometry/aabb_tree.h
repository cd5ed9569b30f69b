#pragma once
// A bounding-volume hierarchy over axis-aligned boxes (tets, triangles): which boxes contain a
// point, and which primitive is nearest to a point by branch and bound. Eigen only.
#include <Eigen/Geometry>

#include <limits>
#include <utility>
#include <vector>

namespace pf {

class AabbTree {
 public:
  explicit AabbTree(std::vector<Eigen::AlignedBox3d> boxes);

  // Calls visit(i) for every primitive i whose box contains p.
  template <class Visit>
  void for_each_containing(const Eigen::Vector3d& p, Visit&& visit) const;

  // The primitive nearest to p and its squared distance, given squared_distance(i) from p to
  // primitive i; (-1, infinity) for an empty tree.
  template <class SquaredDistance>
  std::pair<int, double> nearest(const Eigen::Vector3d& p,
                                 SquaredDistance&& squared_distance) const;

 private:
  struct Node {
    Eigen::AlignedBox3d box;
    int first = 0;  // leaf: range of order_; inner: first = left child, count = -1
    int count = 0;
    int right = -1;
  };
  int build(int begin, int end);

  std::vector<Eigen::AlignedBox3d> boxes_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

template <class Visit>
void AabbTree::for_each_containing(const Eigen::Vector3d& p, Visit&& visit) const {
  if (nodes_.empty()) return;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if (!node.box.contains(p)) continue;
    if (node.count < 0) {
      stack.push_back(node.first);
      stack.push_back(node.right);
      continue;
    }
    for (int i = node.first; i < node.first + node.count; ++i) {
      if (boxes_[order_[i]].contains(p)) visit(order_[i]);
    }
  }
}

template <class SquaredDistance>
std::pair<int, double> AabbTree::nearest(const Eigen::Vector3d& p,
                                         SquaredDistance&& squared_distance) const {
  int best = -1;
  double best_sq = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return {best, best_sq};
  std::vector<std::pair<double, int>> stack{{nodes_[0].box.squaredExteriorDistance(p), 0}};
  while (!stack.empty()) {
    const auto [bound_sq, index] = stack.back();
    stack.pop_back();
    if (bound_sq >= best_sq) continue;
    const Node& node = nodes_[index];
    if (node.count < 0) {
      const double left_sq = nodes_[node.first].box.squaredExteriorDistance(p);
      const double right_sq = nodes_[node.right].box.squaredExteriorDistance(p);
      // The nearer child goes on top so that it tightens best_sq first.
      if (left_sq < right_sq) {
        stack.emplace_back(right_sq, node.right);
        stack.emplace_back(left_sq, node.first);
      } else {
        stack.emplace_back(left_sq, node.first);
        stack.emplace_back(right_sq, node.right);
      }
      continue;
    }
    for (int i = node.first; i < node.first + node.count; ++i) {
      const int primitive = order_[i];
      if (boxes_[primitive].squaredExteriorDistance(p) >= best_sq) continue;
      const double d_sq = squared_distance(primitive);
      if (d_sq < best_sq) {
        best_sq = d_sq;
        best = primitive;
      }
    }
  }
  return {best, best_sq};
}

}  // namespace pf
