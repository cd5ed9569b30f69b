#include "io/project/project_edit.h"

#include <stdexcept>
#include <type_traits>

namespace pf {

const char* marker_kind_name(MarkerKind kind) {
  switch (kind) {
    case MarkerKind::landmark:
      return "landmark";
    case MarkerKind::icp:
      return "ICP marker";
    case MarkerKind::attachment:
      return "attachment";
  }
  return "marker";
}

namespace {

std::vector<MarkerPair>& pairs_of(MarkerSet& markers, MarkerKind kind) {
  return kind == MarkerKind::landmark ? markers.landmarks : markers.attachments;
}

std::size_t count_of(const MarkerSet& markers, MarkerKind kind) {
  switch (kind) {
    case MarkerKind::landmark:
      return markers.landmarks.size();
    case MarkerKind::icp:
      return markers.icp.size();
    case MarkerKind::attachment:
      return markers.attachments.size();
  }
  return 0;
}

// Marker `index` of `kind` exists, or (`inserting`) a marker can go there.
void require_index(const Organ& organ, MarkerKind kind, std::size_t index, bool inserting) {
  const std::size_t count = count_of(organ.markers, kind);
  if (inserting ? index <= count : index < count) return;
  throw std::invalid_argument("organ '" + organ.name + "' has " + std::to_string(count) + " " +
                              marker_kind_name(kind) + "s; there is no number " +
                              std::to_string(index + 1) + (inserting ? " to insert at" : ""));
}

void check_marker(MarkerKind kind, const Marker& marker) {
  if ((kind == MarkerKind::icp) != std::holds_alternative<MarkerPoint>(marker)) {
    throw std::invalid_argument(std::string("a ") + marker_kind_name(kind) + " must be " +
                                (kind == MarkerKind::icp ? "a point" : "a pair of points"));
  }
}

void check_bone_vertices(const Organ& organ, const MarkerSet& markers,
                         const std::vector<BoneVertex>& vertices) {
  if (vertices.empty() || vertices.size() == markers.attachments.size()) return;
  throw std::invalid_argument("bone vertices for " + std::to_string(vertices.size()) +
                              " attachments, but organ '" + organ.name + "' gets " +
                              std::to_string(markers.attachments.size()));
}

// Inserts (`replace` false) or replaces marker `index` of `kind`; an attachment's bone vertex
// with it, keeping one per attachment once any is known.
void put_marker(Organ& organ, MarkerKind kind, std::size_t index, const Marker& marker,
                const BoneVertex& bone_vertex, bool replace) {
  check_marker(kind, marker);
  require_index(organ, kind, index, !replace);
  const auto put = [&](auto& list, const auto& value) {
    if (replace) {
      list[index] = value;
    } else {
      list.insert(list.begin() + static_cast<std::ptrdiff_t>(index), value);
    }
  };
  if (kind == MarkerKind::attachment &&
      (bone_vertex.known() || !organ.attachment_bone_vertices.empty())) {
    organ.attachment_bone_vertices.resize(organ.markers.attachments.size());
    put(organ.attachment_bone_vertices, bone_vertex);
  }
  if (kind == MarkerKind::icp) {
    put(organ.markers.icp, std::get<MarkerPoint>(marker));
  } else {
    put(pairs_of(organ.markers, kind), std::get<MarkerPair>(marker));
  }
}

}  // namespace

void apply_edit(Project& project, const ProjectEdit& edit) {
  std::visit(
      [&](const auto& e) {
        using E = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<E, SetProject>) {
          project = e.project;
        } else {
          Organ& organ = project.organ(e.organ);
          if constexpr (std::is_same_v<E, InsertMarker>) {
            put_marker(organ, e.kind, e.index, e.marker, e.bone_vertex, false);
          } else if constexpr (std::is_same_v<E, ReplaceMarker>) {
            put_marker(organ, e.kind, e.index, e.marker, e.bone_vertex, true);
          } else if constexpr (std::is_same_v<E, RemoveMarker>) {
            require_index(organ, e.kind, e.index, false);
            const auto at = static_cast<std::ptrdiff_t>(e.index);
            if (e.kind == MarkerKind::icp) {
              organ.markers.icp.erase(organ.markers.icp.begin() + at);
            } else {
              auto& list = pairs_of(organ.markers, e.kind);
              list.erase(list.begin() + at);
            }
            auto& vertices = organ.attachment_bone_vertices;
            if (e.kind == MarkerKind::attachment && !vertices.empty()) {
              vertices.erase(vertices.begin() + at);
            }
          } else if constexpr (std::is_same_v<E, SetMarkers>) {
            check_bone_vertices(organ, e.markers, e.attachment_bone_vertices);
            organ.markers = e.markers;
            organ.attachment_bone_vertices = e.attachment_bone_vertices;
            organ.unfinished_landmark = e.unfinished_landmark;
          } else if constexpr (std::is_same_v<E, SetUnfinishedLandmark>) {
            organ.unfinished_landmark = e.landmark;
          } else {
            organ.settings = e.settings;
          }
        }
      },
      edit);
}

}  // namespace pf
