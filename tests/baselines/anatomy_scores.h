#pragma once
// What the accuracy benchmark reports for one result: overlap and surface distances to the
// subject, how well the markers are met, and (synthetic cases) where template points went.
#include "core/imaging/overlap_metrics.h"
#include "tests/baselines/anatomy_cases.h"
#include "tests/baselines/surface_markers.h"

#include <optional>

namespace pf::baselines {

struct Scores {
  double dice = 0.0;                     // on the subject's grid
  SurfaceDistances distances;            // to the subject's boundary (synthetic: the truth surface)
  double icp_mean = 0.0, icp_max = 0.0;  // markers to the result surface
  double landmark_mean = 0.0;            // landmarks' template points to their targets
  std::optional<double> vertex_error_mean;  // synthetic: each vertex to its known image
};

Scores score_result(const AnatomyCase& c, const LayoutMarkers& layout,
                    const SurfaceMarkers& markers, const Mesh& result);

}  // namespace pf::baselines
