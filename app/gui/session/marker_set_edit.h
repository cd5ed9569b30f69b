#pragma once
// The journal edit that turns an organ's markers `before` into `after`: one InsertMarker,
// ReplaceMarker or RemoveMarker when a single marker of one kind changed (a click, a drag, a
// rename, an undo of one), else SetMarkers with all of them (an import, a brush stroke).
// Qt-free.
#include "io/project/project_edit.h"

#include <optional>
#include <string>

namespace pf {

// nullopt when `before` and `after` hold the same markers.
std::optional<ProjectEdit> marker_set_edit(const std::string& organ, const MarkerSet& before,
                                           const MarkerSet& after);

}  // namespace pf
