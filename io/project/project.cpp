#include "io/project/project.h"

#include "io/atomic_file.h"
#include "io/file_error.h"
#include "io/markers/marker_io.h"
#include "io/project/project_json.h"

#include <cctype>
#include <filesystem>
#include <set>
#include <iostream>
#include <stdexcept>
#include <system_error>

namespace pf {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

fs::path folder_of(const std::string& path) {
  return fs::absolute(fs::path(path)).lexically_normal().parent_path();
}

bool exists(const std::string& path) {
  std::error_code error;
  return fs::exists(path, error);
}

// One marker file per kind: the kind's markers, and nothing else (a landmarks file that holds
// ICP markers would lose them on the next save).
void read_marker_kind(const std::string& file, const char* kind, MarkerSet& into,
                      std::vector<std::string>& warnings) {
  MarkerSet read = read_markups_json(file, warnings);
  const auto others = [&](std::size_t count, const char* other) {
    if (count > 0) {
      throw FileError(file, "holds " + std::to_string(count) + " " + other +
                                ", but the project names it as the organ's " + kind +
                                " file: move them to a file of their own");
    }
  };
  if (std::string(kind) == "landmarks") {
    others(read.icp.size(), "ICP markers");
    others(read.attachments.size(), "attachments");
    into.landmarks = std::move(read.landmarks);
  } else if (std::string(kind) == "icp") {
    others(read.landmarks.size(), "landmarks");
    others(read.attachments.size(), "attachments");
    into.icp = std::move(read.icp);
  } else {
    others(read.landmarks.size(), "landmarks");
    others(read.icp.size(), "ICP markers");
    into.attachments = std::move(read.attachments);
  }
}

}  // namespace

std::string organ_file_stem(const std::string& name) {
  std::string stem;
  for (const char c : name) {
    const bool plain = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ||
                       (c == '.' && !stem.empty());
    stem += plain ? c : '_';
  }
  return stem.empty() ? "organ" : stem;
}

const Organ& Project::organ(const std::string& name) const {
  for (const Organ& o : organs) {
    if (o.name == name) return o;
  }
  std::string names;
  for (const Organ& o : organs) names += (names.empty() ? "'" : ", '") + o.name + "'";
  throw std::invalid_argument(
      "no organ '" + name + "' in the project (organs: " + (names.empty() ? "none" : names) + ")");
}

Organ& Project::organ(const std::string& name) {
  return const_cast<Organ&>(static_cast<const Project&>(*this).organ(name));
}

Project read_project(const std::string& path, std::vector<std::string>& warnings) {
  json root;
  try {
    root = json::parse(read_text_file(path));
  } catch (const json::exception& e) {
    throw FileError(path, std::string("not a project file: not valid JSON (") + e.what() + ")");
  }
  Project project = project_from_json(root, folder_of(path), path);

  std::string missing;
  const auto need = [&](const std::string& file, const std::string& what) {
    if (!file.empty() && !exists(file)) missing += "\n  " + file + " (" + what + ")";
  };
  need(project.scan.path, "the scan");
  for (const Organ& organ : project.organs) {
    const std::string of = " of organ '" + organ.name + "'";
    need(organ.template_path, "the template" + of);
    need(organ.high_resolution_surface, "the high-resolution surface" + of);
    need(organ.marker_files.landmarks, "the landmarks" + of);
    need(organ.marker_files.icp, "the ICP markers" + of);
    need(organ.marker_files.attachments, "the attachments" + of);
  }
  for (const Bone& bone : project.bones) {
    need(bone.mesh, "the mesh of bone '" + bone.name + "'");
    need(bone.patient_mesh, "the patient mesh of bone '" + bone.name + "'");
  }
  if (!missing.empty()) throw FileError(path, "files named by the project are missing:" + missing);

  for (Organ& organ : project.organs) {
    const OrganMarkerFiles& files = organ.marker_files;
    if (!files.landmarks.empty()) {
      read_marker_kind(files.landmarks, "landmarks", organ.markers, warnings);
    }
    if (!files.icp.empty()) read_marker_kind(files.icp, "icp", organ.markers, warnings);
    if (!files.attachments.empty()) {
      read_marker_kind(files.attachments, "attachments", organ.markers, warnings);
    }
    const std::size_t vertices = organ.attachment_bone_vertices.size();
    if (vertices > 0 && vertices != organ.markers.attachments.size()) {
      warnings.push_back(path + ": warning: organ '" + organ.name + "' names bone vertices for " +
                         std::to_string(vertices) + " attachments, but its attachments file " +
                         files.attachments + " holds " +
                         std::to_string(organ.markers.attachments.size()) +
                         " (edited elsewhere?): its attachments are kept without their bone "
                         "vertices, so a patient bone no longer moves them");
      organ.attachment_bone_vertices.clear();
    }
    for (std::string* result :
         {&organ.result.surface, &organ.result.tet_mesh, &organ.result.report}) {
      if (!result->empty() && !exists(*result)) {
        warnings.push_back(path + ": warning: result " + *result + " of organ '" + organ.name +
                           "' is missing; the organ has no result until it is fitted again");
        result->clear();
      }
    }
  }
  return project;
}

Project read_project(const std::string& path) {
  std::vector<std::string> warnings;
  Project project = read_project(path, warnings);
  for (const std::string& warning : warnings) std::cerr << warning << '\n';
  return project;
}

std::string project_file_text(const std::string& path, const Project& project) {
  return project_json(project, folder_of(path)).dump(2) + "\n";
}

void save_project(const std::string& path, Project& project) {
  require_replaceable(path);
  const fs::path dir = folder_of(path);
  std::set<std::string> used;
  for (const Organ& organ : project.organs) {
    used.insert(
        {organ.marker_files.landmarks, organ.marker_files.icp, organ.marker_files.attachments});
  }
  for (Organ& organ : project.organs) {
    const auto save_kind = [&](std::string& file, const char* kind, MarkerSet only) {
      if (file.empty()) {
        if (only.empty()) return;
        // Organs whose names differ only in punctuation must not share a file.
        const std::string stem = organ_file_stem(organ.name);
        for (int n = 1; file.empty() || used.count(file); ++n) {
          const std::string suffix = n == 1 ? "" : "-" + std::to_string(n);
          file = (dir / (stem + suffix + "." + kind + ".mrk.json")).string();
        }
        used.insert(file);
      }
      write_markups_json(file, only);
    };
    save_kind(organ.marker_files.landmarks, "landmarks",
              MarkerSet{organ.markers.landmarks, {}, {}});
    save_kind(organ.marker_files.icp, "icp", MarkerSet{{}, organ.markers.icp, {}});
    save_kind(organ.marker_files.attachments, "attachments",
              MarkerSet{{}, {}, organ.markers.attachments});
  }
  const std::string text = project_file_text(path, project);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace pf
