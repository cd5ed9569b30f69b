#pragma once
// A fit the app keeps as an organ's result, or offers next to it: the run's input and outcome
// as the views and exports need them, in memory after a run or read back from the files it was
// saved as (a reopened project, a restored session).
#include "core/fit/plastic_fit.h"
#include "core/geometry/embedded_surface.h"
#include "io/fit_case/fit_case.h"
#include "io/project/project.h"

#include <memory>
#include <string>

namespace pf {

struct FitOutcome {
  // A stored fit's input is its result's tets (at the result's shape) and surface triangles:
  // the template at rest is not saved.
  std::shared_ptr<const FitInput> input;
  // A stored fit's: shape, strains (none for a separation's result), marker errors and status
  // (from its report, when it has one).
  std::shared_ptr<const FitResult> result;
  std::shared_ptr<const FitCase> fit_case;  // null for a stored fit: its report is a file
  std::shared_ptr<const EmbeddedSurface> high_resolution;  // null: none, or a stored fit
  double seconds = 0.0;
  OrganResult files;  // where it is saved; empty: not yet

  bool stored() const { return !fit_case; }
};

// Writes result.obj, result.vtu and report.json into `folder` (made if needed), each
// atomically, as `plasticfit-cli fit` does, and returns their paths. The outcome must be a run,
// not a stored one. Throws pf::FileError naming the folder or file that could not be written.
OrganResult save_fit_outcome(const FitOutcome& outcome, const std::string& folder);

// The result saved as `files` (the report is optional). Throws pf::FileError naming the file
// that is missing, broken or not a result's (no tets, a surface that is not theirs, a report
// that is not a fit's).
FitOutcome read_fit_outcome(const OrganResult& files);

}  // namespace pf
