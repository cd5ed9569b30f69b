#pragma once
// A fit as the app runs it: the case (markers, settings, where it came from) and the engine's
// input built from it exactly as `plasticfit-cli fit` builds it, so the app and the CLI give the
// same result on the same case.
#include "core/fit/plastic_fit.h"
#include "core/geometry/embedded_surface.h"
#include "io/fit_case/fit_case.h"

#include <memory>
#include <ostream>
#include <string>

namespace pf {

struct FitJob {
  FitCase fit_case;
  std::shared_ptr<const FitInput> input;  // shared with a running fit
  // The case's high-resolution surface embedded in the tets (null: none), carried to the result.
  std::shared_ptr<const EmbeddedSurface> high_resolution;
};

// Reads a `plasticfit-cli fit` case (folder or JSON file), loads (and tetrahedralizes, for a
// surface) its template with the CLI's default meshing options, reads the strains to resume
// from and embeds the high-resolution surface. Notes (a flipped surface, ...) go to `notes`. Throws
// pf::FileError or std::runtime_error naming the file, as the CLI reports it.
FitJob load_fit_job(const std::string& case_path, std::ostream& notes);

// The same for a case built elsewhere (a project's organ, the marker model's markers).
FitJob load_fit_job(FitCase fit_case, std::ostream& notes);

}  // namespace pf
