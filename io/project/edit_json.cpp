#include "io/project/edit_json.h"

#include "io/fit_case/fit_settings_json.h"
#include "io/project/project_json.h"

#include <cstdint>
#include <stdexcept>
#include <type_traits>

namespace pf {

namespace {

using json = nlohmann::ordered_json;

const char* kind_text(MarkerKind kind) {
  switch (kind) {
    case MarkerKind::landmark:
      return "landmark";
    case MarkerKind::icp:
      return "icp";
    case MarkerKind::attachment:
      return "attachment";
  }
  return "";
}

MarkerKind kind_from(const json& text) {
  for (const MarkerKind kind : {MarkerKind::landmark, MarkerKind::icp, MarkerKind::attachment}) {
    if (text == kind_text(kind)) return kind;
  }
  throw std::invalid_argument("unknown marker kind " + text.dump());
}

json point_json(const Eigen::Vector3d& p) { return json::array({p.x(), p.y(), p.z()}); }

// A marker's place in its list. get<std::size_t> would convert a fraction or 1e30 (undefined
// behaviour beyond the range) and wrap a negative number: a journal line holding one is not an
// edit (fuzz_project finding).
std::size_t index_from(const json& value) {
  if (!value.is_number_unsigned() && !(value.is_number_integer() && value.get<std::int64_t>() >= 0))
    throw std::invalid_argument("'index' must be a whole number from 0, not " + value.dump());
  return value.get<std::size_t>();
}

Eigen::Vector3d point_from(const json& value) {
  if (!value.is_array() || value.size() != 3) throw std::invalid_argument("not a 3D point");
  return {value[0].get<double>(), value[1].get<double>(), value[2].get<double>()};
}

json marker_json(const MarkerPoint& m) {
  return {{"label", m.label}, {"position", point_json(m.position)}, {"locked", m.locked}};
}

json marker_json(const MarkerPair& m) {
  return {{"label", m.label},
          {"template", point_json(m.template_point)},
          {"target", point_json(m.target)},
          {"locked", m.locked}};
}

json marker_json(const Marker& marker) {
  return std::visit([](const auto& m) { return marker_json(m); }, marker);
}

MarkerPoint point_marker_from(const json& value) {
  return {value.at("label").get<std::string>(), point_from(value.at("position")),
          value.at("locked").get<bool>()};
}

MarkerPair pair_marker_from(const json& value) {
  return {value.at("label").get<std::string>(), point_from(value.at("template")),
          point_from(value.at("target")), value.at("locked").get<bool>()};
}

Marker marker_from(const json& value) {
  if (value.contains("position")) return point_marker_from(value);
  return pair_marker_from(value);
}

template <class T>
json list_json(const std::vector<T>& markers) {
  json list = json::array();
  for (const T& m : markers) list.push_back(marker_json(m));
  return list;
}

json marker_set_json(const MarkerSet& markers) {
  return {{"landmarks", list_json(markers.landmarks)},
          {"icp", list_json(markers.icp)},
          {"attachments", list_json(markers.attachments)}};
}

MarkerSet marker_set_from(const json& value) {
  MarkerSet markers;
  for (const json& m : value.at("landmarks")) markers.landmarks.push_back(pair_marker_from(m));
  for (const json& m : value.at("icp")) markers.icp.push_back(point_marker_from(m));
  for (const json& m : value.at("attachments")) markers.attachments.push_back(pair_marker_from(m));
  return markers;
}

}  // namespace

json edit_json(const ProjectEdit& edit, const std::filesystem::path& dir) {
  return std::visit(
      [&](const auto& e) -> json {
        using E = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<E, InsertMarker> || std::is_same_v<E, ReplaceMarker>) {
          json object = {
              {"edit", std::is_same_v<E, InsertMarker> ? "insert_marker" : "replace_marker"},
              {"organ", e.organ},
              {"kind", kind_text(e.kind)},
              {"index", e.index},
              {"marker", marker_json(e.marker)}};
          if (e.bone_vertex.known()) {
            object["bone_vertex"] = {{"bone", e.bone_vertex.bone},
                                     {"vertex", e.bone_vertex.vertex}};
          }
          return object;
        } else if constexpr (std::is_same_v<E, RemoveMarker>) {
          return {{"edit", "remove_marker"},
                  {"organ", e.organ},
                  {"kind", kind_text(e.kind)},
                  {"index", e.index}};
        } else if constexpr (std::is_same_v<E, SetMarkers>) {
          json object = {
              {"edit", "set_markers"}, {"organ", e.organ}, {"markers", marker_set_json(e.markers)}};
          if (!e.attachment_bone_vertices.empty()) {
            object["attachment_bone_vertices"] = bone_vertices_json(e.attachment_bone_vertices);
          }
          if (e.unfinished_landmark) {
            object["unfinished_landmark"] = marker_json(*e.unfinished_landmark);
          }
          return object;
        } else if constexpr (std::is_same_v<E, SetUnfinishedLandmark>) {
          return {{"edit", "set_unfinished_landmark"},
                  {"organ", e.organ},
                  {"landmark", e.landmark ? marker_json(*e.landmark) : json(nullptr)}};
        } else if constexpr (std::is_same_v<E, SetOrganSettings>) {
          return {{"edit", "set_settings"},
                  {"organ", e.organ},
                  {"settings", fit_settings_json(e.settings)}};
        } else {
          json markers = json::array();
          for (const Organ& organ : e.project.organs)
            markers.push_back(marker_set_json(organ.markers));
          return {{"edit", "set_project"},
                  {"project", project_json(e.project, dir)},
                  {"markers", markers}};
        }
      },
      edit);
}

