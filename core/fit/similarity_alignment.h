#pragma once
// The initial similarity alignment (rotation, translation, uniform scale) of a template to a
// scan's markers, before any deformation: from the landmarks when at least 3 of them not on one
// line are given, else from the ICP markers alone (centroid, RMS radius and principal axes,
// then similarity ICP against the template's boundary surface). It is also the "before" shape
// of every fit report.
#include "core/types/markers.h"
#include "core/geometry/similarity_transform.h"
#include "core/types/mesh.h"

#include <Eigen/Core>

#include <vector>

namespace pf {

struct SimilarityAlignmentOptions {
  // Refine a landmark alignment by ICP on the landmarks and the ICP markers together.
  bool refine_with_icp = true;
  int max_icp_iterations = 300;
  // ICP stops when its RMS distance changes by less than this fraction of the markers' RMS
  // radius.
  double relative_rms_change = 1e-12;
};

// Maps the template (tet mesh with its boundary surface) onto the targets. Landmark pairs are
// (template point, scan position); icp_targets lie on the scan's surface. Throws
// std::invalid_argument when neither 3 landmarks off one line nor 3 ICP markers off one line
// are given, when the landmarks' best fit is a reflection (a mirrored scan), or for a template
// without tets.
SimilarityTransform align_template_to_markers(const Mesh& template_tets,
                                              const std::vector<MarkerPair>& landmarks,
                                              const std::vector<Eigen::Vector3d>& icp_targets,
                                              const SimilarityAlignmentOptions& options = {});

}  // namespace pf
