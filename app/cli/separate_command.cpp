// `separate MESH_A MESH_B [MESH_C ...] [--fixed BONE]... -o OUTDIR`: removes the overlaps between
// fitted muscles and against fixed bones (paper §4.1.4), writing every muscle as
// OUTDIR/<name>.obj (its input surface's vertex order and faces) and .vtu, and report.json.
#include "app/cli/commands.h"
#include "app/fit_job/output_folder.h"
#include "app/fit_job/template_loading.h"
#include "core/contact_separation.h"
#include "core/mesh_topology.h"
#include "core/tet_boundary.h"
#include "io/atomic_file.h"
#include "io/file_error.h"
#include "io/mesh/mesh_io.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace pf::cli {

namespace {

struct SeparateArgs {
  std::vector<std::string> muscles;
  std::vector<std::string> bones;
  std::string output_dir;
  SeparationSettings settings;
};

std::string base_name(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

// A bone as a closed surface: a surface file, or the boundary of a tet mesh.
Mesh load_bone(const std::string& path) {
  Mesh bone = read_mesh(path);
  if (bone.triangles.rows() == 0 && bone.has_tets()) bone.triangles = boundary_triangles(bone.tets);
  if (bone.triangles.rows() == 0) throw FileError(path, "the bone has no triangles");
  const SurfaceTopology topology = analyze_surface(bone.vertices, bone.triangles);
  if (!topology.closed_manifold()) {
    throw FileError(path,
                    "a fixed bone must be a closed surface, but it has " + topology.describe());
  }
  if (enclosed_volume(bone.vertices, bone.triangles) < 0.0) {
    bone.triangles.col(1).swap(bone.triangles.col(2));
  }
  Mesh surface;
  surface.vertices = bone.vertices;
  surface.triangles = bone.triangles;
  return surface;
}

nlohmann::json overlap_json(const Overlap& o) {
  return {{"first_triangles_inside", o.first_triangles},
          {"second_triangles_inside", o.second_triangles},
          {"max_depth_mm", o.max_depth}};
}

nlohmann::json report_json(const SeparateArgs& args, const std::vector<std::string>& names,
                           const std::vector<Mesh>& muscles, const SeparationResult& result) {
  nlohmann::json report;
  report["settings"] = {{"rings", args.settings.rings},
                        {"gap_mm", result.gap},
                        {"poisson_ratio", args.settings.poisson_ratio}};
  report["separated"] = result.separated();
  nlohmann::json muscle_list = nlohmann::json::array();
  for (std::size_t i = 0; i < muscles.size(); ++i) {
    const MuscleSeparation& m = result.muscles[i];
    muscle_list.push_back({{"name", names[i]},
                           {"input", args.muscles[i]},
                           {"surface", names[i] + ".obj"},
                           {"tet_mesh", names[i] + ".vtu"},
                           {"vertices", muscles[i].vertices.rows()},
                           {"tets", muscles[i].tets.rows()},
                           {"tets_moved", m.tets_moved},
                           {"max_displacement_mm", m.max_displacement},
                           {"min_dihedral_degrees_before", m.before.min_dihedral_degrees},
                           {"min_dihedral_degrees_after", m.after.min_dihedral_degrees},
                           {"inverted_tets_after", m.after.inverted}});
  }
  report["muscles"] = muscle_list;
  nlohmann::json pairs = nlohmann::json::array();
  for (const PairSeparation& p : result.pairs) {
    nlohmann::json pair = {
        {"first", names[p.first]},
        {"second", p.against_bone ? base_name(args.bones[p.second]) : names[p.second]},
        {"against_bone", p.against_bone},
        {"before", overlap_json(p.before)},
        {"after", overlap_json(p.after)},
        {"tets_moved", p.tets_moved},
        {"first_max_displacement_mm", p.first_max_displacement},
        {"second_max_displacement_mm", p.second_max_displacement},
        {"contact_iterations", p.contact_iterations}};
    if (p.tets_moved > 0) {
      pair["min_dihedral_degrees_before"] = p.min_dihedral_before;
      pair["min_dihedral_degrees_after"] = p.min_dihedral_after;
    }
    if (!p.note.empty()) pair["note"] = p.note;
    pairs.push_back(pair);
  }
  report["pairs"] = pairs;
  return report;
}

void run_separate(const SeparateArgs& args) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (const std::string& path : args.muscles) {
    names.push_back(base_name(path));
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

  std::vector<Mesh> muscles;
  for (const std::string& path : args.muscles)
    muscles.push_back(load_template_tet_mesh(path, TetMeshOptions{}, std::cout));
  std::vector<Mesh> bones;
  for (const std::string& path : args.bones) bones.push_back(load_bone(path));

  const SeparationResult result = separate_muscles(muscles, bones, args.settings);

  for (std::size_t i = 0; i < muscles.size(); ++i) {
    write_mesh(obj_files[i], template_surface(muscles[i], result.muscles[i].vertices));
    Mesh moved = muscles[i];
    moved.vertices = result.muscles[i].vertices;
    write_mesh(vtu_files[i], moved);
  }
  write_file_atomically(report_file, [&](std::ostream& out) {
    out << std::setw(2) << report_json(args, names, muscles, result) << '\n';
  });

  for (const PairSeparation& p : result.pairs) {
    if (!p.before.any() && !p.after.any()) continue;
    std::cout << names[p.first] << " / "
              << (p.against_bone ? base_name(args.bones[p.second]) : names[p.second]) << ": "
              << p.before.first_triangles + p.before.second_triangles << " triangles inside, depth "
              << p.before.max_depth << " mm -> "
              << p.after.first_triangles + p.after.second_triangles << ", depth "
              << p.after.max_depth << " mm; " << p.tets_moved << " tets moved, max displacement "
              << std::max(p.first_max_displacement, p.second_max_displacement) << " mm"
              << (p.note.empty() ? "" : " (" + p.note + ")") << '\n';
  }
  std::cout << "wrote " << muscles.size() << " muscles and " << report_file << " (gap "
            << result.gap << " mm)\n";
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
      ->expected(2, -1);
  cmd->add_option("--fixed", args->bones, "A bone (closed surface) that does not move; repeatable");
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
