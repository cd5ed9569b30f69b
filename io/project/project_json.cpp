#include "io/project/project_json.h"

#include "io/file_error.h"
#include "io/fit_case/fit_settings_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <vector>

namespace pf {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

constexpr const char* kFormatName = "plasticfit-project";

// One object of the project file, named by where it sits ("organs[1].markers") in messages.
class Fields {
 public:
  Fields(const json& value, std::string where, const std::string& file,
         std::initializer_list<const char*> keys)
      : value_(value), where_(std::move(where)), file_(file) {
    if (!value.is_object()) fail("must be a JSON object, not " + value.dump());
    for (const auto& item : value.items()) {
      bool known = false;
      std::string allowed;
      for (const char* key : keys) {
        known = known || item.key() == key;
        allowed += (allowed.empty() ? "" : ", ") + std::string(key);
      }
      if (!known) {
        throw FileError(
            file_, "unknown key '" + item.key() + "' in " + where_ + " (allowed: " + allowed + ")");
      }
    }
  }

  const json* optional(const char* key) const {
    const auto it = value_.find(key);
    return it == value_.end() ? nullptr : &*it;
  }

  const json& required(const char* key) const {
    const json* value = optional(key);
    if (!value) throw FileError(file_, "missing key '" + place(key) + "'");
    return *value;
  }

  std::string text(const char* key, bool needed) const {
    const json* value = needed ? &required(key) : optional(key);
    if (!value) return {};
    if (!value->is_string() || (needed && value->get<std::string>().empty())) {
      throw FileError(file_, "'" + place(key) + "' must be " +
                                 (needed ? "a non-empty string" : "a string") + ", not " +
                                 value->dump());
    }
    return value->get<std::string>();
  }

  std::string path(const char* key, bool needed, const fs::path& dir) const {
    const std::string written = text(key, needed);
    return written.empty() ? written : resolved_path(written, dir);
  }

  bool boolean(const char* key, bool fallback) const {
    const json* value = optional(key);
    if (!value) return fallback;
    if (!value->is_boolean()) {
      throw FileError(file_, "'" + place(key) + "' must be true or false, not " + value->dump());
    }
    return value->get<bool>();
  }

  Eigen::Vector3d point(const char* key) const {
    const json& value = required(key);
    const bool valid = value.is_array() && value.size() == 3 &&
                       std::all_of(value.begin(), value.end(), [](const json& c) {
                         return c.is_number() && std::isfinite(c.get<double>());
                       });
    if (!valid) {
      throw FileError(file_, "'" + place(key) + "' must be [x, y, z] in mm, not " + value.dump());
    }
    return {value[0].get<double>(), value[1].get<double>(), value[2].get<double>()};
  }

  int integer(const json& value, const std::string& where) const {
    if (!value.is_number_integer() || value.get<long long>() < -1 ||
        value.get<long long>() > std::numeric_limits<int>::max()) {
      throw FileError(
          file_, "'" + where + "' must be a vertex number (-1: not known), not " + value.dump());
    }
    return value.get<int>();
  }

  const json& array(const char* key, bool needed) const {
    static const json empty = json::array();
    const json* value = needed ? &required(key) : optional(key);
    if (!value) return empty;
    if (!value->is_array()) {
      throw FileError(file_, "'" + place(key) + "' must be a list, not " + value->dump());
    }
    return *value;
  }

  std::string place(const char* key) const { return where_.empty() ? key : where_ + "." + key; }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw FileError(file_, (where_.empty() ? std::string("the project") : where_) + " " + problem);
  }

  const json& value_;
  std::string where_;
  const std::string& file_;
};

std::string color_text(const std::array<std::uint8_t, 3>& color) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", color[0], color[1], color[2]);
  return text;
}

std::array<std::uint8_t, 3> parse_color(const std::string& text, const std::string& where,
                                        const std::string& file) {
  std::array<std::uint8_t, 3> color{};
  bool valid = text.size() == 7 && text[0] == '#';
  for (int c = 0; valid && c < 3; ++c) {
    const std::string hex = text.substr(1 + 2 * c, 2);
    valid = hex.find_first_not_of("0123456789abcdefABCDEF") == std::string::npos;
    if (valid) color[c] = static_cast<std::uint8_t>(std::stoi(hex, nullptr, 16));
  }
  if (!valid) throw FileError(file, "'" + where + "' must be \"#rrggbb\", not \"" + text + "\"");
  return color;
}

