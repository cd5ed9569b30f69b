#pragma once
// The edits the app makes to a project, as data: what the autosave journal records and replays.
// One edit per user action (a marker placed, moved, renamed, deleted, markers imported, a
// landmark's template point placed, settings changed); anything rarer (an organ or bone added, a
// template or scan changed) is recorded as the whole project.
#include "io/project/project.h"

#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace pf {

enum class MarkerKind { landmark, icp, attachment };
const char* marker_kind_name(MarkerKind kind);  // "landmark", "ICP marker", "attachment"

// An ICP marker is a MarkerPoint; a landmark or attachment a MarkerPair.
using Marker = std::variant<MarkerPoint, MarkerPair>;

// Placed (or pasted, or a delete undone): `marker` becomes number `index` of its kind, the ones
// from there on move up by one. An attachment brings its bone vertex (Organ's
// attachment_bone_vertices).
struct InsertMarker {
  std::string organ;
  MarkerKind kind = MarkerKind::icp;
  std::size_t index = 0;
  Marker marker;
  BoneVertex bone_vertex;
};

// Moved, renamed, locked or unlocked: marker `index` of its kind becomes `marker`.
struct ReplaceMarker {
  std::string organ;
  MarkerKind kind = MarkerKind::icp;
  std::size_t index = 0;
  Marker marker;
  BoneVertex bone_vertex;
};

struct RemoveMarker {
  std::string organ;
  MarkerKind kind = MarkerKind::icp;
  std::size_t index = 0;
};

// Imported, cleared or reordered: the organ's markers of every kind become `markers`.
struct SetMarkers {
  std::string organ;
  MarkerSet markers;
  std::vector<BoneVertex> attachment_bone_vertices;  // as in Organ
  std::optional<MarkerPoint> unfinished_landmark;    // as in Organ
};

// A landmark's template point placed (its scan point not yet), moved, or gone (nullopt).
struct SetUnfinishedLandmark {
  std::string organ;
  std::optional<MarkerPoint> landmark;
};

struct SetOrganSettings {
  std::string organ;
  FitSettings settings;
};

// Anything else: the whole project, markers included, becomes `project`.
struct SetProject {
  Project project;
};

using ProjectEdit = std::variant<InsertMarker, ReplaceMarker, RemoveMarker, SetMarkers,
                                 SetUnfinishedLandmark, SetOrganSettings, SetProject>;

// Applies `edit` to `project`. Throws std::invalid_argument (and leaves `project` as it was)
// for an organ that is not there, an index out of range, an ICP marker given as a pair or a
// landmark/attachment as a point, or bone vertices for another number of attachments.
void apply_edit(Project& project, const ProjectEdit& edit);

}  // namespace pf
