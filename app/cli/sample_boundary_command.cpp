// `sample-boundary MASK [-n 300] -o icp.csv`: ICP markers on an organ's outline in a few axial,
// coronal and sagittal slices, as a clinician would click them; a fit case from a segmentation.
#include "app/cli/commands.h"
#include "app/cli/evaluation_inputs.h"
#include "core/imaging/boundary_sampling.h"
#include "io/atomic_file.h"
#include "io/markers/marker_io.h"

#include <iostream>
#include <memory>

namespace pf::cli {

namespace {

struct SampleBoundaryArgs {
  std::string mask, output;
  BoundarySamplingOptions sampling;
};

void run_sample_boundary(const SampleBoundaryArgs& args) {
  require_replaceable(args.output);
  const BinaryMask organ = read_organ_mask(args.mask);
  const std::vector<MarkerPoint> points = sample_boundary_points(organ, args.sampling);
  write_point_csv(args.output, points);
  std::cout << args.output << ": " << points.size() << " points on the outline of "
            << args.sampling.slices_per_orientation
            << " slices per orientation (axial, coronal, sagittal) of " << args.mask << "\n";
}

}  // namespace

void add_sample_boundary_command(CLI::App& app) {
  auto args = std::make_shared<SampleBoundaryArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sample-boundary",
      "Place ICP markers on a mask's outline in axial, coronal and sagittal slices (icp.csv)");
  cmd->add_option("mask", args->mask,
                  "Mask or label map: voxels above 0, largest component, cavities filled")
      ->required();
  cmd->add_option("-o,--output", args->output, "CSV to write (x,y,z,label in LPS mm)")->required();
  cmd->add_option("-n,--points", args->sampling.max_points, "Number of points")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--slices", args->sampling.slices_per_orientation,
                  "Slices per orientation, evenly spaced over the organ")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--min-outline-mm", args->sampling.min_contour_mm,
                  "Outlines shorter than this get no points")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->callback([args] { run_sample_boundary(*args); });
}

}  // namespace pf::cli
