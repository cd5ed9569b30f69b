#include "app/fit_job/project_fit_case.h"

#include "io/file_error.h"

#include <filesystem>
#include <set>

namespace pf {

namespace fs = std::filesystem;

bool is_project_file(const std::string& path) {
  return fs::path(path).extension() == kProjectExtension;
}

FitCase organ_fit_case(const std::string& project_path, const Organ& organ) {
  if (organ.markers.empty()) {
    throw FileError(project_path, "organ '" + organ.name +
                                      "' has no markers: place landmarks, ICP markers or "
                                      "attachments before fitting it");
  }
  FitCase fit_case;
  fit_case.path = project_path;
  fit_case.template_path = organ.template_path;
  fit_case.markers = organ.markers;
  fit_case.settings = organ.settings;
  fit_case.high_resolution_surface = organ.high_resolution_surface;
  return fit_case;
}

std::string default_results_dir(const std::string& project_path) {
  return (fs::absolute(project_path).parent_path() / "results").lexically_normal().string();
}

std::vector<std::string> organ_output_dirs(const std::string& results_dir, const Project& project) {
  std::vector<std::string> dirs;
  std::set<std::string> used;
  for (const Organ& organ : project.organs) {
    const std::string stem = organ_file_stem(organ.name);
    std::string name = stem;
    for (int n = 2; used.count(name); ++n) name = stem + "-" + std::to_string(n);
    used.insert(name);
    dirs.push_back((fs::path(results_dir) / name).string());
  }
  return dirs;
}

}  // namespace pf
