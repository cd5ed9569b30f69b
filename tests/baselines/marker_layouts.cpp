#include "tests/baselines/marker_layouts.h"

#include "core/imaging/boundary_sampling.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

namespace pf::baselines {

namespace {

std::size_t voxel_index(const BinaryMask& mask, const Eigen::Vector3i& ijk) {
  return static_cast<std::size_t>(ijk[0]) +
         static_cast<std::size_t>(mask.size[0]) *
             (ijk[1] + static_cast<std::size_t>(mask.size[1]) * ijk[2]);
}

bool inside_voxel(const BinaryMask& mask, const Eigen::Vector3i& ijk) {
  for (int a = 0; a < 3; ++a)
    if (ijk[a] < 0 || ijk[a] >= mask.size[a]) return false;
  return mask.inside[voxel_index(mask, ijk)] != 0;
}

Eigen::Vector3d voxel_centre(const BinaryMask& mask, const Eigen::Vector3i& ijk) {
  return (mask.voxel_to_lps * Eigen::Vector4d(ijk[0], ijk[1], ijk[2], 1.0)).head<3>();
}

// An outline vertex lies half-way between an inside voxel centre and an outside one along one
// in-plane axis: the inside one.
Eigen::Vector3d inside_voxel_centre_at(const BinaryMask& mask, const Eigen::Matrix4d& lps_to_voxel,
                                       const Eigen::Vector3d& face_point) {
  const Eigen::Vector3d ijk = (lps_to_voxel * face_point.homogeneous()).head<3>();
  Eigen::Vector3i low = ijk.array().round().cast<int>();
  Eigen::Index half = 0;
  (ijk - low.cast<double>()).cwiseAbs().maxCoeff(&half);
  low[half] = static_cast<int>(std::floor(ijk[half]));
  Eigen::Vector3i high = low;
  ++high[half];
  return voxel_centre(mask, inside_voxel(mask, low) ? low : high);
}

}  // namespace

std::vector<Eigen::Vector3d> slice_contour_markers(const BinaryMask& mask,
                                                   const SliceLayout& layout) {
  if (!(layout.slice_spacing_mm > 0) || layout.points_per_slice < 1 ||
      !(layout.min_contour_mm >= 0))
    throw std::invalid_argument("a slice layout needs a positive spacing and points per slice");
  if (mask.count() == 0) throw std::invalid_argument("the mask is empty: it has no outlines");
  const Eigen::Matrix4d lps_to_voxel = mask.voxel_to_lps.inverse();
  const FieldOfView field_of_view(mask);
  std::mt19937 random(layout.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> markers;
  for (int axis = 0; axis < 3; ++axis) {
    const double voxel_mm = mask.voxel_to_lps.block<3, 1>(0, axis).norm();
    const int step = std::max(1, static_cast<int>(std::lround(layout.slice_spacing_mm / voxel_mm)));
    const auto [low, high] = extent_along(mask, axis);
    for (int slice = low + static_cast<int>(unit(random) * step); slice <= high; slice += step) {
      const std::vector<SliceOutline> outlines =
          slice_outlines(mask, axis, slice, layout.min_contour_mm);
      double total = 0.0;
      for (const SliceOutline& outline : outlines) total += outline.length;
      if (total <= 0.0) continue;
      // Point q at arc length (q + offset) * spacing over the outlines one after the other: the
      // outline vertex where that arc length falls.
      const double spacing = total / layout.points_per_slice;
      double next = unit(random) * spacing, along = 0.0;
      for (const SliceOutline& outline : outlines) {
        for (std::size_t p = 0; p < outline.lps.size(); ++p) {
          const double segment =
              (outline.lps[(p + 1) % outline.lps.size()] - outline.lps[p]).norm();
          const Eigen::Vector3d& vertex = outline.lps[p];
          // An outline along the grid's border is where the scan ends, not the organ.
          if (next < along + segment && field_of_view.contains(vertex)) {
            markers.push_back(layout.placement == MarkerPlacement::voxel_faces
                                  ? vertex
                                  : inside_voxel_centre_at(mask, lps_to_voxel, vertex));
            while (next < along + segment) next += spacing;
          }
          along += segment;
        }
      }
    }
  }
  return markers;
}

std::vector<Eigen::Vector3d> sparse_subset(const std::vector<Eigen::Vector3d>& markers, int count,
                                           unsigned seed) {
  std::vector<std::size_t> order(markers.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(seed));
  order.resize(std::min(order.size(), static_cast<std::size_t>(std::max(count, 0))));
  std::sort(order.begin(), order.end());
  std::vector<Eigen::Vector3d> subset;
  for (const std::size_t i : order) subset.push_back(markers[i]);
  return subset;
}

namespace {

PrincipalAxes axes_of_moments(const Eigen::Vector3d& centroid, const Eigen::Matrix3d& covariance) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  PrincipalAxes result;
  result.centroid = centroid;
  result.axes = solver.eigenvectors().rowwise().reverse();  // largest first
  return result;
}

}  // namespace

PrincipalAxes principal_axes(const BinaryMask& mask) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  long count = 0;
  for (int k = 0; k < mask.size[2]; ++k)
    for (int j = 0; j < mask.size[1]; ++j)
      for (int i = 0; i < mask.size[0]; ++i) {
        if (!inside_voxel(mask, {i, j, k})) continue;
        const Eigen::Vector3d p = voxel_centre(mask, {i, j, k});
        sum += p;
        outer += p * p.transpose();
        ++count;
      }
  if (count == 0) throw std::invalid_argument("the mask is empty: it has no principal axes");
  const Eigen::Vector3d centroid = sum / count;
  return axes_of_moments(centroid, outer / count - centroid * centroid.transpose());
}

