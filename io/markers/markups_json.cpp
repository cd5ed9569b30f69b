// Slicer markups files (.mrk.json, schema markups-schema-v1.0.3.json). Each marker kind is one
// "Fiducial" point list tagged {"plasticfit": {"kind": ...}}; a pair kind is two lists matched
// by order, as Slicer's fiducial registration matches its "from" and "to" lists.
#include "io/atomic_file.h"
#include "io/file_error.h"
#include "io/markers/finite_positions.h"
#include "io/markers/marker_io.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <iostream>
#include <optional>

namespace pf {

namespace {

using nlohmann::json;
using nlohmann::ordered_json;

// What Slicer itself writes, so Slicer recognises the file.
constexpr const char* kSchemaUrl =
    "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/"
    "Schema/markups-schema-v1.0.3.json#";

enum class Kind { landmark_template, landmark_scan, icp, attachment_template, attachment_target };

struct KindInfo {
  Kind kind;
  const char* name;       // the value of plasticfit.kind
  const char* list_name;  // the markup's name, shown in Slicer
  std::array<double, 3> colour;
};

// Template-side lists orange, scan-side lists blue, ICP markers green: told apart at a glance.
constexpr std::array<KindInfo, 5> kKinds = {{
    {Kind::landmark_template, "landmark-template", "template landmarks", {1.0, 0.5, 0.0}},
    {Kind::landmark_scan, "landmark-scan", "scan landmarks", {0.2, 0.6, 1.0}},
    {Kind::icp, "icp", "ICP markers", {0.4, 1.0, 0.4}},
    {Kind::attachment_template, "attachment-template", "template attachments", {1.0, 0.5, 0.0}},
    {Kind::attachment_target, "attachment-target", "attachment targets", {0.2, 0.6, 1.0}},
}};

const KindInfo& info(Kind kind) {
  for (const KindInfo& k : kKinds) {
    if (k.kind == kind) return k;
  }
  throw std::logic_error("marker kind without a name");
}

std::string kind_names() {
  std::string names;
  for (const KindInfo& k : kKinds) names += (names.empty() ? "" : ", ") + std::string(k.name);
  return names;
}

// A point list as read, with its place in the file for messages: markup 2 ('scan landmarks').
struct PointList {
  Kind kind;
  std::string where;
  std::vector<MarkerPoint> points;
};

json parse_markups(const std::string& path) {
  const std::string text = read_text_file(path);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw FileError(path, "empty file: not a Slicer markups (.mrk.json) file");
  }
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    // A parse error, or a number too large for a double (out_of_range.406, "2e999").
    // Drop nlohmann's "[json.exception.parse_error.101] " tag; keep its line and column.
    std::string message = e.what();
    const std::size_t tag_end = message.find("] ");
    if (!message.empty() && message[0] == '[' && tag_end != std::string::npos) {
      message.erase(0, tag_end + 2);
    }
    throw FileError(path, "invalid JSON: " + message);
  }
}

