#pragma once
// Optimal-step non-rigid ICP (Amberg, Romdhani & Vetter 2007), markers to surface: every
// template vertex i gets an affine map X_i (4 x 3) and
//   E(X) = sum_k w_k |p_k(X) - z_k|^2 + alpha^2 sum_edges |G (X_i - X_j)|^2
//          + beta^2 sum_landmarks |p_l(X) - z_l|^2,   G = diag(1, 1, 1, gamma),
// with p(X) a surface point interpolating the mapped vertices X_i^T (v_i, 1). For each stiffness
// alpha of a decreasing schedule the ICP markers' nearest surface points are re-found and E
// solved exactly until the shape stops changing (Amberg's Algorithm 1). The shape is first
// scaled to unit RMS radius about its centroid, so the schedule suits any organ size, and each
// ICP marker weighs (vertices / markers), as if every vertex had a match (the dense case the
// schedule was made for).
#include "tests/baselines/surface_markers.h"

#include <vector>

namespace pf::baselines {

struct NonrigidIcpOptions {
  std::vector<double> stiffness = {50, 20, 5, 2, 0.8};
  double landmark_weight = 10.0;  // beta^2 over an ICP marker's weight: hard-ish landmarks
  double gamma = 1.0;
  int max_iterations_per_stiffness = 30;
  double change_stop = 1e-4;  // largest vertex move of an iteration, in RMS radii
};

// Deforms `start` (the template after the similarity alignment). Throws std::invalid_argument
// for a surface without triangles or fewer than 4 markers.
Deformation nonrigid_icp(const Mesh& start, const SurfaceMarkers& markers,
                         const NonrigidIcpOptions& options = {});

}  // namespace pf::baselines
