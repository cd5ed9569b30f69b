#pragma once
// A case's markers as the classical deformations take them: landmarks as fixed points of the
// template surface with their targets, ICP markers as targets whose surface points are re-found
// on the deformed surface, and what every baseline returns.
#include "core/types/markers.h"
#include "core/types/mesh.h"
#include "tests/baselines/surface_projection.h"

#include <Eigen/Core>

#include <vector>

namespace pf::baselines {

struct SurfaceMarkers {
  std::vector<SurfacePointRef> landmark_points;  // on the template surface
  std::vector<Eigen::Vector3d> landmark_targets;
  std::vector<Eigen::Vector3d> icp_targets;
};

// The landmarks' template points (template coordinates, as a fit case has them) at their
// nearest points of `template_surface` (the template before any alignment).
SurfaceMarkers surface_markers(const Mesh& template_surface,
                               const std::vector<MarkerPair>& landmarks,
                               const std::vector<Eigen::Vector3d>& icp_targets);

struct Deformation {
  Vertices vertices;  // the deformed surface, template vertex order
  int iterations = 0;
  // The energy after each iteration with the ICP markers' nearest points re-found on the new
  // shape (the first entry: the start).
  std::vector<double> energies;
};

// The ICP markers' and landmarks' rows of a deformation: the surface points the markers are
// matched to (landmarks first), as sparse rows of barycentric weights over the vertices.
struct MarkerRows {
  std::vector<SurfacePointRef> points;
  std::vector<Eigen::Vector3d> targets;
  std::vector<double> weights;
};

// The landmarks (weight `landmark_weight`) and the ICP markers at their nearest points of the
// shape `vertices` (weight `icp_weight`), with the sum of weighted squared distances.
MarkerRows marker_rows(const SurfaceMarkers& markers, const Vertices& vertices,
                       const Triangles& triangles, double landmark_weight, double icp_weight);
double weighted_squared_distances(const MarkerRows& rows, const Vertices& vertices,
                                  const Triangles& triangles);

}  // namespace pf::baselines
