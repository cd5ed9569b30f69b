// `evaluate SURFACE --mask MASK [--json OUT]`: how well an organ surface matches a reference
// segmentation: Dice overlap on the mask's grid and symmetric surface distances to its boundary.
#include "app/cli/commands.h"
#include "app/cli/evaluation_inputs.h"
#include "core/imaging/mask_comparison.h"
#include "io/atomic_file.h"
#include "io/file_error.h"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace pf::cli {

namespace {

struct EvaluateArgs {
  std::string surface, mask, json;
  double sample_mm = 1.0;
};

void run_evaluate(const EvaluateArgs& args) {
  if (!args.json.empty()) require_replaceable(args.json);
  const Mesh surface = read_organ_surface(args.surface);
  const BinaryMask organ = read_organ_mask(args.mask);
  MaskComparison comparison;
  try {
    comparison = compare_surface_with_mask(surface, organ, args.sample_mm);
  } catch (const std::invalid_argument& e) {
    throw FileError(args.surface, e.what());  // an open surface: the mask was checked on reading
  }
  const SurfaceDistances& distances = comparison.distances;

  std::cout << std::fixed << std::setprecision(4) << "Dice " << comparison.dice << " (surface "
            << std::setprecision(1) << comparison.surface_ml << " ml, mask " << comparison.mask_ml
            << " ml on the mask's grid)\n"
            << std::setprecision(2) << "surface distance: mean " << distances.mean << " mm, 95% "
            << distances.p95 << " mm, max " << distances.max << " mm\n";
  if (args.json.empty()) return;
  const nlohmann::ordered_json json = {
      {"surface", args.surface},
      {"mask", args.mask},
      {"dice", comparison.dice},
      {"surface_volume_ml", comparison.surface_ml},
      {"mask_volume_ml", comparison.mask_ml},
      {"surface_distance_mm",
       {{"mean", distances.mean}, {"p95", distances.p95}, {"max", distances.max}}},
      {"sample_spacing_mm", args.sample_mm},
  };
  write_file_atomically(args.json, [&](std::ostream& out) { out << json.dump(2) << '\n'; });
}

}  // namespace

void add_evaluate_command(CLI::App& app) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate", "Compare an organ surface with a reference mask: Dice, surface distances (mm)");
  cmd->add_option("surface", args->surface, "Closed surface or tet mesh (e.g. a fit's result)")
      ->required();
  cmd->add_option("--mask", args->mask,
                  "Reference mask or label map: voxels above 0, largest component, cavities "
                  "filled")
      ->required();
  cmd->add_option("--json", args->json, "Also write the figures to this JSON file");
  cmd->add_option("--sample-mm", args->sample_mm, "Spacing of the surface samples for distances")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->callback([args] { run_evaluate(*args); });
}

}  // namespace pf::cli
