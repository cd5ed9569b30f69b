#include "tests/baselines/surface_markers.h"

namespace pf::baselines {

SurfaceMarkers surface_markers(const Mesh& template_surface,
                               const std::vector<MarkerPair>& landmarks,
                               const std::vector<Eigen::Vector3d>& icp_targets) {
  const SurfaceProjection projection(template_surface.vertices, template_surface.triangles);
  SurfaceMarkers markers;
  for (const MarkerPair& landmark : landmarks) {
    markers.landmark_points.push_back(projection.nearest(landmark.template_point).at);
    markers.landmark_targets.push_back(landmark.target);
  }
  markers.icp_targets = icp_targets;
  return markers;
}

MarkerRows marker_rows(const SurfaceMarkers& markers, const Vertices& vertices,
                       const Triangles& triangles, double landmark_weight, double icp_weight) {
  MarkerRows rows;
  rows.points = markers.landmark_points;
  rows.targets = markers.landmark_targets;
  rows.weights.assign(rows.points.size(), landmark_weight);
  const SurfaceProjection projection(vertices, triangles);
  for (const Eigen::Vector3d& target : markers.icp_targets) {
    rows.points.push_back(projection.nearest(target).at);
    rows.targets.push_back(target);
    rows.weights.push_back(icp_weight);
  }
  return rows;
}

double weighted_squared_distances(const MarkerRows& rows, const Vertices& vertices,
                                  const Triangles& triangles) {
  double sum = 0.0;
  for (std::size_t k = 0; k < rows.points.size(); ++k)
    sum += rows.weights[k] *
           (position_of(rows.points[k], vertices, triangles) - rows.targets[k]).squaredNorm();
  return sum;
}

}  // namespace pf::baselines
