#include "app/fit_job/muscle_separation.h"

#include "app/fit_job/template_loading.h"
#include "core/geometry/mesh_topology.h"
#include "core/geometry/tet_boundary.h"
#include "io/atomic_file.h"
#include "io/file_error.h"
#include "io/mesh/mesh_io.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace pf {

namespace fs = std::filesystem;

SeparationMuscle read_separation_muscle(const std::string& name, const std::string& path,
                                        std::ostream& notes) {
  SimulationMeshOptions options;
  options.keep_given_tets = true;
  SimulationMesh mesh = load_template(path, options, notes);
  return {name, path, std::move(mesh.tets), std::move(mesh.surface)};
}

SeparationBone read_fixed_bone(const std::string& name, const std::string& path) {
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
  return {name, path, surface};
}

const std::string& fixed_bone_mesh(const Bone& bone) {
  return bone.patient_mesh.empty() ? bone.mesh : bone.patient_mesh;
}

SeparationInput project_separation_input(const Project& project, std::ostream& notes) {
  SeparationInput input;
  for (const Organ& organ : project.organs) {
    const std::string& file =
        organ.result.tet_mesh.empty() ? organ.result.surface : organ.result.tet_mesh;
    if (file.empty()) {
      notes << organ.name << ": no fit result, left as it is\n";
      continue;
    }
    input.muscles.push_back(read_separation_muscle(organ.name, file, notes));
  }
  for (const Bone& bone : project.bones) {
    if (!bone.fixed) {
      notes << bone.name << ": not a fixed bone, left out\n";
      continue;
    }
    input.bones.push_back(read_fixed_bone(bone.name, fixed_bone_mesh(bone)));
  }
  return input;
}

SeparationResult separate_input(const SeparationInput& input, const SeparationSettings& settings) {
  std::vector<Mesh> muscles;
  for (const SeparationMuscle& m : input.muscles) muscles.push_back(m.mesh);
  std::vector<Mesh> bones;
  for (const SeparationBone& b : input.bones) bones.push_back(b.surface);
  return separate_muscles(muscles, bones, settings);
}

bool can_separate(const Project& project) {
  const auto fitted = std::count_if(
      project.organs.begin(), project.organs.end(),
      [](const Organ& o) { return !o.result.tet_mesh.empty() || !o.result.surface.empty(); });
  const bool bone = std::any_of(project.bones.begin(), project.bones.end(),
                                [](const Bone& b) { return b.fixed; });
  return fitted >= 2 || (fitted == 1 && bone);
}

ProjectSeparation separate_project_organs(const Project& project,
                                          const SeparationSettings& settings, std::ostream& notes) {
  ProjectSeparation separation;
  separation.input = project_separation_input(project, notes);
  const std::size_t muscles = separation.input.muscles.size();
  if (muscles < 2 && (muscles == 0 || separation.input.bones.empty())) {
    throw std::invalid_argument(
        "nothing to separate: " + std::to_string(muscles) + " organ(s) with a fit result and " +
        std::to_string(separation.input.bones.size()) +
        " fixed bone(s); separating needs two fitted organs, or one and a bone");
  }
  separation.result = separate_input(separation.input, settings);
  return separation;
}

const std::string& second_name(const SeparationInput& input, const PairSeparation& pair) {
  return pair.against_bone ? input.bones[pair.second].name : input.muscles[pair.second].name;
}

Mesh separated_surface(const SeparationMuscle& muscle, const Vertices& vertices) {
  return deformed_surface(muscle.surface, muscle.mesh, vertices);
}

Mesh separated_tet_mesh(const SeparationMuscle& muscle, const Vertices& vertices) {
  Mesh moved = muscle.mesh;
  moved.vertices = vertices;
  return moved;
}

void write_separated_muscle(const SeparationMuscle& muscle, const Vertices& vertices,
                            const SeparatedFiles& files) {
  write_mesh(files.surface, separated_surface(muscle, vertices));
  write_mesh(files.tet_mesh, separated_tet_mesh(muscle, vertices));
}

