// `labelmap SURFACE --like SCAN -o OUT.nii.gz`: a fitted organ as a label map on the scan's
// grid, for tools that read segmentations (3D Slicer, ITK-SNAP) and for overlap measures.
#include "app/cli/commands.h"
#include "app/cli/evaluation_inputs.h"
#include "io/atomic_file.h"
#include "io/volume/volume_reader.h"
#include "io/volume/volume_writer.h"

#include <iostream>
#include <memory>

namespace pf::cli {

namespace {

struct LabelmapArgs {
  std::string surface, like, output;
};

void run_labelmap(const LabelmapArgs& args) {
  require_replaceable(args.output);
  const Mesh surface = read_organ_surface(args.surface);
  const Volume scan = read_volume(args.like);
  const BinaryMask mask = label_map_on_grid(surface, args.surface, scan);
  write_volume(args.output, to_volume(mask));
  std::cout << args.output << ": " << mask.count() << " voxels inside ("
            << mask.count() * mask.voxel_volume() / 1000.0 << " ml) on the " << scan.size[0]
            << " x " << scan.size[1] << " x " << scan.size[2] << " grid of " << args.like << "\n";
}

}  // namespace

void add_labelmap_command(CLI::App& app) {
  auto args = std::make_shared<LabelmapArgs>();
  CLI::App* cmd = app.add_subcommand(
      "labelmap", "Write a closed surface as a label map (1 inside, 0 outside) on a scan's grid");
  cmd->add_option("surface", args->surface, "Closed surface or tet mesh (e.g. a fit's result)")
      ->required();
  cmd->add_option("--like", args->like, "The scan whose voxel grid the label map takes")
      ->required();
  cmd->add_option("-o,--output", args->output, "Label map to write (.nii.gz or .nii)")->required();
  cmd->callback([args] { run_labelmap(*args); });
}

}  // namespace pf::cli
