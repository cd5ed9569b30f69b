#pragma once
// Default weights of the fit scaled by the template, so organs from 2 to 30 cm and
// meshes of a few hundred to ~100k tets need no tuning (docs/design.md "Units").
//
// Why this scaling: s is dimensionless and Lsc has integer entries, so for a smooth plastic
// strain field with curvature |Δs| ~ 1/size² on tets of edge h ~ size m^(-1/3),
//   |L s|² ~ m (h² |Δs|)² ~ m^(-1/3)        (independent of the size),
// while a marker term ½ c |A x + b|² with residuals proportional to the size grows like
// c size². Keeping their ratio fixed needs c ∝ m^(-1/3) / size². The springs of the
// equilibrium compete with the elastic energy (E size³ for a strain of the whole organ) through
// c_att d² with d ∝ size, so c_att / E ∝ size. The references are the prototype's figures
// (α = 1e3, β = 1e2, c_att = 10 E on a ~100 mm beam of ~5000 tets, in mm).
#include "core/fit/fit_settings.h"

namespace pf {

struct ResolvedFitWeights {
  double alpha = 0;                 // landmarks and ICP markers
  double beta = 0;                  // attachment terms of the objective
  double attachment_stiffness = 0;  // c_att of the equilibrium springs
  double icp_max_error_stop = 0;    // mm
};

constexpr double kReferenceSize = 100.0;  // mm
constexpr double kReferenceTetCount = 5000.0;

// Settings that are > 0 are kept; the others are derived from the template's bounding-box
// diagonal `size` (mm) and its tet count. Throws std::invalid_argument for size <= 0 or no tets.
ResolvedFitWeights resolve_fit_weights(const FitSettings& settings, double size, int tet_count);

// `settings` with the derived fields replaced by their resolved values.
FitSettings with_resolved_weights(FitSettings settings, const ResolvedFitWeights& weights);

}  // namespace pf