const json* member(const json& object, const char* key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

std::string string_member(const json& object, const char* key, const std::string& fallback,
                          const std::string& where, const std::string& path) {
  const json* value = member(object, key);
  if (!value) return fallback;
  if (!value->is_string()) {
    throw FileError(path, where + ": \"" + key + "\" must be a string, not " + value->dump());
  }
  return value->get<std::string>();
}

bool bool_member(const json& object, const char* key, bool fallback, const std::string& where,
                 const std::string& path) {
  const json* value = member(object, key);
  if (!value) return fallback;
  if (!value->is_boolean()) {
    throw FileError(path, where + ": \"" + key + "\" must be true or false, not " + value->dump());
  }
  return value->get<bool>();
}

std::optional<Kind> plasticfit_kind(const json& markup, const std::string& where,
                                    const std::string& path) {
  const json* plasticfit = member(markup, "plasticfit");
  if (!plasticfit) return std::nullopt;
  const json* kind = plasticfit->is_object() ? member(*plasticfit, "kind") : nullptr;
  if (!kind || !kind->is_string()) {
    throw FileError(path, where + ": \"plasticfit\" must be an object with a \"kind\" (one of " +
                              kind_names() + ")");
  }
  for (const KindInfo& k : kKinds) {
    if (*kind == k.name) return k.kind;
  }
  throw FileError(path, where + ": unknown plasticfit kind " + kind->dump() + " (expected one of " +
                            kind_names() + ")");
}

bool is_ras(const json& markup, const std::string& where, const std::string& path) {
  const std::string system = string_member(markup, "coordinateSystem", "LPS", where, path);
  if (system == "LPS" || system == "RAS") return system == "RAS";
  throw FileError(path,
                  where + ": unknown coordinateSystem '" + system + "' (expected LPS or RAS)");
}

// The schema allows "mm", "um" or a DICOM code triple such as ["mm", "UCUM", "millimeter"].
double millimetres_per_unit(const json& markup, const std::string& where, const std::string& path) {
  const json* units = member(markup, "coordinateUnits");
  if (!units) return 1.0;
  const json* code = units->is_string() ? units
                     : units->is_array() && !units->empty() && (*units)[0].is_string()
                         ? &(*units)[0]
                         : nullptr;
  if (code && *code == "mm") return 1.0;
  if (code && *code == "um") return 1e-3;
  throw FileError(path, where + ": unsupported coordinateUnits " + units->dump() +
                            " (expected \"mm\" or \"um\")");
}

Eigen::Vector3d position_of(const json& point, const std::string& where, const std::string& path) {
  const json* position = member(point, "position");
  if (!position) throw FileError(path, where + " has no \"position\"");
  const bool three_numbers = position->is_array() && position->size() == 3 &&
                             (*position)[0].is_number() && (*position)[1].is_number() &&
                             (*position)[2].is_number();
  if (!three_numbers) {
    throw FileError(path, where + ": \"position\" must be 3 numbers, not " + position->dump());
  }
  const Eigen::Vector3d p((*position)[0].get<double>(), (*position)[1].get<double>(),
                          (*position)[2].get<double>());
  if (!p.allFinite()) throw FileError(path, where + ": \"position\" is not finite");
  return p;
}

PointList read_point_list(const json& markup, Kind kind, const std::string& where,
                          const std::string& path, std::vector<std::string>& warnings) {
  const bool ras = is_ras(markup, where, path);
  const double scale = millimetres_per_unit(markup, where, path);
  // A list locked as a whole in Slicer locks each of its points.
  const bool list_locked = bool_member(markup, "locked", false, where, path);
  PointList list{kind, where, {}};
  const json* points = member(markup, "controlPoints");
  if (!points) return list;
  if (!points->is_array()) throw FileError(path, where + ": \"controlPoints\" must be an array");
  for (std::size_t j = 0; j < points->size(); ++j) {
    const json& point = (*points)[j];
    std::string at = where + ", control point " + std::to_string(j + 1);
    if (!point.is_object()) throw FileError(path, at + " is not a JSON object");
    MarkerPoint marker;
    marker.label = string_member(point, "label", "", at, path);
    if (!marker.label.empty()) at += " ('" + marker.label + "')";
    if (string_member(point, "positionStatus", "defined", at, path) == "undefined") {
      const std::string problem = at + " is not placed (positionStatus \"undefined\")";
      if (kind != Kind::icp) {
        throw FileError(path, problem +
                                  "; pair lists are matched by order, so place it or "
                                  "delete it from both lists");
      }
      warnings.push_back(problem + "; skipped");
      continue;
    }
    marker.position = scale * position_of(point, at, path);
    if (ras) {
      marker.position.x() = -marker.position.x();
      marker.position.y() = -marker.position.y();
    }
    marker.locked = list_locked || bool_member(point, "locked", false, at, path);
    list.points.push_back(std::move(marker));
  }
  return list;
}

std::string describe(const std::vector<const PointList*>& lists, Kind kind) {
  const std::string name = info(kind).name;
  if (lists.empty()) return "there is no " + name + " list";
  const std::size_t count = lists[0]->points.size();
  return "the " + name + " list (" + lists[0]->where + ") has " + std::to_string(count) +
         (count == 1 ? " point" : " points");
}

std::vector<MarkerPair> matched_pairs(const std::vector<PointList>& lists, Kind from, Kind to,
                                      const std::string& what, const std::string& path,
                                      std::vector<std::string>& warnings) {
  std::vector<const PointList*> froms;
  std::vector<const PointList*> tos;
  for (const PointList& list : lists) {
    if (list.kind == from) froms.push_back(&list);
    if (list.kind == to) tos.push_back(&list);
  }
  for (const auto* side : {&froms, &tos}) {
    if (side->size() > 1) {
      throw FileError(path, (*side)[0]->where + " and " + (*side)[1]->where + " both have kind " +
                                info((*side)[0]->kind).name + "; expected one list of each kind");
    }
  }
  const std::size_t count = froms.empty() ? 0 : froms[0]->points.size();
  if (count != (tos.empty() ? 0 : tos[0]->points.size())) {
    throw FileError(path, describe(froms, from) + " but " + describe(tos, to) +
                              "; the two lists are matched by order and must have the same "
                              "number of points");
  }
  std::vector<MarkerPair> pairs;
  for (std::size_t i = 0; i < count; ++i) {
    const MarkerPoint& a = froms[0]->points[i];
    const MarkerPoint& b = tos[0]->points[i];
    if (a.label != b.label) {
      warnings.push_back(what + " " + std::to_string(i + 1) + ": labels differ ('" + a.label +
                         "' and '" + b.label + "'); matched by order, keeping '" + a.label + "'");
    }
    pairs.push_back({a.label, a.position, b.position, a.locked || b.locked});
  }
  return pairs;
}

ordered_json control_point(std::size_t index, const MarkerPoint& point) {
  const Eigen::Vector3d& p = point.position;
  return ordered_json{
      {"id", std::to_string(index + 1)},
      {"label", point.label},
      {"description", ""},
      {"associatedNodeID", ""},
      {"position", ordered_json::array({p.x(), p.y(), p.z()})},
      {"orientation", ordered_json::array({1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0})},
      {"selected", true},
      {"locked", point.locked},
      {"visibility", true},
      {"positionStatus", "defined"}};
}

ordered_json point_list(Kind kind, const std::vector<MarkerPoint>& points) {
  const KindInfo& k = info(kind);
  ordered_json control_points = ordered_json::array();
  for (std::size_t i = 0; i < points.size(); ++i) {
    control_points.push_back(control_point(i, points[i]));
  }
  const ordered_json colour = ordered_json::array({k.colour[0], k.colour[1], k.colour[2]});
  return ordered_json{{"type", "Fiducial"},
                      {"name", k.list_name},
                      {"coordinateSystem", "LPS"},
                      {"coordinateUnits", "mm"},
                      {"locked", false},
                      {"fixedNumberOfControlPoints", false},
                      {"labelFormat", "%N-%d"},
                      {"lastUsedControlPointNumber", points.size()},
                      {"controlPoints", control_points},
                      {"display", {{"color", colour}, {"selectedColor", colour}}},
                      {"plasticfit", {{"kind", k.name}}}};
}

std::vector<MarkerPoint> side(const std::vector<MarkerPair>& pairs, bool template_side) {
  std::vector<MarkerPoint> points;
  for (const MarkerPair& pair : pairs) {
    points.push_back({pair.label, template_side ? pair.template_point : pair.target, pair.locked});
  }
  return points;
}

}  // namespace

