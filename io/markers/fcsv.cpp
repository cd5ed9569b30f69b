// Slicer's fiducial CSV (.fcsv), in the versions Slicer has written:
// - Slicer 3: "# Fiducial List file ...", "# columns = label,x,y,z,sel,vis" and "# locked = 0|1"
//   for the whole list; coordinates are RAS.
// - Slicer 4 and later: "# Markups fiducial file version = 4.x", "# CoordinateSystem = 0|1|RAS|LPS"
//   (0 = RAS, 1 = LPS, absent = RAS), "# columns = id,x,y,z,...,lock,label,desc,associatedNodeID";
//   early 4.x files have no columns line and use that same order.
#include "io/atomic_file.h"
#include "io/file_error.h"
#include "io/markers/csv_text.h"
#include "io/markers/marker_io.h"

#include <algorithm>
#include <optional>

namespace pf {

namespace {

const std::vector<std::string> kSlicer4Columns = {
    "id", "x",   "y",   "z",    "ow",    "ox",   "oy",
    "oz", "vis", "sel", "lock", "label", "desc", "associatednodeid"};
const std::vector<std::string> kSlicer3Columns = {"label", "x", "y", "z", "sel", "vis"};

std::string at_line(int line, const std::string& problem) {
  return "line " + std::to_string(line) + ": " + problem;
}

struct Header {
  bool ras = true;
  bool list_locked = false;
  std::vector<std::string> columns;
  std::string columns_origin;  // for messages: where the column layout comes from
};

bool is_ras(const std::string& value, const std::string& path, int line) {
  const std::string system = csv::lowercase(value);
  if (system == "0" || system == "ras") return true;
  if (system == "1" || system == "lps") return false;
  if (system == "2" || system == "ijk") {
    throw FileError(path, at_line(line,
                                  "the points are in IJK voxel indices, which cannot be "
                                  "converted without their volume; save them in LPS"));
  }
  throw FileError(
      path, at_line(line, "unknown coordinate system '" + value + "' (expected RAS, LPS, 0 or 1)"));
}

std::vector<std::string> column_names(const std::string& value) {
  std::vector<std::string> names;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = value.find(',', begin);
    names.push_back(csv::lowercase(csv::trimmed(value.substr(begin, comma - begin))));
    if (comma == std::string::npos) return names;
    begin = comma + 1;
  }
}

Header read_header(const std::vector<csv::Comment>& comments, const std::string& path) {
  Header header;
  bool slicer3 = false;
  for (const csv::Comment& comment : comments) {
    const std::string text = csv::trimmed(comment.text);
    if (csv::lowercase(text).rfind("fiducial list file", 0) == 0) slicer3 = true;
    const std::size_t equals = text.find('=');
    if (equals == std::string::npos) continue;
    const std::string key = csv::lowercase(csv::trimmed(text.substr(0, equals)));
    const std::string value = csv::trimmed(text.substr(equals + 1));
    if (key == "coordinatesystem") {
      header.ras = is_ras(value, path, comment.line);
    } else if (key == "columns") {
      header.columns = column_names(value);
      header.columns_origin = "the columns line (line " + std::to_string(comment.line) + ")";
    } else if (key == "locked") {
      header.list_locked = csv::parse_flag(value, path, comment.line, "locked");
    }
  }
  if (header.columns.empty()) {
    header.columns = slicer3 ? kSlicer3Columns : kSlicer4Columns;
    header.columns_origin = slicer3 ? "a Slicer 3 file without a columns line"
                                    : "a Slicer 4 file without a columns line";
  }
  return header;
}

std::optional<std::size_t> find_column(const Header& header, const std::string& name) {
  const auto it = std::find(header.columns.begin(), header.columns.end(), name);
  if (it == header.columns.end()) return std::nullopt;
  return static_cast<std::size_t>(it - header.columns.begin());
}

}  // namespace

std::vector<MarkerPoint> read_fcsv(const std::string& path) {
  const csv::Text text = csv::split(read_text_file(path), path, true);
  if (text.records.empty() && text.comments.empty()) {
    throw FileError(path, "empty file: no Slicer fiducial (.fcsv) header or points");
  }
  const Header header = read_header(text.comments, path);
  std::size_t xyz[3];
  for (int axis = 0; axis < 3; ++axis) {
    const std::string name(1, "xyz"[axis]);
    const auto column = find_column(header, name);
    if (!column) throw FileError(path, header.columns_origin + " has no column '" + name + "'");
    xyz[axis] = *column;
  }
  const auto label_column = find_column(header, "label");
  const auto lock_column = find_column(header, "lock");

  std::vector<MarkerPoint> points;
  for (const csv::Record& row : text.records) {
    if (row.fields.size() != header.columns.size()) {
      throw FileError(path,
                      at_line(row.line, std::to_string(row.fields.size()) + " fields, but " +
                                            header.columns_origin + " has " +
                                            std::to_string(header.columns.size()) + " columns"));
    }
    MarkerPoint point;
    for (int axis = 0; axis < 3; ++axis) {
      point.position[axis] =
          csv::parse_number(row.fields[xyz[axis]], path, row.line, header.columns[xyz[axis]]);
    }
    if (header.ras) {
      point.position.x() = -point.position.x();
      point.position.y() = -point.position.y();
    }
    if (label_column) point.label = row.fields[*label_column];
    const bool point_locked =
        lock_column && csv::parse_flag(row.fields[*lock_column], path, row.line, "lock");
    point.locked = header.list_locked || point_locked;
    points.push_back(std::move(point));
  }
  return points;
}

}  // namespace pf
