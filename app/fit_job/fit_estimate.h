#pragma once
// What a fit will need before it runs (`plasticfit-cli fit --estimate`, and the resources a
// cohort workflow asks a cluster for): its peak memory and a time range on one core, from the
// counts that drive its cost — the tets m, and the marker rows k (three per landmark and
// attachment, one per ICP marker) of the dense k x 6m Jacobian Z that every Gauss-Newton
// iteration builds and solves with. The coefficients are calibrated by measured fits
// (tests/bench/bench_estimate, which prints measured against estimated figures and the
// coefficients that fit them).
#include "core/fit/plastic_fit.h"

namespace pf {

struct FitSize {
  long vertices = 0, tets = 0;
  int landmarks = 0, icp_markers = 0, attachments = 0;
  int stages = 0;  // Gauss-Newton stages the fit will run
  int max_iterations_per_stage = 0;

  long marker_rows() const { return 3L * (landmarks + attachments) + icp_markers; }
};

// The counts of the fit of `input` with `settings`; its stages as plastic_fit.h lists them.
FitSize fit_size(const FitInput& input, const FitSettings& settings);

struct FitEstimate {
  double peak_memory_mb = 0;  // resident, at most this on the calibration fits
  double seconds_min = 0;     // one iteration per stage
  double seconds_max = 0;     // every stage to its iteration cap
};

// Excludes loading and meshing the template, which the caller measures.
FitEstimate estimate_fit(const FitSize& size);

}  // namespace pf
