#include "core/imaging/binary_mask.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

namespace pf {

namespace {

// Breadth-first flood over the voxels for which `passable` holds, from the given seeds: marks
// them with `label` in `labels` (0 = not reached) and returns how many it marked.
template <typename Passable>
long flood(const std::array<int, 3>& size, const std::vector<std::size_t>& seeds, Passable passable,
           std::vector<int>& labels, int label) {
  std::deque<std::size_t> queue;
  long marked = 0;
  auto visit = [&](std::size_t w) {
    if (labels[w] == 0 && passable(w)) {
      labels[w] = label;
      ++marked;
      queue.push_back(w);
    }
  };
  for (std::size_t s : seeds) visit(s);
  const std::size_t nx = size[0], nxy = static_cast<std::size_t>(size[0]) * size[1];
  while (!queue.empty()) {
    const std::size_t v = queue.front();
    queue.pop_front();
    const int i = static_cast<int>(v % nx), j = static_cast<int>((v / nx) % size[1]),
              k = static_cast<int>(v / nxy);
    if (i > 0) visit(v - 1);
    if (i + 1 < size[0]) visit(v + 1);
    if (j > 0) visit(v - nx);
    if (j + 1 < size[1]) visit(v + nx);
    if (k > 0) visit(v - nxy);
    if (k + 1 < size[2]) visit(v + nxy);
  }
  return marked;
}

}  // namespace

long BinaryMask::count() const {
  return static_cast<long>(std::count(inside.begin(), inside.end(), 1));
}

double BinaryMask::voxel_volume() const {
  return std::abs(voxel_to_lps.topLeftCorner<3, 3>().determinant());
}

Eigen::Vector3d BinaryMask::centroid_lps() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  long n = 0;
  std::size_t v = 0;
  for (int k = 0; k < size[2]; ++k) {
    for (int j = 0; j < size[1]; ++j) {
      for (int i = 0; i < size[0]; ++i, ++v) {
        if (!inside[v]) continue;
        sum += Eigen::Vector3d(i, j, k);
        ++n;
      }
    }
  }
  if (n == 0) throw std::invalid_argument("the mask is empty: it has no centroid");
  const Eigen::Vector3d mean_index = sum / static_cast<double>(n);
  return voxel_to_lps.topLeftCorner<3, 3>() * mean_index + voxel_to_lps.topRightCorner<3, 1>();
}

BinaryMask threshold_above(const Volume& volume, float threshold) {
  BinaryMask mask{volume.size, std::vector<std::uint8_t>(volume.voxels.size()),
                  volume.voxel_to_lps};
  std::transform(volume.voxels.begin(), volume.voxels.end(), mask.inside.begin(),
                 [threshold](float value) { return static_cast<std::uint8_t>(value > threshold); });
  return mask;
}

BinaryMask largest_component(const BinaryMask& mask) {
  std::vector<int> labels(mask.inside.size(), 0);
  const auto is_inside = [&](std::size_t w) { return mask.inside[w] != 0; };
  int next_label = 0, best_label = 0;
  long best_size = 0;
  for (std::size_t v = 0; v < mask.inside.size(); ++v) {
    if (!mask.inside[v] || labels[v] != 0) continue;
    const long size = flood(mask.size, {v}, is_inside, labels, ++next_label);
    if (size > best_size) {
      best_size = size;
      best_label = next_label;
    }
  }
  BinaryMask result = mask;
  for (std::size_t w = 0; w < labels.size(); ++w) {
    result.inside[w] = static_cast<std::uint8_t>(best_label != 0 && labels[w] == best_label);
  }
  return result;
}

BinaryMask fill_cavities(const BinaryMask& mask) {
  std::vector<std::size_t> border;
  std::size_t v = 0;
  for (int k = 0; k < mask.size[2]; ++k) {
    for (int j = 0; j < mask.size[1]; ++j) {
      for (int i = 0; i < mask.size[0]; ++i, ++v) {
        if (i == 0 || j == 0 || k == 0 || i + 1 == mask.size[0] || j + 1 == mask.size[1] ||
            k + 1 == mask.size[2]) {
          border.push_back(v);
        }
      }
    }
  }
  std::vector<int> outside(mask.inside.size(), 0);
  flood(
      mask.size, border, [&](std::size_t w) { return mask.inside[w] == 0; }, outside, 1);
  BinaryMask result = mask;
  for (std::size_t w = 0; w < result.inside.size(); ++w) {
    result.inside[w] = static_cast<std::uint8_t>(outside[w] == 0);
  }
  return result;
}

Volume to_volume(const BinaryMask& mask) {
  Volume volume;
  volume.size = mask.size;
  volume.voxel_to_lps = mask.voxel_to_lps;
  volume.voxels.assign(mask.inside.begin(), mask.inside.end());
  volume.pixel_type = "uint8";
  return volume;
}

FieldOfView::FieldOfView(const BinaryMask& mask)
    : lps_to_voxel_(mask.voxel_to_lps.inverse()), size_(mask.size) {}

bool FieldOfView::contains(const Eigen::Vector3d& lps) const {
  const Eigen::Vector3d ijk = (lps_to_voxel_ * lps.homogeneous()).head<3>();
  constexpr double kOnBorder = 1e-6;
  for (int axis = 0; axis < 3; ++axis) {
    if (ijk[axis] <= -0.5 + kOnBorder || ijk[axis] >= size_[axis] - 0.5 - kOnBorder) return false;
  }
  return true;
}

}  // namespace pf