Organ read_organ(const json& value, const std::string& where, const fs::path& dir,
                 const std::string& file) {
  const Fields fields(
      value, where, file,
      {"name", "template", "high_resolution_surface", "markers", "attachment_bone_vertices",
       "unfinished_landmark", "settings", "result", "color"});
  Organ organ;
  organ.name = fields.text("name", true);
  organ.template_path = fields.path("template", true, dir);
  organ.high_resolution_surface = fields.path("high_resolution_surface", false, dir);
  if (const json* markers = fields.optional("markers")) {
    const Fields files(*markers, fields.place("markers"), file,
                       {"landmarks", "icp", "attachments"});
    organ.marker_files = {files.path("landmarks", false, dir), files.path("icp", false, dir),
                          files.path("attachments", false, dir)};
  }
  if (fields.optional("attachment_bone_vertices")) {
    organ.attachment_bone_vertices =
        bone_vertices_from_json(fields.array("attachment_bone_vertices", true),
                                fields.place("attachment_bone_vertices"), file);
  }
  if (const json* unfinished = fields.optional("unfinished_landmark")) {
    const Fields landmark(*unfinished, fields.place("unfinished_landmark"), file,
                          {"label", "template", "locked"});
    organ.unfinished_landmark =
        MarkerPoint{landmark.text("label", false), landmark.point("template"),
                    landmark.boolean("locked", false)};
  }
  if (const json* settings = fields.optional("settings")) {
    read_fit_settings(*settings, file, organ.settings);
  }
  if (const json* result = fields.optional("result")) {
    const Fields files(*result, fields.place("result"), file, {"surface", "tet_mesh", "report"});
    organ.result = {files.path("surface", false, dir), files.path("tet_mesh", false, dir),
                    files.path("report", false, dir)};
  }
  const std::string color = fields.text("color", false);
  if (!color.empty()) organ.color = parse_color(color, fields.place("color"), file);
  return organ;
}

Bone read_bone(const json& value, const std::string& where, const fs::path& dir,
               const std::string& file) {
  const Fields fields(value, where, file, {"name", "mesh", "patient_mesh", "fixed"});
  return {fields.text("name", true), fields.path("mesh", true, dir),
          fields.path("patient_mesh", false, dir), fields.boolean("fixed", true)};
}

// Adds `key: path` (written relative to `dir`) when the path is set.
void put_path(json& object, const char* key, const std::string& path, const fs::path& dir) {
  if (!path.empty()) object[key] = portable_path(path, dir);
}

}  // namespace

std::string resolved_path(const std::string& written, const fs::path& dir) {
  const fs::path path(written);
  return (path.is_absolute() ? path : dir / path).lexically_normal().string();
}

std::string portable_path(const std::string& path, const fs::path& dir) {
  const fs::path target = fs::absolute(path).lexically_normal();
  const fs::path base = fs::absolute(dir).lexically_normal();
  if (target.root_path() != base.root_path()) return target.string();
  // Sharing only the root ("/usr/..." and "/home/..."): the two move independently.
  const auto first = [](const fs::path& p) {
    const fs::path rel = p.relative_path();
    return rel.empty() ? fs::path() : *rel.begin();
  };
  if (first(target) != first(base)) return target.string();
  const fs::path relative = target.lexically_relative(base);
  return relative.empty() ? target.string() : relative.generic_string();
}

json bone_vertices_json(const std::vector<BoneVertex>& vertices) {
  json runs = json::array();
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (i == 0 || vertices[i].bone != vertices[i - 1].bone) {
      runs.push_back({{"bone", vertices[i].bone}, {"vertices", json::array()}});
    }
    runs.back()["vertices"].push_back(vertices[i].vertex);
  }
  return runs;
}

std::vector<BoneVertex> bone_vertices_from_json(const json& runs, const std::string& where,
                                                const std::string& file) {
  if (!runs.is_array()) throw FileError(file, "'" + where + "' must be a list, not " + runs.dump());
  std::vector<BoneVertex> vertices;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const std::string run_where = where + "[" + std::to_string(r) + "]";
    const Fields run(runs[r], run_where, file, {"bone", "vertices"});
    const std::string bone = run.text("bone", false);
    for (const json& vertex : run.array("vertices", true)) {
      vertices.push_back({bone, run.integer(vertex, run.place("vertices"))});
    }
  }
  return vertices;
}

