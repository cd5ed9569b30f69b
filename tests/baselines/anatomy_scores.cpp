#include "tests/baselines/anatomy_scores.h"

#include "core/imaging/mask_comparison.h"

#include <algorithm>

namespace pf::baselines {

Scores score_result(const AnatomyCase& c, const LayoutMarkers& layout,
                    const SurfaceMarkers& markers, const Mesh& result) {
  // Distances sampled every half voxel of the brain's 2 mm grid (and finer than the kidneys').
  constexpr double kSampleMm = 1.0;
  Scores scores;
  const MaskComparison comparison =
      compare_surface_with_mask(result, c.subject, kSampleMm, c.region);
  scores.dice = comparison.dice;
  scores.distances =
      c.truth ? surface_distances(result, *c.truth, kSampleMm) : comparison.distances;
  const SurfaceProjection projection(result.vertices, result.triangles);
  for (const Eigen::Vector3d& z : layout.icp) {
    const double e = projection.nearest(z).distance;
    scores.icp_mean += e / layout.icp.size();
    scores.icp_max = std::max(scores.icp_max, e);
  }
  for (std::size_t k = 0; k < markers.landmark_points.size(); ++k) {
    const Eigen::Vector3d p =
        position_of(markers.landmark_points[k], result.vertices, result.triangles);
    scores.landmark_mean +=
        (p - markers.landmark_targets[k]).norm() / markers.landmark_points.size();
  }
  if (c.truth)
    scores.vertex_error_mean = (result.vertices - c.truth->vertices).rowwise().norm().mean();
  return scores;
}

}  // namespace pf::baselines
