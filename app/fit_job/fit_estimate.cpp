#include "app/fit_job/fit_estimate.h"

namespace pf {

namespace {

// Calibrated by bench_estimate on 12 fits of 1 900 to 20 600 tets with 56 to 344 marker rows
// (one thread, on a shared 2-core machine under the load of other builds), whose least squares
// gave peak MB = 35-38 + 0.96-1.16 x (MB of one Z) + 0.011 x tets and seconds per iteration =
// 4-10e-8 x (entries of Z) + 1.0-1.6e-4 x tets. A check run with these constants (bench_estimate
// 2,0.5,0.2,0.1 4,16,40: 12 fits, the machine busier, 4-7x slower) found every peak 10-20 %
// below the memory bound and every time inside the range.
constexpr double kBaseMb = 40.0;
constexpr double kZCopies = 1.2;     // Z-sized dense matrices alive at the peak
constexpr double kMbPerTet = 0.012;  // mesh, factors, per-tet state
constexpr double kMemoryMargin = 1.1;
constexpr double kSetupSeconds = 0.5;       // factorizations before the first iteration
constexpr double kSecondsPerZEntry = 7e-8;  // per iteration, per entry of Z (k x 6m)
constexpr double kSecondsPerTet = 1.3e-4;   // per iteration, the line search's equilibria
// The range's ends: an idle, faster node; and a node as busy as the calibration's with every
// stage at its cap (a cluster job that runs out of time loses all its work).
constexpr double kFastest = 0.5;
constexpr double kSlowest = 2.0;

}  // namespace

FitSize fit_size(const FitInput& input, const FitSettings& settings) {
  FitSize size;
  size.vertices = static_cast<long>(input.tet_mesh.vertices.rows());
  size.tets = static_cast<long>(input.tet_mesh.tets.rows());
  size.landmarks = static_cast<int>(input.landmarks.size());
  size.icp_markers = static_cast<int>(input.icp_targets.size());
  size.attachments = static_cast<int>(input.attachments.size());
  const bool landmarks = size.landmarks > 0, icp = size.icp_markers > 0;
  const bool resume = input.initial_s.size() > 0;
  if (size.attachments > 0) {
    size.stages = resume ? (landmarks && icp ? 2 : 1)
                         : 2 + (landmarks || icp ? 1 : 0) + (landmarks && icp ? 1 : 0);
  } else {
    size.stages = (resume ? 0 : 1) + (landmarks && icp ? 1 : 0) + 1;
  }
  size.max_iterations_per_stage = settings.max_iterations_per_stage;
  return size;
}

FitEstimate estimate_fit(const FitSize& size) {
  const double m = static_cast<double>(size.tets);
  const double z_entries = static_cast<double>(size.marker_rows()) * 6.0 * m;
  FitEstimate estimate;
  estimate.peak_memory_mb = kMemoryMargin * (kBaseMb + kZCopies * z_entries * 8e-6 + kMbPerTet * m);
  const double iteration = kSecondsPerZEntry * z_entries + kSecondsPerTet * m;
  estimate.seconds_min = kFastest * (kSetupSeconds + size.stages * iteration);
  estimate.seconds_max =
      kSlowest * (kSetupSeconds + size.stages * size.max_iterations_per_stage * iteration);
  return estimate;
}

}  // namespace pf