PrincipalAxes principal_axes(const Mesh& closed_surface) {
  // Tets (0, a, b, c): volume det / 6, first moment V (a + b + c) / 4, second moment
  // V / 20 (a a^T + b b^T + c c^T + s s^T) with s = a + b + c.
  double volume = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (Eigen::Index t = 0; t < closed_surface.triangles.rows(); ++t) {
    const Eigen::Vector3d a = closed_surface.vertices.row(closed_surface.triangles(t, 0));
    const Eigen::Vector3d b = closed_surface.vertices.row(closed_surface.triangles(t, 1));
    const Eigen::Vector3d c = closed_surface.vertices.row(closed_surface.triangles(t, 2));
    const Eigen::Vector3d s = a + b + c;
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    first += v * s / 4.0;
    second +=
        v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (!(volume > 0)) throw std::invalid_argument("the surface bounds no volume (open or inverted)");
  const Eigen::Vector3d centroid = first / volume;
  return axes_of_moments(centroid, second / volume - centroid * centroid.transpose());
}

namespace {

// The last crossing of the ray origin + t direction (t > 0) with the surface.
std::optional<Eigen::Vector3d> last_surface_crossing(const Mesh& surface,
                                                     const Eigen::Vector3d& origin,
                                                     const Eigen::Vector3d& direction) {
  double best = -1.0;
  for (Eigen::Index t = 0; t < surface.triangles.rows(); ++t) {
    // Moller-Trumbore.
    const Eigen::Vector3d a = surface.vertices.row(surface.triangles(t, 0));
    const Eigen::Vector3d e1 = Eigen::Vector3d(surface.vertices.row(surface.triangles(t, 1))) - a;
    const Eigen::Vector3d e2 = Eigen::Vector3d(surface.vertices.row(surface.triangles(t, 2))) - a;
    const Eigen::Vector3d h = direction.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-14) continue;
    const Eigen::Vector3d s = origin - a;
    const double u = s.dot(h) / det;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = direction.dot(q) / det;
    if (u < 0 || v < 0 || u + v > 1) continue;
    best = std::max(best, e2.dot(q) / det);
  }
  if (best <= 0) return std::nullopt;
  return origin + best * direction;
}

// The last point where the ray leaves the mask (bisected to round-off onto the voxel face),
// or the centre of the last inside voxel; none when it misses the mask or leaves it through the
// grid's border (the scan's end, not the organ's).
std::optional<Eigen::Vector3d> last_mask_exit(const BinaryMask& mask, const Eigen::Vector3d& origin,
                                              const Eigen::Vector3d& direction,
                                              MarkerPlacement placement) {
  const Eigen::Matrix4d lps_to_voxel = mask.voxel_to_lps.inverse();
  const auto voxel_at = [&](double t) -> Eigen::Vector3i {
    return (lps_to_voxel * (origin + t * direction).homogeneous())
        .head<3>()
        .array()
        .round()
        .cast<int>();
  };
  const auto inside_at = [&](double t) { return inside_voxel(mask, voxel_at(t)); };
  const double voxel_mm = mask.voxel_to_lps.topLeftCorner<3, 3>().colwise().norm().minCoeff();
  const double h = 0.05 * voxel_mm;
  const double grid_mm = mask.voxel_to_lps.topLeftCorner<3, 3>().colwise().norm().dot(
      Eigen::Vector3d(mask.size[0], mask.size[1], mask.size[2]));
  double last_inside = -1.0;
  for (double t = 0.0; t < grid_mm; t += h)
    if (inside_at(t)) last_inside = t;
  if (last_inside < 0) return std::nullopt;
  double in = last_inside, out = last_inside + h;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (in + out);
    (inside_at(mid) ? in : out) = mid;
  }
  const Eigen::Vector3d exit = origin + in * direction;
  if (!FieldOfView(mask).contains(exit)) return std::nullopt;
  if (placement == MarkerPlacement::voxel_centres) return voxel_centre(mask, voxel_at(last_inside));
  return exit;
}

}  // namespace

std::vector<MarkerPair> principal_axis_landmarks(const Mesh& template_surface,
                                                 const BinaryMask& mask,
                                                 MarkerPlacement placement) {
  const PrincipalAxes from = principal_axes(template_surface);
  const PrincipalAxes to = principal_axes(mask);
  std::vector<MarkerPair> landmarks;
  bool used[3] = {false, false, false};
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d t = from.axes.col(axis);
    int best = -1;
    for (int m = 0; m < 3; ++m) {
      if (!used[m] &&
          (best < 0 || std::abs(to.axes.col(m).dot(t)) > std::abs(to.axes.col(best).dot(t))))
        best = m;
    }
    used[best] = true;
    const Eigen::Vector3d s = to.axes.col(best) * (to.axes.col(best).dot(t) < 0 ? -1.0 : 1.0);
    for (const double sign : {1.0, -1.0}) {
      const auto on_template = last_surface_crossing(template_surface, from.centroid, sign * t);
      const auto on_mask = last_mask_exit(mask, to.centroid, sign * s, placement);
      if (!on_template) throw std::invalid_argument("a principal axis misses the template surface");
      if (!on_mask) continue;
      landmarks.push_back(
          {"pole " + std::to_string(axis + 1) + (sign > 0 ? "+" : "-"), *on_template, *on_mask});
    }
  }
  return landmarks;
}

}  // namespace pf::baselines
