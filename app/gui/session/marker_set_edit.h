#pragma once
// The journal edit that turns an organ's markers `before` into `after`: one InsertMarker,
// ReplaceMarker or RemoveMarker when a single marker of one kind changed (a click, a drag, a
// rename, an undo of one), SetUnfinishedLandmark when only the landmark waiting for its scan
// point changed, else SetMarkers with all of them (an import, a brush stroke, a landmark
// completed). Attachments' bone vertices are part of the markers. Qt-free.
#include "io/project/project_edit.h"

#include <optional>

namespace pf {

// Of the organs, only the name, markers, attachment bone vertices and unfinished landmark
// count. nullopt when `before` and `after` hold the same.
std::optional<ProjectEdit> marker_set_edit(const Organ& before, const Organ& after);

}  // namespace pf
