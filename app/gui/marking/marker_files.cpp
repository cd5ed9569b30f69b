#include "app/gui/marking/marker_files.h"

#include "io/atomic_file.h"
#include "io/file_error.h"
#include "io/markers/marker_io.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace pf {
namespace {

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

MarkerSet read_marker_file(const std::string& path, std::vector<std::string>& warnings) {
  const std::string name = lowercase(std::filesystem::path(path).filename().string());
  MarkerSet markers;
  if (ends_with(name, ".mrk.json")) return read_markups_json(path, warnings);
  if (ends_with(name, ".fcsv")) {
    markers.icp = read_fcsv(path);
    return markers;
  }
  if (ends_with(name, ".csv")) {
    const std::string text = lowercase(read_text_file(path));
    const std::string header = text.substr(0, text.find('\n'));
    if (header.find("template_x") != std::string::npos) {
      (name.rfind("attachment", 0) == 0 ? markers.attachments : markers.landmarks) =
          read_pair_csv(path);
    } else {
      markers.icp = read_point_csv(path);
    }
    return markers;
  }
  throw FileError(path, "not a markers file: expected .mrk.json, .fcsv or .csv");
}

void write_case_marker_csvs(const std::string& folder, const MarkerSet& markers) {
  const std::filesystem::path dir(folder);
  write_pair_csv((dir / case_landmarks_csv).string(), markers.landmarks);
  write_point_csv((dir / case_icp_csv).string(), markers.icp);
  write_pair_csv((dir / case_attachments_csv).string(), markers.attachments);
}

}  // namespace pf
