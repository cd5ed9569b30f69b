#pragma once
// The overlap removal step (paper §4.1.4) as `plasticfit-cli separate` and the app run it: the
// muscles read as templates are (a tet mesh, or a closed surface meshed first), the fixed bones
// as closed surfaces, pf::separate_muscles with the caller's settings, each muscle written with
// its input's vertex order and faces, and the report (JSON, and one line per overlapping pair).
#include "core/contact/contact_separation.h"
#include "core/geometry/embedded_surface.h"
#include "core/types/mesh.h"
#include "io/project/project.h"

#include <ostream>
#include <string>
#include <vector>

namespace pf {

struct SeparationMuscle {
  std::string name;         // the organ's name, or the file's base name
  std::string input;        // the file it was read from
  Mesh mesh;                // tets with their boundary triangles
  EmbeddedSurface surface;  // the input's surface, carried by the tets
};

struct SeparationBone {
  std::string name;
  std::string input;
  Mesh surface;  // closed, outward-facing triangles
};

struct SeparationInput {
  std::vector<SeparationMuscle> muscles;  // in processing order
  std::vector<SeparationBone> bones;
};

// A muscle as a template is read (app/fit_job/template_loading.h), except that a tet mesh (a
// fit's result) is used as it is. Throws pf::FileError or std::runtime_error naming `path`.
SeparationMuscle read_separation_muscle(const std::string& name, const std::string& path,
                                        std::ostream& notes);

// A bone as a closed surface: a surface file, or the boundary of a tet mesh; an inward-facing
// surface is flipped. Throws pf::FileError naming `path` for an open or non-manifold surface.
SeparationBone read_fixed_bone(const std::string& name, const std::string& path);

// The surface a fixed bone is separated against: the patient's bone when the project has it,
// else the bone's mesh.
const std::string& fixed_bone_mesh(const Bone& bone);

// A project's organs that have a fit result (its tet mesh, else its surface), in project order,
// and its fixed bones (the patient's bone when the project has it, else the bone mesh). Organs
// without a result and bones that may move are left out, with a line each on `notes`.
SeparationInput project_separation_input(const Project& project, std::ostream& notes);

// separate_muscles on the input's meshes.
SeparationResult separate_input(const SeparationInput& input, const SeparationSettings& settings);

// True when the project has two organs with a fit result, or one and a fixed bone.
bool can_separate(const Project& project);

// The app's entry point: project_separation_input, then separate_muscles. Throws
// std::invalid_argument when fewer than two organs with results and no organ with a bone are
// left to separate, and whatever reading or separate_muscles throws.
struct ProjectSeparation {
  SeparationInput input;
  SeparationResult result;
};
ProjectSeparation separate_project_organs(const Project& project,
                                          const SeparationSettings& settings, std::ostream& notes);

// The name of the pair's second organ: a muscle's or a bone's.
const std::string& second_name(const SeparationInput& input, const PairSeparation& pair);

// Where a separated muscle goes: its surface (the input surface's vertex order and faces) and its
// tet mesh (the input's tets, point and cell arrays, at the separated positions).
struct SeparatedFiles {
  std::string surface, tet_mesh;
};

// The muscle's input surface where its tets at `vertices` (positions of its tet-mesh vertices)
// put it.
Mesh separated_surface(const SeparationMuscle& muscle, const Vertices& vertices);
Mesh separated_tet_mesh(const SeparationMuscle& muscle, const Vertices& vertices);

// Writes both files, each atomically. Throws pf::FileError naming the file.
void write_separated_muscle(const SeparationMuscle& muscle, const Vertices& vertices,
                            const SeparatedFiles& files);

// report.json: the settings and gap, per muscle its files (as given in `outputs`, one per
// muscle), tets moved, displacement and tet quality, per pair the overlap before and after.
void write_separation_report(const std::string& path, const SeparationInput& input,
                             const SeparationResult& result, const SeparationSettings& settings,
                             const std::vector<SeparatedFiles>& outputs);

// "a / b: 12 triangles inside, depth 2 mm -> 0, depth 0 mm; 340 tets moved, max displacement
// 1.1 mm", one per pair that overlapped before or after.
std::vector<std::string> separation_summary_lines(const SeparationInput& input,
                                                  const SeparationResult& result);

// New result files for each separated organ beside its current result, never an existing file:
// "<result stem>.separated.obj" and ".vtu", or "-2", "-3", ... when those exist. The fit report
// stays the organ's report. One per muscle of `input`, which came from `project`.
std::vector<OrganResult> separated_result_files(const Project& project,
                                                const SeparationInput& input);

// Where the app writes the report of a separation with these new result files:
// "separation_report.json" (or "-2", ...: never an existing file) beside the first of them.
std::string separation_report_file(const std::vector<OrganResult>& separated);

}  // namespace pf
