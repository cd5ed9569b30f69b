#include "io/fit_case/fit_case.h"

#include "io/atomic_file.h"
#include "io/file_error.h"
#include "io/fit_case/fit_settings_json.h"
#include "io/markers/marker_io.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <vector>

namespace pf {

namespace {

namespace fs = std::filesystem;
// ordered: markers are appended in the order the case file names them.
using json = nlohmann::ordered_json;

constexpr std::array<const char*, 4> kTemplateNames = {"template.obj", "template.stl",
                                                       "template.ply", "template.vtu"};
constexpr std::array<const char*, 8> kCaseKeys = {"template",
                                                  "landmarks",
                                                  "icp",
                                                  "attachments",
                                                  "markers",
                                                  "settings",
                                                  "high_resolution_surface",
                                                  "resume_from"};

bool ends_with(const std::string& path, const std::string& suffix) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower.size() >= suffix.size() &&
         lower.compare(lower.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool is_file(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

template <class T>
void append(std::vector<T>& to, const std::vector<T>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

void append(MarkerSet& to, const MarkerSet& from) {
  append(to.landmarks, from.landmarks);
  append(to.icp, from.icp);
  append(to.attachments, from.attachments);
}

json parse_json_file(const std::string& path) {
  try {
    return json::parse(read_text_file(path));
  } catch (const json::exception& e) {
    throw FileError(path, std::string("not valid JSON: ") + e.what());
  }
}

// The folder form: fixed file names.
FitCase read_case_folder(const std::string& folder) {
  FitCase fit_case;
  fit_case.path = folder;
  const fs::path dir(folder);
  std::vector<std::string> templates;
  for (const char* name : kTemplateNames) {
    if (is_file(dir / name)) templates.push_back((dir / name).string());
  }
  if (templates.empty()) {
    throw FileError(folder,
                    "no template: the case folder needs template.obj, template.stl, "
                    "template.ply or template.vtu");
  }
  if (templates.size() > 1) {
    throw FileError(folder,
                    "several templates (" + templates[0] + ", " + templates[1] + "): keep one");
  }
  fit_case.template_path = templates.front();
  if (is_file(dir / "landmarks.csv")) {
    fit_case.markers.landmarks = read_pair_csv((dir / "landmarks.csv").string());
  }
  if (is_file(dir / "icp.csv")) fit_case.markers.icp = read_point_csv((dir / "icp.csv").string());
  if (is_file(dir / "attachments.csv")) {
    fit_case.markers.attachments = read_pair_csv((dir / "attachments.csv").string());
  }
  if (is_file(dir / "markers.mrk.json")) {
    append(fit_case.markers, read_markups_json((dir / "markers.mrk.json").string()));
  }
  const fs::path settings = dir / "plasticfit.json";
  if (is_file(settings)) {
    read_fit_settings(parse_json_file(settings.string()), settings.string(), fit_case.settings);
  }
  return fit_case;
}

// The JSON form: files named relative to the case file.
class CaseFile {
 public:
  explicit CaseFile(std::string path) : path_(std::move(path)) {}

  std::string path_of(const json& value, const std::string& key) const {
    if (!value.is_string() || value.get<std::string>().empty()) {
      throw FileError(path_, "'" + key + "' must name a file, not " + value.dump());
    }
    const fs::path named(value.get<std::string>());
    if (named.is_absolute()) return named.string();
    return (fs::path(path_).parent_path() / named).lexically_normal().string();
  }

  std::string existing_file(const json& value, const std::string& key) const {
    const std::string file = path_of(value, key);
    if (!is_file(file)) throw FileError(path_, "'" + key + "': no such file " + file);
    return file;
  }

  std::vector<std::string> existing_files(const json& value, const std::string& key) const {
    std::vector<std::string> files;
    if (!value.is_array()) return {existing_file(value, key)};
    for (const json& item : value) files.push_back(existing_file(item, key));
    return files;
  }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::vector<MarkerPair> read_pair_file(const std::string& file, const std::string& key,
                                       std::vector<MarkerPair> MarkerSet::*kind) {
  if (ends_with(file, ".csv")) return read_pair_csv(file);
  if (ends_with(file, ".mrk.json")) {
    std::vector<MarkerPair> pairs = read_markups_json(file).*kind;
    if (pairs.empty()) throw FileError(file, "holds no " + key + " (named as '" + key + "')");
    return pairs;
  }
  throw FileError(file, "'" + key + "' takes .csv or .mrk.json files");
}

std::vector<MarkerPoint> read_icp_file(const std::string& file) {
  if (ends_with(file, ".csv")) return read_point_csv(file);
  if (ends_with(file, ".fcsv")) return read_fcsv(file);
  if (ends_with(file, ".mrk.json")) {
    std::vector<MarkerPoint> points = read_markups_json(file).icp;
    if (points.empty()) throw FileError(file, "holds no ICP markers (named as 'icp')");
    return points;
  }
  throw FileError(file, "'icp' takes .csv, .fcsv or .mrk.json files");
}

FitCase read_case_file(const std::string& path) {
  const json root = parse_json_file(path);
  if (!root.is_object()) throw FileError(path, "a case file must hold a JSON object");
  const CaseFile file(path);
  FitCase fit_case;
  fit_case.path = path;
  for (const auto& [key, value] : root.items()) {
    if (std::find(kCaseKeys.begin(), kCaseKeys.end(), key) == kCaseKeys.end()) {
      std::string keys;
      for (const char* known : kCaseKeys) keys += (keys.empty() ? "" : ", ") + std::string(known);
      throw FileError(path, "unknown key '" + key + "' (keys: " + keys + ")");
    }
    if (key == "template") {
      fit_case.template_path = file.existing_file(value, key);
    } else if (key == "landmarks") {
      for (const std::string& f : file.existing_files(value, key)) {
        append(fit_case.markers.landmarks, read_pair_file(f, key, &MarkerSet::landmarks));
      }
    } else if (key == "attachments") {
      for (const std::string& f : file.existing_files(value, key)) {
        append(fit_case.markers.attachments, read_pair_file(f, key, &MarkerSet::attachments));
      }
    } else if (key == "icp") {
      for (const std::string& f : file.existing_files(value, key)) {
        append(fit_case.markers.icp, read_icp_file(f));
      }
    } else if (key == "markers") {
      for (const std::string& f : file.existing_files(value, key)) {
        if (!ends_with(f, ".mrk.json")) {
          throw FileError(f,
                          "'markers' takes .mrk.json files; name CSVs under 'landmarks', "
                          "'icp' or 'attachments'");
        }
        append(fit_case.markers, read_markups_json(f));
      }
    } else if (key == "settings") {
      read_fit_settings(value, path, fit_case.settings);
    } else if (key == "high_resolution_surface") {
      fit_case.high_resolution_surface = file.existing_file(value, key);
    } else {
      fit_case.resume_from = file.existing_file(value, key);
    }
  }
  if (fit_case.template_path.empty()) {
    throw FileError(path, "no template: the case file needs \"template\": \"<mesh file>\"");
  }
  return fit_case;
}

}  // namespace

FitCase read_fit_case(const std::string& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) {
    throw FileError(path,
                    "no such case: expected a folder holding template.obj and marker "
                    "files, or a JSON case file");
  }
  FitCase fit_case = fs::is_directory(status) ? read_case_folder(path) : read_case_file(path);
  if (fit_case.markers.empty()) {
    throw FileError(path, "no markers: the case needs landmarks, ICP markers or attachments");
  }
  return fit_case;
}

FitInput fit_input(const FitCase& fit_case, SimulationMesh mesh, Eigen::VectorXd initial_s) {
  FitInput input;
  input.tet_mesh = std::move(mesh.tets);
  input.surface = std::move(mesh.surface);
  input.meshing = std::move(mesh.report);
  input.landmarks = fit_case.markers.landmarks;
  input.attachments = fit_case.markers.attachments;
  for (const MarkerPoint& m : fit_case.markers.icp) {
    input.icp_targets.push_back(m.position);
    input.icp_labels.push_back(m.label);
  }
  input.initial_s = std::move(initial_s);
  return input;
}

}  // namespace pf
