// Marker CSVs: a header row naming the columns (any order, any case), then one marker per row.
// Unknown columns are an error rather than ignored, so a misspelt "lable" never silently drops
// the labels. An optional `locked` column (0/1) keeps the lock flags; it is written only when
// some marker is locked, so ordinary files stay in the plain documented layout.
#include "io/atomic_file.h"
#include "io/file_error.h"
#include "io/markers/csv_text.h"
#include "io/markers/finite_positions.h"
#include "io/markers/marker_io.h"

#include <algorithm>
#include <array>
#include <iterator>
#include <map>
#include <ostream>

namespace pf {

namespace {

using Names = std::array<const char*, 3>;
constexpr Names kPoint = {"x", "y", "z"};
constexpr Names kTemplate = {"template_x", "template_y", "template_z"};
constexpr Names kTarget = {"target_x", "target_y", "target_z"};

std::string at_line(int line, const std::string& problem) {
  return "line " + std::to_string(line) + ": " + problem;
}

// The data rows of a marker CSV and where each named column is.
struct Table {
  std::map<std::string, std::size_t> column;
  std::vector<csv::Record> rows;
};

Table read_table(const std::string& path, const std::vector<Names>& coordinates) {
  std::vector<std::string> required;
  for (const Names& names : coordinates) {
    required.insert(required.end(), names.begin(), names.end());
  }
  std::string layout;
  for (const std::string& name : required) layout += name + ",";
  layout.pop_back();
  layout += "[,label][,locked]";

  csv::Text text = csv::split(read_text_file(path), path, false);
  if (text.records.empty()) throw FileError(path, "empty file: expected a header row " + layout);
  const csv::Record& header = text.records.front();
  Table table;
  for (std::size_t k = 0; k < header.fields.size(); ++k) {
    const std::string name = csv::lowercase(header.fields[k]);
    const bool known = name == "label" || name == "locked" ||
                       std::find(required.begin(), required.end(), name) != required.end();
    if (!known) {
      throw FileError(
          path, at_line(header.line, "unknown column '" + header.fields[k] +
                                         "'; the header row must name the columns " + layout));
    }
    if (!table.column.emplace(name, k).second) {
      throw FileError(path, at_line(header.line, "column '" + name + "' appears twice"));
    }
  }
  for (const std::string& name : required) {
    if (table.column.count(name) == 0) {
      throw FileError(path, at_line(header.line, "the header row has no column '" + name +
                                                     "'; expected " + layout));
    }
  }
  for (std::size_t r = 1; r < text.records.size(); ++r) {
    const csv::Record& row = text.records[r];
    if (row.fields.size() != header.fields.size()) {
      throw FileError(
          path,
          at_line(row.line, std::to_string(row.fields.size()) + " fields, but the header row has " +
                                std::to_string(header.fields.size()) + " columns"));
    }
  }
  table.rows.assign(std::make_move_iterator(text.records.begin() + 1),
                    std::make_move_iterator(text.records.end()));
  return table;
}

Eigen::Vector3d position(const Table& table, const csv::Record& row, const Names& names,
                         const std::string& path) {
  Eigen::Vector3d p;
  for (int axis = 0; axis < 3; ++axis) {
    p[axis] =
        csv::parse_number(row.fields[table.column.at(names[axis])], path, row.line, names[axis]);
  }
  return p;
}

std::string label(const Table& table, const csv::Record& row) {
  const auto it = table.column.find("label");
  return it == table.column.end() ? std::string() : row.fields[it->second];
}

bool locked(const Table& table, const csv::Record& row, const std::string& path) {
  const auto it = table.column.find("locked");
  if (it == table.column.end()) return false;
  return csv::parse_flag(row.fields[it->second], path, row.line, "locked");
}

void write_position(std::ostream& out, const Eigen::Vector3d& p) {
  out << csv::format_number(p.x()) << ',' << csv::format_number(p.y()) << ','
      << csv::format_number(p.z()) << ',';
}

template <typename Marker>
bool any_locked(const std::vector<Marker>& markers) {
  for (const Marker& marker : markers) {
    if (marker.locked) return true;
  }
  return false;
}

void write_label_and_lock(std::ostream& out, const std::string& label, bool locked,
                          bool with_lock) {
  out << csv::quote_if_needed(label);
  if (with_lock) out << ',' << (locked ? '1' : '0');
  out << '\n';
}

}  // namespace

std::vector<MarkerPoint> read_point_csv(const std::string& path) {
  const Table table = read_table(path, {kPoint});
  std::vector<MarkerPoint> points;
  for (const csv::Record& row : table.rows) {
    points.push_back(
        {label(table, row), position(table, row, kPoint, path), locked(table, row, path)});
  }
  return points;
}

std::vector<MarkerPair> read_pair_csv(const std::string& path) {
  const Table table = read_table(path, {kTemplate, kTarget});
  std::vector<MarkerPair> pairs;
  for (const csv::Record& row : table.rows) {
    pairs.push_back({label(table, row), position(table, row, kTemplate, path),
                     position(table, row, kTarget, path), locked(table, row, path)});
  }
  return pairs;
}

void write_point_csv(const std::string& path, const std::vector<MarkerPoint>& points) {
  require_finite_points(path, points, "point");
  const bool with_lock = any_locked(points);
  write_file_atomically(path, [&](std::ostream& out) {
    out << "x,y,z,label" << (with_lock ? ",locked" : "") << '\n';
    for (const MarkerPoint& point : points) {
      write_position(out, point.position);
      write_label_and_lock(out, point.label, point.locked, with_lock);
    }
  });
}

void write_pair_csv(const std::string& path, const std::vector<MarkerPair>& pairs) {
  require_finite_pairs(path, pairs, "pair");
  const bool with_lock = any_locked(pairs);
  write_file_atomically(path, [&](std::ostream& out) {
    out << "template_x,template_y,template_z,target_x,target_y,target_z,label"
        << (with_lock ? ",locked" : "") << '\n';
    for (const MarkerPair& pair : pairs) {
      write_position(out, pair.template_point);
      write_position(out, pair.target);
      write_label_and_lock(out, pair.label, pair.locked, with_lock);
    }
  });
}

}  // namespace pf
