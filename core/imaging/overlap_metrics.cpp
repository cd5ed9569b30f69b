#include "core/imaging/overlap_metrics.h"

#include "core/geometry/aabb_tree.h"
#include "core/imaging/mask_boundary_surface.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace pf {

namespace {

// The point of triangle (a, b, c) nearest to p (Ericson, Real-Time Collision Detection 5.1.5).
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denominator = 1.0 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

// Nearest-point queries on a triangle surface.
class SurfaceDistanceField {
 public:
  explicit SurfaceDistanceField(const Mesh& surface)
      : surface_(surface), tree_(triangle_boxes(surface)) {}

  double distance(const Eigen::Vector3d& p) const {
    const auto [triangle, squared] = tree_.nearest(p, [&](int t) {
      return (closest_point_on_triangle(p, corner(t, 0), corner(t, 1), corner(t, 2)) - p)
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

// Distances from samples of `from` to the surface `to`, appended to `samples`.
void add_directed_distances(const Mesh& from, const SurfaceDistanceField& to, double spacing,
                            std::vector<WeightedDistance>& samples) {
  for (Eigen::Index v = 0; v < from.vertices.rows(); ++v)
    samples.push_back({to.distance(from.vertices.row(v).transpose()), 0.0});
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
        samples.push_back({to.distance(base + (u + w) / 3.0), weight});
        if (r + s + 1 < n) samples.push_back({to.distance(base + 2.0 * (u + w) / 3.0), weight});
      }
    }
  }
}

void require_surface(const Mesh& surface, const char* what) {
  validate_mesh(surface, what);
  if (surface.triangles.rows() == 0)
    throw std::invalid_argument(std::string(what) + " has no triangles");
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
  require_surface(a, "the first surface");
  require_surface(b, "the second surface");
  if (!(sample_spacing_mm > 0.0) || !std::isfinite(sample_spacing_mm))
    throw std::invalid_argument("the sample spacing of surface distances must be positive");
  std::vector<WeightedDistance> samples;
  add_directed_distances(a, SurfaceDistanceField(b), sample_spacing_mm, samples);
  add_directed_distances(b, SurfaceDistanceField(a), sample_spacing_mm, samples);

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

SurfaceDistances surface_to_mask_distances(const Mesh& surface, const BinaryMask& mask,
                                           double sample_spacing_mm) {
  if (mask.count() == 0)
    throw std::invalid_argument("the mask is empty: it has no boundary to measure distances to");
  return surface_distances(surface, mask_boundary_surface(mask), sample_spacing_mm);
}

}  // namespace pf
