// `separate MESH_A [MESH_B ...] [--fixed BONE]... [--name NAME]... -o OUTDIR`: removes the
// overlaps between fitted muscles and against fixed bones (paper §4.1.4), writing every muscle
// as OUTDIR/<name>.obj (its input surface's vertex order and faces) and .vtu, and report.json.
// A muscle's name is its file's base name, or the --name given for it (fit results are all
// called result.vtu); one muscle needs a bone to be separated from.
#include "app/cli/commands.h"
#include "app/fit_job/muscle_separation.h"
#include "app/fit_job/output_folder.h"
#include "io/project/project.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace pf::cli {

namespace {

struct SeparateArgs {
  std::vector<std::string> muscles;
  std::vector<std::string> names;  // empty: the files' base names
  std::vector<std::string> bones;
  std::string output_dir;
  SeparationSettings settings;
};

std::string base_name(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

void run_separate(const SeparateArgs& args) {
  if (!args.names.empty() && args.names.size() != args.muscles.size()) {
    throw std::runtime_error("separate: " + std::to_string(args.names.size()) + " --name for " +
                             std::to_string(args.muscles.size()) +
                             " muscles: give one per muscle, in their order, or none");
  }
  if (args.muscles.size() < 2 && args.bones.empty()) {
    throw std::runtime_error(
        "separate: one muscle has nothing to be separated from: give "
        "another muscle or a --fixed bone");
  }
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < args.muscles.size(); ++i) {
    names.push_back(args.names.empty() ? base_name(args.muscles[i])
                                       : organ_file_stem(args.names[i]));
    if (!seen.insert(names.back()).second) {
      throw std::runtime_error("two muscles are named " + names.back() +
                               ": their outputs would overwrite each other; rename one");
    }
  }
  // Every output is checked before the meshes are read and separated.
  std::vector<std::string> obj_files, vtu_files;
  for (const std::string& name : names) {
    obj_files.push_back(prepare_output_files(args.output_dir, {(name + ".obj").c_str()})[0]);
    vtu_files.push_back(prepare_output_files(args.output_dir, {(name + ".vtu").c_str()})[0]);
  }
  const std::string report_file = prepare_output_files(args.output_dir, {"report.json"})[0];

  SeparationInput input;
  for (std::size_t i = 0; i < names.size(); ++i)
    input.muscles.push_back(read_separation_muscle(names[i], args.muscles[i], std::cout));
  for (const std::string& path : args.bones)
    input.bones.push_back(read_fixed_bone(base_name(path), path));

  const SeparationResult result = separate_input(input, args.settings);

  std::vector<SeparatedFiles> report_files;
  for (std::size_t i = 0; i < names.size(); ++i) {
    write_separated_muscle(input.muscles[i], result.muscles[i].vertices,
                           {obj_files[i], vtu_files[i]});
    report_files.push_back({names[i] + ".obj", names[i] + ".vtu"});
  }
  write_separation_report(report_file, input, result, args.settings, report_files);
  for (const std::string& line : separation_summary_lines(input, result)) std::cout << line << '\n';
  std::cout << "wrote " << names.size() << " muscles and " << report_file << " (gap " << result.gap
            << " mm)\n";
  if (!result.separated()) {
    std::cerr << "plasticfit-cli: separate: overlaps remain (see " << report_file
              << "); wrote the result\n";
    throw CLI::RuntimeError(2);
  }
}

}  // namespace

void add_separate_command(CLI::App& app) {
  auto args = std::make_shared<SeparateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "separate", "Remove the overlaps between fitted muscles and against fixed bones");
  cmd->add_option("muscles", args->muscles,
                  "Muscles in processing order: tet meshes (.vtu, .vtk, .node, .veg) or closed "
                  "surfaces, which are tetrahedralized first")
      ->required()
      ->expected(1, -1);
  cmd->add_option("--fixed", args->bones, "A bone (closed surface) that does not move; repeatable");
  cmd->add_option("--name", args->names,
                  "Name of a muscle, one per muscle in their order (default: the file's base "
                  "name); its outputs are <name>.obj and .vtu");
  cmd->add_option("--rings", args->settings.rings, "Rings of tets around the overlap that may move")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--gap", args->settings.gap,
                  "Gap between separated surfaces in mm (0: a tenth of the mean edge length)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("-o,--output", args->output_dir,
                  "Folder for <name>.obj, <name>.vtu per muscle and report.json")
      ->required();
  cmd->callback([args] { run_separate(*args); });
}

}  // namespace pf::cli
