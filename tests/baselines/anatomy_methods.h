#pragma once
// The methods of the accuracy benchmark on one case and layout, all from the same start: the
// fit job's input (the template meshed as `plasticfit-cli fit` meshes it, the markers) and the
// similarity alignment the fit starts from.
#include "core/fit/plastic_fit.h"
#include "core/geometry/similarity_transform.h"
#include "tests/baselines/anatomy_cases.h"
#include "tests/baselines/surface_markers.h"

#include <optional>
#include <string>
#include <vector>

namespace pf::baselines {

struct MethodStart {
  FitInput input;         // tets (template surface vertices first) and markers
  Mesh template_surface;  // the surface of input.tet_mesh
  SimilarityTransform alignment;
  Mesh aligned_surface;
  SurfaceMarkers markers;  // the landmarks on the template surface
  double alignment_seconds = 0.0;
};

// Meshes a real case's template as the CLI's fit does (through a case folder `work_dir`,
// created if needed) or takes a synthetic case's tets, and aligns it to the layout's markers.
MethodStart method_start(const AnatomyCase& c, const LayoutMarkers& layout,
                         const std::string& work_dir);

struct MethodRun {
  std::string method;
  Mesh surface;  // template vertex order
  double seconds = 0.0;
  std::optional<double> min_dihedral_degrees;  // methods that move the tets
  std::string note;                            // e.g. the fit's stop reason
};

// "similarity", "harmonic", "biharmonic", "nicp", "plasticfit" (fit_template with `settings`,
// as the fit job calls it). Throws std::invalid_argument for another name.
MethodRun run_method(const std::string& method, const MethodStart& start,
                     const FitSettings& settings = {});

const std::vector<std::string>& method_names();

}  // namespace pf::baselines
