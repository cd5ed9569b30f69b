#include "core/imaging/overlap_metrics.h"

#include "core/geometry/aabb_tree.h"
#include "core/geometry/triangle_closest_point.h"
#include "core/imaging/mask_boundary_surface.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace pf {

namespace {

// Nearest-point queries on a triangle surface.
class SurfaceDistanceField {
 public:
  explicit SurfaceDistanceField(const Mesh& surface)
      : surface_(surface), tree_(triangle_boxes(surface)) {}

  double distance(const Eigen::Vector3d& p) const {
    const auto [triangle, squared] = tree_.nearest(p, [&](int t) {
      return (closest_point_on_triangle(p, corner(t, 0), corner(t, 1), corner(t, 2)).point - p)
          .squaredNorm();
    });
    return std::sqrt(squared);
  }

 private:
  Eigen::Vector3d corner(int t, int c) const {
    return surface_.vertices.row(surface_.triangles(t, c)).transpose();
  }
  static std::vector<Eigen::AlignedBox3d> triangle_boxes(const Mesh& surface) {
    std::vector<Eigen::AlignedBox3d> boxes(static_cast<std::size_t>(surface.triangles.rows()));
    for (Eigen::Index t = 0; t < surface.triangles.rows(); ++t) {
      for (int c = 0; c < 3; ++c)
        boxes[t].extend(surface.vertices.row(surface.triangles(t, c)).transpose());
    }
    return boxes;
  }
  const Mesh& surface_;
  AabbTree tree_;
};

struct WeightedDistance {
  double distance = 0.0;
  double weight = 0.0;  // area in mm^2 the sample stands for; 0 for vertices
};

// Where samples count: everywhere, or only inside a grid's field of view.
using SampleFilter = std::function<bool(const Eigen::Vector3d&)>;

// Distances from the samples of `from` that `keep` accepts to the surface `to`, appended to
// `samples`.
void add_directed_distances(const Mesh& from, const SurfaceDistanceField& to, double spacing,
                            const SampleFilter& keep, std::vector<WeightedDistance>& samples) {
  const auto add = [&](const Eigen::Vector3d& p, double weight) {
    if (keep(p)) samples.push_back({to.distance(p), weight});
  };
  for (Eigen::Index v = 0; v < from.vertices.rows(); ++v)
    add(from.vertices.row(v).transpose(), 0.0);
  for (Eigen::Index t = 0; t < from.triangles.rows(); ++t) {
    const Eigen::Vector3d a = from.vertices.row(from.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = from.vertices.row(from.triangles(t, 1)).transpose();
    const Eigen::Vector3d c = from.vertices.row(from.triangles(t, 2)).transpose();
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
    const double weight = 0.5 * (b - a).cross(c - a).norm() / (n * n);
    const Eigen::Vector3d u = (b - a) / n, w = (c - a) / n;
    // The n^2 sub-triangles: (r, s) upright ones and, where they fit, the inverted ones.
    for (int r = 0; r < n; ++r) {
      for (int s = 0; r + s < n; ++s) {
        const Eigen::Vector3d base = a + r * u + s * w;
        add(base + (u + w) / 3.0, weight);
        if (r + s + 1 < n) add(base + 2.0 * (u + w) / 3.0, weight);
      }
    }
  }
}

void require_surface(const Mesh& surface, const char* what) {
  validate_mesh(surface, what);
  if (surface.triangles.rows() == 0)
    throw std::invalid_argument(std::string(what) + " has no triangles");
}

SurfaceDistances pooled_distances(const Mesh& a, const Mesh& b, double sample_spacing_mm,
                                  const SampleFilter& keep) {
  require_surface(a, "the first surface");
  require_surface(b, "the second surface");
  if (!(sample_spacing_mm > 0.0) || !std::isfinite(sample_spacing_mm))
    throw std::invalid_argument("the sample spacing of surface distances must be positive");
  std::vector<WeightedDistance> samples;
  add_directed_distances(a, SurfaceDistanceField(b), sample_spacing_mm, keep, samples);
  add_directed_distances(b, SurfaceDistanceField(a), sample_spacing_mm, keep, samples);

  SurfaceDistances result;
  double total_weight = 0.0, weighted_sum = 0.0;
  for (const WeightedDistance& sample : samples) {
    result.max = std::max(result.max, sample.distance);
    total_weight += sample.weight;
    weighted_sum += sample.weight * sample.distance;
  }
  result.mean = total_weight > 0 ? weighted_sum / total_weight : 0.0;
  std::sort(
      samples.begin(), samples.end(),
      [](const WeightedDistance& x, const WeightedDistance& y) { return x.distance < y.distance; });
  double below = 0.0;
  for (const WeightedDistance& sample : samples) {
    below += sample.weight;
    result.p95 = sample.distance;
    if (below >= 0.95 * total_weight && sample.weight > 0) break;
  }
  return result;
}

}  // namespace

double dice_overlap(const BinaryMask& a, const BinaryMask& b) {
  if (a.size != b.size || !a.voxel_to_lps.isApprox(b.voxel_to_lps, 1e-9) ||
      a.inside.size() != b.inside.size())
    throw std::invalid_argument("Dice overlap needs two masks on the same voxel grid");
  long both = 0, total = 0;
  for (std::size_t v = 0; v < a.inside.size(); ++v) {
    both += a.inside[v] != 0 && b.inside[v] != 0;
    total += (a.inside[v] != 0) + (b.inside[v] != 0);
  }
  return total == 0 ? 1.0 : 2.0 * static_cast<double>(both) / static_cast<double>(total);
}

SurfaceDistances surface_distances(const Mesh& a, const Mesh& b, double sample_spacing_mm) {
  return pooled_distances(a, b, sample_spacing_mm, [](const Eigen::Vector3d&) { return true; });
}

SurfaceDistances surface_to_mask_distances(const Mesh& surface, const BinaryMask& mask,
                                           double sample_spacing_mm, MaskRegion region) {
  if (mask.count() == 0)
    throw std::invalid_argument("the mask is empty: it has no boundary to measure distances to");
  Mesh boundary = mask_boundary_surface(mask);
  if (region == MaskRegion::whole_boundary)
    return surface_distances(surface, boundary, sample_spacing_mm);
  const FieldOfView field_of_view(mask);
  const SampleFilter keep = [&](const Eigen::Vector3d& p) { return field_of_view.contains(p); };
  std::vector<Eigen::Index> kept;
  for (Eigen::Index t = 0; t < boundary.triangles.rows(); ++t) {
    const Eigen::Vector3d centroid = (boundary.vertices.row(boundary.triangles(t, 0)) +
                                      boundary.vertices.row(boundary.triangles(t, 1)) +
                                      boundary.vertices.row(boundary.triangles(t, 2)))
                                         .transpose() /
                                     3.0;
    if (keep(centroid)) kept.push_back(t);
  }
  if (kept.empty())
    throw std::invalid_argument("the mask has no boundary inside its grid's field of view");
  boundary.triangles = Triangles(boundary.triangles(kept, Eigen::all));
  return pooled_distances(surface, boundary, sample_spacing_mm, keep);
}

}  // namespace pf
