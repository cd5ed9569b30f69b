#pragma once
// The template points of marker pairs (attachments, landmarks) as material points of the
// template's tet mesh, with an error a user can act on for a point that is not on the template.
#include "core/geometry/material_point.h"
#include "core/types/markers.h"

#include <string>
#include <vector>

namespace pf {

// Points marked on a surface sit on the boundary up to round-off and the marking tool's
// precision; farther than this fraction of the template's size outside is a mistake (another
// template, another coordinate system).
constexpr double kMarkerOutsideTolerance = 1e-3;

// One material point per pair. A point outside the mesh by at most `tolerance` (mm) is snapped
// to the boundary; farther, std::invalid_argument names `source`, the pair's number (1-based,
// in file order) and label, its position and its distance.
std::vector<MaterialPoint> embed_template_points(const std::vector<MarkerPair>& pairs,
                                                 const MaterialPointEmbedder& embedder,
                                                 double tolerance, const std::string& source);

}  // namespace pf