namespace {

nlohmann::json overlap_json(const Overlap& o) {
  return {{"first_triangles_inside", o.first_triangles},
          {"second_triangles_inside", o.second_triangles},
          {"max_depth_mm", o.max_depth}};
}

nlohmann::json report_json(const SeparationInput& input, const SeparationResult& result,
                           const SeparationSettings& settings,
                           const std::vector<SeparatedFiles>& outputs) {
  nlohmann::json report;
  report["settings"] = {
      {"rings", settings.rings}, {"gap_mm", result.gap}, {"poisson_ratio", settings.poisson_ratio}};
  report["separated"] = result.separated();
  nlohmann::json muscle_list = nlohmann::json::array();
  for (std::size_t i = 0; i < input.muscles.size(); ++i) {
    const SeparationMuscle& muscle = input.muscles[i];
    const MuscleSeparation& m = result.muscles[i];
    muscle_list.push_back({{"name", muscle.name},
                           {"input", muscle.input},
                           {"surface", outputs[i].surface},
                           {"tet_mesh", outputs[i].tet_mesh},
                           {"vertices", muscle.mesh.vertices.rows()},
                           {"tets", muscle.mesh.tets.rows()},
                           {"tets_moved", m.tets_moved},
                           {"max_displacement_mm", m.max_displacement},
                           {"min_dihedral_degrees_before", m.before.min_dihedral_degrees},
                           {"min_dihedral_degrees_after", m.after.min_dihedral_degrees},
                           {"inverted_tets_after", m.after.inverted}});
  }
  report["muscles"] = muscle_list;
  nlohmann::json pairs = nlohmann::json::array();
  for (const PairSeparation& p : result.pairs) {
    nlohmann::json pair = {{"first", input.muscles[p.first].name},
                           {"second", second_name(input, p)},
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

}  // namespace

void write_separation_report(const std::string& path, const SeparationInput& input,
                             const SeparationResult& result, const SeparationSettings& settings,
                             const std::vector<SeparatedFiles>& outputs) {
  if (outputs.size() != input.muscles.size()) {
    throw std::invalid_argument("write_separation_report: " + std::to_string(outputs.size()) +
                                " outputs for " + std::to_string(input.muscles.size()) +
                                " muscles");
  }
  const nlohmann::json report = report_json(input, result, settings, outputs);
  write_file_atomically(path, [&](std::ostream& out) { out << std::setw(2) << report << '\n'; });
}

std::vector<std::string> separation_summary_lines(const SeparationInput& input,
                                                  const SeparationResult& result) {
  std::vector<std::string> lines;
  for (const PairSeparation& p : result.pairs) {
    if (!p.before.any() && !p.after.any()) continue;
    std::ostringstream line;
    line << input.muscles[p.first].name << " / " << second_name(input, p) << ": "
         << p.before.first_triangles + p.before.second_triangles << " triangles inside, depth "
         << p.before.max_depth << " mm -> " << p.after.first_triangles + p.after.second_triangles
         << ", depth " << p.after.max_depth << " mm; " << p.tets_moved
         << " tets moved, max displacement "
         << std::max(p.first_max_displacement, p.second_max_displacement) << " mm"
         << (p.note.empty() ? "" : " (" + p.note + ")");
    lines.push_back(line.str());
  }
  return lines;
}

std::vector<OrganResult> separated_result_files(const Project& project,
                                                const SeparationInput& input) {
  // A result separated before is "<stem>.separated[-N]": its next separation numbers on.
  static const std::regex separated_suffix(R"(\.separated(-[0-9]+)?$)");
  std::set<std::string> claimed;
  std::vector<OrganResult> files;
  for (const SeparationMuscle& muscle : input.muscles) {
    const Organ& organ = project.organ(muscle.name);
    const fs::path current(organ.result.surface.empty() ? organ.result.tet_mesh
                                                        : organ.result.surface);
    const std::string stem = std::regex_replace(current.stem().string(), separated_suffix, "");
    OrganResult result;
    for (int n = 1;; ++n) {
      const std::string base = stem + ".separated" + (n > 1 ? "-" + std::to_string(n) : "");
      const fs::path surface = current.parent_path() / (base + ".obj");
      const fs::path tet_mesh = current.parent_path() / (base + ".vtu");
      if (fs::exists(surface) || fs::exists(tet_mesh) || claimed.count(surface.string()) ||
          claimed.count(tet_mesh.string()))
        continue;
      result.surface = surface.string();
      result.tet_mesh = tet_mesh.string();
      break;
    }
    claimed.insert(result.surface);
    claimed.insert(result.tet_mesh);
    result.report = organ.result.report;
    files.push_back(result);
  }
  return files;
}

std::string separation_report_file(const std::vector<OrganResult>& separated) {
  if (separated.empty()) throw std::invalid_argument("separation_report_file: no organs");
  const fs::path dir = fs::path(separated.front().surface).parent_path();
  for (int n = 1;; ++n) {
    const fs::path file =
        dir / ("separation_report" + (n > 1 ? "-" + std::to_string(n) : "") + ".json");
    if (!fs::exists(file)) return file.string();
  }
}

}  // namespace pf
