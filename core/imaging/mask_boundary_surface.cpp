#include "core/imaging/mask_boundary_surface.h"

#include <Eigen/LU>

#include <unordered_map>
#include <vector>

namespace pf {

Mesh mask_boundary_surface(const BinaryMask& mask) {
  const std::array<int, 3>& n = mask.size;
  const auto inside = [&](int i, int j, int k) {
    if (i < 0 || j < 0 || k < 0 || i >= n[0] || j >= n[1] || k >= n[2]) return false;
    return mask.inside[static_cast<std::size_t>(i) +
                       static_cast<std::size_t>(n[0]) * (j + static_cast<std::size_t>(n[1]) * k)] !=
           0;
  };
  // Voxel (i, j, k) spans corners (i, j, k) .. (i + 1, j + 1, k + 1) at half-integer offsets.
  std::unordered_map<long long, int> corner_ids;
  std::vector<Eigen::Vector3d> corners;
  const long long stride_i = 1, stride_j = n[0] + 1LL, stride_k = stride_j * (n[1] + 1LL);
  const auto corner = [&](int i, int j, int k) {
    const long long key = i * stride_i + j * stride_j + k * stride_k;
    const auto [it, added] = corner_ids.try_emplace(key, static_cast<int>(corners.size()));
    if (added) {
      const Eigen::Vector4d ijk(i - 0.5, j - 0.5, k - 0.5, 1.0);
      corners.push_back((mask.voxel_to_lps * ijk).head<3>());
    }
    return it->second;
  };
  std::vector<Eigen::Vector3i> faces;
  // A face's four corners in the order that faces +axis in index space; flipped for -axis and,
  // at the end, for a left-handed grid matrix.
  const auto add_face = [&](int axis, int i, int j, int k, bool positive) {
    Eigen::Vector3i base(i, j, k);
    if (positive) base[axis] += 1;
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    Eigen::Vector3i c1 = base, c2 = base, c3 = base;
    c1[u] += 1;
    c2[u] += 1;
    c2[v] += 1;
    c3[v] += 1;
    int q[4] = {corner(base[0], base[1], base[2]), corner(c1[0], c1[1], c1[2]),
                corner(c2[0], c2[1], c2[2]), corner(c3[0], c3[1], c3[2])};
    if (!positive) std::swap(q[1], q[3]);
    faces.emplace_back(q[0], q[1], q[2]);
    faces.emplace_back(q[0], q[2], q[3]);
  };
  for (int k = 0; k < n[2]; ++k) {
    for (int j = 0; j < n[1]; ++j) {
      for (int i = 0; i < n[0]; ++i) {
        if (!inside(i, j, k)) continue;
        const int ijk[3] = {i, j, k};
        for (int axis = 0; axis < 3; ++axis) {
          for (const int step : {-1, 1}) {
            int neighbour[3] = {ijk[0], ijk[1], ijk[2]};
            neighbour[axis] += step;
            if (!inside(neighbour[0], neighbour[1], neighbour[2]))
              add_face(axis, i, j, k, step > 0);
          }
        }
      }
    }
  }
  Mesh surface;
  surface.vertices.resize(static_cast<Eigen::Index>(corners.size()), 3);
  for (std::size_t c = 0; c < corners.size(); ++c) surface.vertices.row(c) = corners[c].transpose();
  surface.triangles.resize(static_cast<Eigen::Index>(faces.size()), 3);
  const bool left_handed = mask.voxel_to_lps.topLeftCorner<3, 3>().determinant() < 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    surface.triangles.row(f) = faces[f].transpose();
    if (left_handed) std::swap(surface.triangles(f, 1), surface.triangles(f, 2));
  }
  return surface;
}

}  // namespace pf
