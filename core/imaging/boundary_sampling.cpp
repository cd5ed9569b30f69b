#include "core/imaging/boundary_sampling.h"

#include "core/imaging/slice_contours.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pf {

namespace {

const char* orientation_name(const Eigen::Matrix4d& voxel_to_lps, int axis) {
  Eigen::Index dominant = 0;
  voxel_to_lps.block<3, 1>(0, axis).cwiseAbs().maxCoeff(&dominant);
  static const char* const names[3] = {"sagittal", "coronal", "axial"};
  return names[dominant];
}

}  // namespace

std::pair<int, int> extent_along(const BinaryMask& mask, int axis) {
  int low = mask.size[axis], high = -1;
  std::size_t v = 0;
  for (int k = 0; k < mask.size[2]; ++k)
    for (int j = 0; j < mask.size[1]; ++j)
      for (int i = 0; i < mask.size[0]; ++i, ++v) {
        if (!mask.inside[v]) continue;
        const int index[3] = {i, j, k};
        low = std::min(low, index[axis]);
        high = std::max(high, index[axis]);
      }
  return {low, high};
}

std::vector<SliceOutline> slice_outlines(const BinaryMask& mask, int axis, int slice,
                                         double min_length) {
  const int u = axis == 0 ? 1 : 0, w = axis == 2 ? 1 : 2;
  const int width = mask.size[u], height = mask.size[w];
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      int index[3];
      index[axis] = slice;
      index[u] = x;
      index[w] = y;
      pixels[static_cast<std::size_t>(y) * width + x] =
          mask.inside[static_cast<std::size_t>(index[0]) +
                      static_cast<std::size_t>(mask.size[0]) *
                          (index[1] + static_cast<std::size_t>(mask.size[1]) * index[2])];
    }
  const std::string name = std::string(orientation_name(mask.voxel_to_lps, axis)) + "-" +
                           "ijk"[axis] + std::to_string(slice);
  std::vector<SliceOutline> outlines;
  for (const Contour2d& contour : binary_contours(pixels, width, height)) {
    SliceOutline outline;
    outline.name = name;
    for (const Eigen::Vector2d& point : contour) {
      Eigen::Vector4d ijk(0, 0, 0, 1);
      ijk[axis] = slice;
      ijk[u] = point.x();
      ijk[w] = point.y();
      outline.lps.push_back((mask.voxel_to_lps * ijk).head<3>());
    }
    for (std::size_t p = 0; p < outline.lps.size(); ++p)
      outline.length += (outline.lps[(p + 1) % outline.lps.size()] - outline.lps[p]).norm();
    if (outline.length >= min_length) outlines.push_back(std::move(outline));
  }
  return outlines;
}

std::vector<MarkerPoint> sample_boundary_points(const BinaryMask& organ,
                                                const BoundarySamplingOptions& options) {
  if (options.max_points < 1) throw std::invalid_argument("at least one boundary point is needed");
  if (options.slices_per_orientation < 1)
    throw std::invalid_argument("at least one slice per orientation is needed");
  if (!(options.min_contour_mm >= 0.0))
    throw std::invalid_argument("the shortest outline length cannot be negative");
  if (organ.count() == 0) throw std::invalid_argument("the mask is empty: it has no boundary");

  std::vector<SliceOutline> outlines;
  for (int axis = 0; axis < 3; ++axis) {
    const auto [low, high] = extent_along(organ, axis);
    const int slices = options.slices_per_orientation;
    int last = -1;
    for (int m = 0; m < slices; ++m) {
      const int slice =
          low + static_cast<int>(std::lround((m + 1.0) * (high - low) / (slices + 1)));
      if (slice == last) continue;
      last = slice;
      for (SliceOutline& outline : slice_outlines(organ, axis, slice, options.min_contour_mm))
        outlines.push_back(std::move(outline));
    }
  }
  double total = 0.0;
  for (const SliceOutline& outline : outlines) total += outline.length;
  std::vector<MarkerPoint> points;
  if (total <= 0.0) return points;

  // Point q sits at arc length (q + 1/2) * spacing along all outlines one after the other.
  const double spacing = total / options.max_points;
  double start = 0.0;  // arc length where the current outline begins
  int q = 0;
  for (const SliceOutline& outline : outlines) {
    int number = 0;
    double along = start;  // arc length at the current segment's first point
    for (std::size_t p = 0; p < outline.lps.size() && q < options.max_points; ++p) {
      const Eigen::Vector3d& a = outline.lps[p];
      const Eigen::Vector3d& b = outline.lps[(p + 1) % outline.lps.size()];
      const double segment = (b - a).norm();
      while (q < options.max_points && (q + 0.5) * spacing < along + segment) {
        const double t = segment > 0 ? ((q + 0.5) * spacing - along) / segment : 0.0;
        MarkerPoint point;
        point.label = outline.name + "-" + std::to_string(++number);
        point.position = a + t * (b - a);
        points.push_back(point);
        ++q;
      }
      along += segment;
    }
    start += outline.length;
  }
  return points;
}

}  // namespace pf
