#pragma once
// A PlasticFit project: what the app saves and `plasticfit-cli fit/batch` run. One JSON file
// (`.plasticfit`) holding the scan, the organs (template, markers, settings, result, colour) and
// the bones, with every path relative to the project file; each organ's markers live in
// Slicer .mrk.json files beside it, one per kind. Qt-free.
//
//   { "format": "plasticfit-project", "version": 1,
//     "scan": { "path": "scan/t1.nii.gz", "series_uid": "1.2.840..." },   // optional
//     "organs": [
//       { "name": "biceps", "template": "templates/biceps.obj",
//         "markers": { "landmarks": "biceps.landmarks.mrk.json",          // each optional
//                      "icp": "biceps.icp.mrk.json",
//                      "attachments": "biceps.attachments.mrk.json" },
//         "attachment_bone_vertices": [                                    // optional
//           { "bone": "humerus", "vertices": [812, 813, 840] } ],
//         "unfinished_landmark": { "label": "L4", "template": [1, 2, 3] }, // optional
//         "high_resolution_surface": "templates/biceps_skin.obj",          // optional
//         "settings": { "alpha": 1000, ... },                              // optional
//         "result": { "surface": "results/biceps/result.obj",              // optional
//                     "tet_mesh": "results/biceps/result.vtu",
//                     "report": "results/biceps/report.json" },
//         "color": "#c85050" } ],                                          // optional
//     "bones": [ { "name": "humerus", "mesh": "bones/humerus.obj",
//                  "patient_mesh": "bones/humerus_patient.obj", "fixed": true } ] }
//
// In memory every path is absolute (resolved against the project's folder), so the app uses
// them as they are; writing makes them relative to the file written, which is what lets a
// project folder move as a whole. A path is written absolute only when the file shares nothing
// but the filesystem root (or, on Windows, not even the drive) with the project.
//
// Unknown keys are rejected, naming the key and the keys allowed there: the app rewrites the
// whole file on save, so a key it ignored (a typo such as "organ", or a newer app's field)
// would silently be dropped; a newer format gets a new "version", refused with its number.
#include "core/fit/plastic_fit.h"
#include "core/types/markers.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pf {

inline constexpr int kProjectFormatVersion = 1;
inline constexpr const char* kProjectExtension = ".plasticfit";

struct ProjectScan {
  std::string path;        // a volume file or a DICOM folder; empty: no scan yet
  std::string series_uid;  // the DICOM series in that folder; empty: the only one
};

// Where an organ's markers are saved, one .mrk.json per kind; empty: not saved yet (the next
// save names it "<organ>.<kind>.mrk.json" beside the project).
struct OrganMarkerFiles {
  std::string landmarks, icp, attachments;
};

// The bone vertex an attachment was painted on: vertex `vertex` of the bone named `bone`, whose
// patient mesh (same vertex order) gives the attachment's target. vertex -1: not known (an
// attachment read from a marker file alone).
struct BoneVertex {
  std::string bone;
  int vertex = -1;

  bool known() const { return vertex >= 0; }
  bool operator==(const BoneVertex& other) const {
    return bone == other.bone && vertex == other.vertex;
  }
};

// The files of the organ's last fit (as `fit` writes them); empty: none.
struct OrganResult {
  std::string surface, tet_mesh, report;
};

struct Organ {
  std::string name;  // unique in the project
  std::string template_path;
  std::string high_resolution_surface;  // optional: a surface the fit carries along, UVs kept
  OrganMarkerFiles marker_files;
  MarkerSet markers;  // read from and written to marker_files
  // One per attachment, in the order of markers.attachments; empty when none is known. In the
  // project file as runs of consecutive attachments on one bone ("attachment_bone_vertices"),
  // since the .mrk.json files have no place for it.
  std::vector<BoneVertex> attachment_bone_vertices;
  // A landmark whose template point (`position`) is placed and whose scan point is not yet
  // (between the landmark tool's two clicks): no marker a fit uses, kept so that a reopened or
  // restored project gives it back.
  std::optional<MarkerPoint> unfinished_landmark;
  FitSettings settings;
  OrganResult result;
  // sRGB, "#rrggbb" in the file; none: the viewer's colour for the next mesh.
  std::optional<std::array<std::uint8_t, 3>> color;
};

struct Bone {
  std::string name;
  std::string mesh;          // the bone as it sits in the scan (or the template's bone)
  std::string patient_mesh;  // optional: the patient's bone, same vertex order as `mesh`
  bool fixed = true;         // an obstacle that never moves when organs are separated
};

struct Project {
  ProjectScan scan;
  std::vector<Organ> organs;
  std::vector<Bone> bones;

  // The organ called `name`; throws std::invalid_argument listing the organs when none is.
  const Organ& organ(const std::string& name) const;
  Organ& organ(const std::string& name);
};

// A file or folder name made from an organ's name: letters, digits, '-', '_' and '.' kept,
// anything else '_'.
std::string organ_file_stem(const std::string& name);

// Reads the project file and every organ's marker files. Throws pf::FileError naming the file
// for: not JSON, another format or version, a missing key, a value of the wrong type, an
// unknown key, two organs with one name, a broken marker file (naming that file), and named
// input files that do not exist (the scan, templates, marker files, bone meshes: all listed in
// one message). A missing result file is no error (results are re-made by fitting): it is
// dropped from the organ with a line in `warnings`; so are bone vertices that do not match the
// attachments file (edited elsewhere since): the attachments stay, without their bone vertices.
Project read_project(const std::string& path, std::vector<std::string>& warnings);
Project read_project(const std::string& path);  // warnings to std::cerr

// Saves `project` as `path`: each organ's marker files first (naming new ones, which updates
// `project`), then the project file, each atomically (write, fsync, rename), so a crash leaves
// the old or the new version of every file, never half of one. Throws pf::FileError naming the
// file that could not be written.
void save_project(const std::string& path, Project& project);

// The project file's text for `project` saved as `path` (paths relative to it); what
// save_project writes, without touching any marker file.
std::string project_file_text(const std::string& path, const Project& project);

}  // namespace pf
