#include "core/types/volume.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pf {

Eigen::Matrix4d voxel_to_lps_matrix(const Eigen::Vector3d& origin, const Eigen::Vector3d& spacing,
                                    const Eigen::Matrix3d& direction) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = direction * spacing.asDiagonal();
  m.topRightCorner<3, 1>() = origin;
  return m;
}

Eigen::Vector3d Volume::spacing() const {
  return voxel_to_lps.topLeftCorner<3, 3>().colwise().norm();
}

Eigen::Vector3d Volume::origin() const { return voxel_to_lps.topRightCorner<3, 1>(); }

Eigen::Matrix3d Volume::direction() const {
  return voxel_to_lps.topLeftCorner<3, 3>() * spacing().cwiseInverse().asDiagonal();
}

Eigen::Vector3d Volume::lps_of_voxel(const Eigen::Vector3d& ijk) const {
  return voxel_to_lps.topLeftCorner<3, 3>() * ijk + origin();
}

Eigen::Vector3d Volume::voxel_of_lps(const Eigen::Vector3d& lps) const {
  return voxel_to_lps.topLeftCorner<3, 3>().inverse() * (lps - origin());
}

bool Volume::contains_index(int i, int j, int k) const {
  return i >= 0 && j >= 0 && k >= 0 && i < size[0] && j < size[1] && k < size[2];
}

float Volume::sample(const Eigen::Vector3d& ijk, float outside) const {
  const Eigen::Vector3d floor = ijk.array().floor();
  const int i0 = static_cast<int>(floor.x()), j0 = static_cast<int>(floor.y()),
            k0 = static_cast<int>(floor.z());
  const Eigen::Vector3d f = ijk - floor;
  double value = 0.0;
  double weight_inside = 0.0;
  for (int c = 0; c < 8; ++c) {
    const int i = i0 + (c & 1), j = j0 + ((c >> 1) & 1), k = k0 + ((c >> 2) & 1);
    const double w = ((c & 1) ? f.x() : 1 - f.x()) * (((c >> 1) & 1) ? f.y() : 1 - f.y()) *
                     (((c >> 2) & 1) ? f.z() : 1 - f.z());
    if (w == 0.0) continue;
    if (!contains_index(i, j, k)) return outside;
    value += w * at(i, j, k);
    weight_inside += w;
  }
  return weight_inside > 0 ? static_cast<float>(value / weight_inside) : outside;
}

std::array<float, 2> Volume::value_range() const {
  if (voxels.empty()) return {0.0f, 0.0f};
  const auto [lo, hi] = std::minmax_element(voxels.begin(), voxels.end());
  return {*lo, *hi};
}

}  // namespace pf