json project_json(const Project& project, const fs::path& dir) {
  json root = {{"format", kFormatName}, {"version", kProjectFormatVersion}};
  if (!project.scan.path.empty()) {
    json scan = json::object();
    put_path(scan, "path", project.scan.path, dir);
    if (!project.scan.series_uid.empty()) scan["series_uid"] = project.scan.series_uid;
    root["scan"] = scan;
  }
  root["organs"] = json::array();
  for (const Organ& organ : project.organs) {
    json item = {{"name", organ.name}};
    put_path(item, "template", organ.template_path, dir);
    put_path(item, "high_resolution_surface", organ.high_resolution_surface, dir);
    json markers = json::object();
    put_path(markers, "landmarks", organ.marker_files.landmarks, dir);
    put_path(markers, "icp", organ.marker_files.icp, dir);
    put_path(markers, "attachments", organ.marker_files.attachments, dir);
    if (!markers.empty()) item["markers"] = markers;
    const auto& bone_vertices = organ.attachment_bone_vertices;
    if (std::any_of(bone_vertices.begin(), bone_vertices.end(),
                    [](const BoneVertex& v) { return v.known(); })) {
      item["attachment_bone_vertices"] = bone_vertices_json(bone_vertices);
    }
    if (const auto& unfinished = organ.unfinished_landmark) {
      const Eigen::Vector3d& p = unfinished->position;
      item["unfinished_landmark"] = {{"label", unfinished->label},
                                     {"template", json::array({p.x(), p.y(), p.z()})},
                                     {"locked", unfinished->locked}};
    }
    item["settings"] = fit_settings_json(organ.settings);
    json result = json::object();
    put_path(result, "surface", organ.result.surface, dir);
    put_path(result, "tet_mesh", organ.result.tet_mesh, dir);
    put_path(result, "report", organ.result.report, dir);
    if (!result.empty()) item["result"] = result;
    if (organ.color) item["color"] = color_text(*organ.color);
    root["organs"].push_back(item);
  }
  root["bones"] = json::array();
  for (const Bone& bone : project.bones) {
    json item = {{"name", bone.name}};
    put_path(item, "mesh", bone.mesh, dir);
    put_path(item, "patient_mesh", bone.patient_mesh, dir);
    item["fixed"] = bone.fixed;
    root["bones"].push_back(item);
  }
  return root;
}

Project project_from_json(const json& root, const fs::path& dir, const std::string& file) {
  const Fields fields(root, "", file, {"format", "version", "scan", "organs", "bones"});
  const json& format = fields.required("format");
  if (format != kFormatName) {
    throw FileError(file, "not a PlasticFit project (format " + format.dump() + ", expected \"" +
                              kFormatName + "\")");
  }
  const json& version = fields.required("version");
  if (!version.is_number_integer()) {
    throw FileError(file, "'version' must be a whole number, not " + version.dump());
  }
  if (version.get<long>() != kProjectFormatVersion) {
    throw FileError(file, "project format version " + version.dump() +
                              " is not supported (this PlasticFit reads version " +
                              std::to_string(kProjectFormatVersion) +
                              (version.get<long>() > kProjectFormatVersion
                                   ? "; the file was written by a newer PlasticFit)"
                                   : ")"));
  }
  Project project;
  if (const json* scan = fields.optional("scan")) {
    const Fields scan_fields(*scan, "scan", file, {"path", "series_uid"});
    project.scan = {scan_fields.path("path", true, dir), scan_fields.text("series_uid", false)};
  }
  const json& organs = fields.array("organs", true);
  for (std::size_t i = 0; i < organs.size(); ++i) {
    Organ organ = read_organ(organs[i], "organs[" + std::to_string(i) + "]", dir, file);
    for (const Organ& other : project.organs) {
      if (other.name == organ.name) {
        throw FileError(file, "two organs are called '" + organ.name + "': names must differ");
      }
    }
    project.organs.push_back(std::move(organ));
  }
  const json& bones = fields.array("bones", false);
  for (std::size_t i = 0; i < bones.size(); ++i) {
    project.bones.push_back(read_bone(bones[i], "bones[" + std::to_string(i) + "]", dir, file));
  }
  return project;
}

}  // namespace pf
