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

template <class T>
std::optional<ProjectEdit> single_edit(const std::string& organ, MarkerKind kind,
                                       const std::vector<T>& before, const std::vector<T>& after) {
  if (const long i = inserted_index(before, after); i >= 0)
    return InsertMarker{organ, kind, static_cast<std::size_t>(i), after[i]};
  if (const long i = inserted_index(after, before); i >= 0)
    return RemoveMarker{organ, kind, static_cast<std::size_t>(i)};
  if (before.size() != after.size()) return std::nullopt;
  std::optional<std::size_t> changed;
  for (std::size_t i = 0; i < before.size(); ++i) {
    if (same(before[i], after[i])) continue;
    if (changed) return std::nullopt;
    changed = i;
  }
  if (!changed) return std::nullopt;
  return ReplaceMarker{organ, kind, *changed, after[*changed]};
}

}  // namespace

std::optional<ProjectEdit> marker_set_edit(const std::string& organ, const MarkerSet& before,
                                           const MarkerSet& after) {
  const bool landmarks = !same_lists(before.landmarks, after.landmarks);
  const bool icp = !same_lists(before.icp, after.icp);
  const bool attachments = !same_lists(before.attachments, after.attachments);
  const int kinds = landmarks + icp + attachments;
  if (kinds == 0) return std::nullopt;
  std::optional<ProjectEdit> edit;
  if (kinds == 1 && landmarks)
    edit = single_edit(organ, MarkerKind::landmark, before.landmarks, after.landmarks);
  if (kinds == 1 && icp) edit = single_edit(organ, MarkerKind::icp, before.icp, after.icp);
  if (kinds == 1 && attachments)
    edit = single_edit(organ, MarkerKind::attachment, before.attachments, after.attachments);
  if (!edit) edit = SetMarkers{organ, after};
  return edit;
}

}  // namespace pf