ProjectEdit edit_from_json(const json& object, const std::filesystem::path& dir) {
  const std::string edit = object.at("edit").get<std::string>();
  if (edit == "insert_marker" || edit == "replace_marker") {
    const std::string organ = object.at("organ").get<std::string>();
    const MarkerKind kind = kind_from(object.at("kind"));
    const auto index = index_from(object.at("index"));
    const Marker marker = marker_from(object.at("marker"));
    BoneVertex bone_vertex;
    if (const auto it = object.find("bone_vertex"); it != object.end()) {
      bone_vertex = {it->at("bone").get<std::string>(), it->at("vertex").get<int>()};
    }
    if (edit == "insert_marker") return InsertMarker{organ, kind, index, marker, bone_vertex};
    return ReplaceMarker{organ, kind, index, marker, bone_vertex};
  }
  if (edit == "remove_marker") {
    return RemoveMarker{object.at("organ").get<std::string>(), kind_from(object.at("kind")),
                        index_from(object.at("index"))};
  }
  if (edit == "set_markers") {
    SetMarkers set{object.at("organ").get<std::string>(),
                   marker_set_from(object.at("markers")),
                   {},
                   std::nullopt};
    if (const auto it = object.find("attachment_bone_vertices"); it != object.end()) {
      set.attachment_bone_vertices =
          bone_vertices_from_json(*it, "attachment_bone_vertices", "journal");
    }
    if (const auto it = object.find("unfinished_landmark"); it != object.end()) {
      set.unfinished_landmark = point_marker_from(*it);
    }
    return set;
  }
  if (edit == "set_unfinished_landmark") {
    SetUnfinishedLandmark set{object.at("organ").get<std::string>(), std::nullopt};
    if (const json& landmark = object.at("landmark"); !landmark.is_null()) {
      set.landmark = point_marker_from(landmark);
    }
    return set;
  }
  if (edit == "set_settings") {
    SetOrganSettings set{object.at("organ").get<std::string>(), {}};
    read_fit_settings(object.at("settings"), "journal", set.settings);
    return set;
  }
  if (edit == "set_project") {
    SetProject set{project_from_json(object.at("project"), dir, "journal")};
    const json& markers = object.at("markers");
    if (markers.size() != set.project.organs.size()) {
      throw std::invalid_argument("markers for " + std::to_string(markers.size()) + " organs, " +
                                  std::to_string(set.project.organs.size()) + " organs");
    }
    for (std::size_t i = 0; i < markers.size(); ++i) {
      Organ& organ = set.project.organs[i];
      organ.markers = marker_set_from(markers[i]);
      const std::size_t vertices = organ.attachment_bone_vertices.size();
      if (vertices > 0 && vertices != organ.markers.attachments.size()) {
        throw std::invalid_argument("bone vertices for " + std::to_string(vertices) +
                                    " attachments, organ '" + organ.name + "' has " +
                                    std::to_string(organ.markers.attachments.size()));
      }
    }
    return set;
  }
  throw std::invalid_argument("unknown edit '" + edit + "'");
}

}  // namespace pf
