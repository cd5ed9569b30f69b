#include "app/gui/session/marker_set_edit.h"

#include <vector>

namespace pf {
namespace {

bool same(const MarkerPoint& a, const MarkerPoint& b) {
  return a.label == b.label && a.position == b.position && a.locked == b.locked;
}

bool same(const MarkerPair& a, const MarkerPair& b) {
  return a.label == b.label && a.template_point == b.template_point && a.target == b.target &&
         a.locked == b.locked;
}

template <class T>
bool same_lists(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}

// `longer` is `shorter` with one element inserted: its index, else -1.
template <class T>
long inserted_index(const std::vector<T>& shorter, const std::vector<T>& longer) {
  if (longer.size() != shorter.size() + 1) return -1;
  std::size_t i = 0;
  while (i < shorter.size() && same(shorter[i], longer[i])) ++i;
  for (std::size_t j = i; j < shorter.size(); ++j)
    if (!same(shorter[j], longer[j + 1])) return -1;
  return static_cast<long>(i);
}

// One per attachment (an organ keeps none while none is known).
std::vector<BoneVertex> bone_vertices(const Organ& organ) {
  std::vector<BoneVertex> vertices = organ.attachment_bone_vertices;
  vertices.resize(organ.markers.attachments.size());
  return vertices;
}

template <class T>
std::optional<ProjectEdit> single_edit(const Organ& after, MarkerKind kind,
                                       const std::vector<T>& before_list,
                                       const std::vector<T>& after_list) {
  const auto bone_vertex = [&](long i) {
    return kind == MarkerKind::attachment ? bone_vertices(after)[i] : BoneVertex{};
  };
  if (const long i = inserted_index(before_list, after_list); i >= 0)
    return InsertMarker{after.name, kind, static_cast<std::size_t>(i), after_list[i],
                        bone_vertex(i)};
  if (const long i = inserted_index(after_list, before_list); i >= 0)
    return RemoveMarker{after.name, kind, static_cast<std::size_t>(i)};
  if (before_list.size() != after_list.size()) return std::nullopt;
  std::optional<std::size_t> changed;
  for (std::size_t i = 0; i < before_list.size(); ++i) {
    if (same(before_list[i], after_list[i])) continue;
    if (changed) return std::nullopt;
    changed = i;
  }
  if (!changed) return std::nullopt;
  return ReplaceMarker{after.name, kind, *changed, after_list[*changed],
                       bone_vertex(static_cast<long>(*changed))};
}

bool same_markers(const Organ& a, const Organ& b) {
  return same_lists(a.markers.landmarks, b.markers.landmarks) &&
         same_lists(a.markers.icp, b.markers.icp) &&
         same_lists(a.markers.attachments, b.markers.attachments) &&
         bone_vertices(a) == bone_vertices(b);
}

bool same_unfinished(const Organ& a, const Organ& b) {
  const auto& x = a.unfinished_landmark;
  const auto& y = b.unfinished_landmark;
  return x.has_value() == y.has_value() && (!x || same(*x, *y));
}

// `edit` replayed onto `before` gives `after`: a single edit cannot express every change of
// bone vertices, which then go as SetMarkers.
bool replays(const ProjectEdit& edit, const Organ& before, const Organ& after) {
  Project project;
  project.organs = {before};
  project.organs[0].name = after.name;
  apply_edit(project, edit);
  return same_markers(project.organs[0], after) && same_unfinished(project.organs[0], after);
}

}  // namespace

std::optional<ProjectEdit> marker_set_edit(const Organ& before, const Organ& after) {
  if (same_markers(before, after)) {
    if (same_unfinished(before, after)) return std::nullopt;
    return SetUnfinishedLandmark{after.name, after.unfinished_landmark};
  }
  const MarkerSet& b = before.markers;
  const MarkerSet& a = after.markers;
  const bool landmarks = !same_lists(b.landmarks, a.landmarks);
  const bool icp = !same_lists(b.icp, a.icp);
  const bool attachments = !same_lists(b.attachments, a.attachments);
  std::optional<ProjectEdit> edit;
  if (landmarks + icp + attachments == 1) {
    if (landmarks) edit = single_edit(after, MarkerKind::landmark, b.landmarks, a.landmarks);
    if (icp) edit = single_edit(after, MarkerKind::icp, b.icp, a.icp);
    if (attachments)
      edit = single_edit(after, MarkerKind::attachment, b.attachments, a.attachments);
  }
  if (!edit || !replays(*edit, before, after))
    edit = SetMarkers{after.name, a, after.attachment_bone_vertices, after.unfinished_landmark};
  return edit;
}

}  // namespace pf
