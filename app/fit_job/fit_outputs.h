#pragma once
// What `fit` writes to its output folder: result.obj (the template's surface, same vertex order
// and faces, carried by the tets), result.vtu (tets with the cell arrays s, principal_stretches,
// stretch_ratio), report.json, result_highres.obj (the carried high-resolution surface) and fit.log
// (one JSON line per iteration, appended as the fit runs).
#include "core/fit/plastic_fit.h"
#include "core/geometry/embedded_surface.h"
#include "io/fit_case/fit_report.h"

#include <string>

namespace pf {

struct FitOutputFiles {
  std::string surface, tet_mesh, report, log, high_resolution;
};

// Creates `dir` if needed and checks that every file can be replaced, before the long fit.
// Throws pf::FileError naming the folder or the file.
FitOutputFiles prepare_fit_output_dir(const std::string& dir);

// The template's surface (the fit input's carried surface: its vertex order, triangles and UVs)
// where the tets' positions `x` (3n, vertex-major) put it. Throws std::invalid_argument for an
// input without its surface.
Mesh result_surface(const FitInput& input, const Eigen::VectorXd& x);

// The deformed tets with per-tet s (6 components), principal_stretches (eigenvalues of Fp,
// descending) and stretch_ratio (largest over smallest).
Mesh result_tet_mesh(const Mesh& template_tets, const FitResult& result);

// Writes result.obj, result.vtu, report.json and, with `high_resolution`, result_highres.obj,
// each atomically.
void write_fit_outputs(const FitOutputFiles& files, const FitRun& run,
                       const EmbeddedSurface* high_resolution);

}  // namespace pf
