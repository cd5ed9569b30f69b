// `surface MASK... -o OUT`: a closed template surface from segmentations or probability maps.
// This is how the demo's brain template is made from the MNI152 grey and white matter maps.
#include "app/cli/commands.h"
#include "app/cli/mask_surface.h"
#include "core/geometry/mesh_topology.h"
#include "io/mesh/mesh_io.h"
#include "io/volume/volume_reader.h"

#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace pf::cli {

namespace {

struct SurfaceArgs {
  std::vector<std::string> inputs;
  std::string output;
  float threshold = 0.5f;
  MaskSurfaceOptions surface;
  std::string align_to;
  float align_threshold = 0.0f;
};

// The sum of the inputs, which must share one grid (e.g. grey + white matter probabilities).
Volume sum_of_volumes(const std::vector<std::string>& paths) {
  Volume sum = read_volume(paths.front());
  for (std::size_t i = 1; i < paths.size(); ++i) {
    const Volume next = read_volume(paths[i]);
    if (next.size != sum.size || !next.voxel_to_lps.isApprox(sum.voxel_to_lps, 1e-6)) {
      throw std::runtime_error(paths[i] + ": its grid differs from " + paths.front() +
                               "'s; volumes to add must share one grid");
    }
    for (std::size_t v = 0; v < sum.voxels.size(); ++v) sum.voxels[v] += next.voxels[v];
  }
  return sum;
}

void run_surface(const SurfaceArgs& args) {
  const Volume sum = sum_of_volumes(args.inputs);
  const BinaryMask mask = threshold_above(sum, args.threshold);
  Mesh mesh = mask_surface(mask, args.surface);
  if (!args.align_to.empty()) {
    const BinaryMask target = fill_cavities(
        largest_component(threshold_above(read_volume(args.align_to), args.align_threshold)));
    const BinaryMask own = fill_cavities(largest_component(mask));
    const SimilarityTransform placement = centroid_and_volume_placement(own, target);
    mesh.vertices = placement.apply(mesh.vertices);
    std::cout << "aligned: scale " << placement.scale << ", centroid moved by "
              << (target.centroid_lps() - own.centroid_lps()).norm() << " mm\n";
  }
  write_mesh(args.output, mesh);
  const SurfaceTopology topology = analyze_surface(mesh.vertices, mesh.triangles);
  std::cout << args.output << ": " << mesh.vertices.rows() << " vertices, " << mesh.triangles.rows()
            << " triangles, " << topology.describe() << ", enclosed volume "
            << enclosed_volume(mesh.vertices, mesh.triangles) / 1000.0 << " ml\n";
}

}  // namespace

void add_surface_command(CLI::App& app) {
  auto args = std::make_shared<SurfaceArgs>();
  CLI::App* cmd = app.add_subcommand(
      "surface", "Make a closed template surface from masks or probability maps (summed)");
  cmd->add_option("masks", args->inputs, "Volumes on one grid, summed voxel by voxel")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("-o,--output", args->output, "Surface file to write (.obj, .stl, .ply, .vtp)")
      ->required();
  cmd->add_option("--threshold", args->threshold, "Inside where the sum is above this")
      ->capture_default_str();
  cmd->add_option("--smooth-mm", args->surface.smoothing_mm, "Gaussian sigma before iso-surfacing")
      ->capture_default_str();
  cmd->add_option("--grid-mm", args->surface.resample_mm, "Iso-surface grid spacing")
      ->capture_default_str();
  cmd->add_option("--target-vertices", args->surface.target_vertices,
                  "Decimate to about this many vertices (0: no decimation)")
      ->capture_default_str();
  cmd->add_option("--align-to", args->align_to,
                  "A mask of the patient's organ: match its centroid and volume")
      ->check(CLI::ExistingPath);
  cmd->add_option("--align-threshold", args->align_threshold,
                  "Inside the --align-to mask above this")
      ->capture_default_str();
  cmd->callback([args] { run_surface(*args); });
}

}  // namespace pf::cli