MarkerSet read_markups_json(const std::string& path, std::vector<std::string>& warnings) {
  const json document = parse_markups(path);
  const json* markups = document.is_object() ? member(document, "markups") : nullptr;
  if (!markups || !markups->is_array()) {
    throw FileError(path, "not a Slicer markups file: no \"markups\" array at the top level");
  }
  std::vector<PointList> lists;
  std::string skipped_types;
  for (std::size_t i = 0; i < markups->size(); ++i) {
    const json& markup = (*markups)[i];
    std::string where = "markup " + std::to_string(i + 1);
    if (!markup.is_object()) throw FileError(path, where + " is not a JSON object");
    const std::string name = string_member(markup, "name", "", where, path);
    if (!name.empty()) where += " ('" + name + "')";
    const json* type = member(markup, "type");
    if (!type || !type->is_string()) throw FileError(path, where + " has no \"type\" string");
    const std::optional<Kind> kind = plasticfit_kind(markup, where, path);
    if (*type != "Fiducial") {
      if (kind) {
        throw FileError(path, where + ": plasticfit kind " + info(*kind).name +
                                  " needs a \"Fiducial\" point list, not a " + type->dump());
      }
      warnings.push_back(where + ": a " + type->dump() + " markup, not a point list; skipped");
      skipped_types += (skipped_types.empty() ? "" : ", ") + type->get<std::string>();
      continue;
    }
    lists.push_back(read_point_list(markup, kind.value_or(Kind::icp), where, path, warnings));
  }
  if (lists.empty() && !skipped_types.empty()) {
    throw FileError(path, "no \"Fiducial\" point lists, only " + skipped_types + " markups");
  }
  MarkerSet markers;
  for (const PointList& list : lists) {
    if (list.kind == Kind::icp) {
      markers.icp.insert(markers.icp.end(), list.points.begin(), list.points.end());
    }
  }
  markers.landmarks = matched_pairs(lists, Kind::landmark_template, Kind::landmark_scan, "landmark",
                                    path, warnings);
  markers.attachments = matched_pairs(lists, Kind::attachment_template, Kind::attachment_target,
                                      "attachment", path, warnings);
  return markers;
}

MarkerSet read_markups_json(const std::string& path) {
  std::vector<std::string> warnings;
  MarkerSet markers = read_markups_json(path, warnings);
  for (const std::string& warning : warnings) std::cerr << path << ": warning: " << warning << '\n';
  return markers;
}

void write_markups_json(const std::string& path, const MarkerSet& markers) {
  require_finite_pairs(path, markers.landmarks, "landmark");
  require_finite_points(path, markers.icp, "ICP marker");
  require_finite_pairs(path, markers.attachments, "attachment");
  ordered_json lists = ordered_json::array();
  if (!markers.landmarks.empty()) {
    lists.push_back(point_list(Kind::landmark_template, side(markers.landmarks, true)));
    lists.push_back(point_list(Kind::landmark_scan, side(markers.landmarks, false)));
  }
  if (!markers.icp.empty()) lists.push_back(point_list(Kind::icp, markers.icp));
  if (!markers.attachments.empty()) {
    lists.push_back(point_list(Kind::attachment_template, side(markers.attachments, true)));
    lists.push_back(point_list(Kind::attachment_target, side(markers.attachments, false)));
  }
  const ordered_json document{{"@schema", kSchemaUrl}, {"markups", lists}};
  std::string text;
  try {
    text = document.dump(4) + "\n";
  } catch (const ordered_json::type_error&) {
    throw FileError(path, "cannot write: a label is not valid UTF-8 text");
  }
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace pf
