#include "core/fit/fit_defaults.h"

#include <cmath>
#include <stdexcept>

namespace pf {

ResolvedFitWeights resolve_fit_weights(const FitSettings& settings, double size, int tet_count) {
  if (!(size > 0.0) || !std::isfinite(size))
    throw std::invalid_argument("fit: the template has no extent (size " + std::to_string(size) +
                                " mm)");
  if (tet_count <= 0) throw std::invalid_argument("fit: the template has no tets");
  const double length = size / kReferenceSize;
  const double marker_scale =
      std::cbrt(kReferenceTetCount / static_cast<double>(tet_count)) / (length * length);
  ResolvedFitWeights w;
  w.alpha = settings.alpha > 0 ? settings.alpha : 1e3 * marker_scale;
  w.beta = settings.beta > 0 ? settings.beta : 1e2 * marker_scale;
  w.attachment_stiffness = settings.attachment_stiffness > 0
                               ? settings.attachment_stiffness
                               : 10.0 * settings.youngs_modulus * length;
  // The paper stops at 1 mm for 0.5 mm scans of ~10 cm muscles; a thousandth of the size keeps
  // the same relative accuracy for every organ.
  w.icp_max_error_stop =
      settings.icp_max_error_stop > 0 ? settings.icp_max_error_stop : 1e-3 * size;
  return w;
}

FitSettings with_resolved_weights(FitSettings settings, const ResolvedFitWeights& weights) {
  settings.alpha = weights.alpha;
  settings.beta = weights.beta;
  settings.attachment_stiffness = weights.attachment_stiffness;
  settings.icp_max_error_stop = weights.icp_max_error_stop;
  return settings;
}

}  // namespace pf
