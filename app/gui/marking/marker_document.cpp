#include "app/gui/marking/marker_document.h"

#include <QUndoCommand>
#include <QUndoStack>

#include <algorithm>
#include <stdexcept>

namespace pf {

MarkerRecord MarkerRecord::fromPair(const MarkerPair& pair, MarkerKind kind) {
  MarkerRecord m;
  m.kind = kind;
  m.label = pair.label;
  m.template_point = pair.template_point;
  m.position = pair.target;
  m.locked = pair.locked;
  return m;
}

MarkerRecord MarkerRecord::fromPoint(const MarkerPoint& point) {
  MarkerRecord m;
  m.kind = MarkerKind::icp;
  m.label = point.label;
  m.position = point.position;
  m.locked = point.locked;
  return m;
}

namespace {

const char* label_prefix(MarkerKind kind) {
  switch (kind) {
    case MarkerKind::landmark:
      return "L";
    case MarkerKind::icp:
      return "I";
    case MarkerKind::attachment:
      return "A";
  }
  return "M";
}

bool same_point(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a == b || (!a.allFinite() && !b.allFinite());
}

}  // namespace

// The undo commands: each records what it needs to put the document back exactly, markers
// keep their ids (and list positions) across undo and redo.
class MarkerEdit : public QUndoCommand {
 public:
  MarkerEdit(MarkerDocument* document, const QString& text)
      : QUndoCommand(text), document_(document) {}

 protected:
  MarkerDocument* document_;
  void insert(int organ, std::size_t index, const MarkerRecord& m) {
    document_->insert(organ, index, m);
  }
  void erase(MarkerId id) { document_->erase(id); }
  void replace(const MarkerRecord& m) { document_->replace(m); }
  std::vector<MarkerRecord>& list(int organ, MarkerKind kind) {
    return document_->list(organ, kind);
  }
  MarkerRecord* find(MarkerId id, int* organ) { return document_->find(id, organ); }
};

namespace {

class AddMarkers : public MarkerEdit {
 public:
  AddMarkers(MarkerDocument* d, int organ, std::vector<MarkerRecord> markers, const QString& text)
      : MarkerEdit(d, text), organ_(organ), markers_(std::move(markers)) {}
  void redo() override {
    for (const MarkerRecord& m : markers_) insert(organ_, list(organ_, m.kind).size(), m);
  }
  void undo() override {
    for (auto m = markers_.rbegin(); m != markers_.rend(); ++m) erase(m->id);
  }

 private:
  int organ_;
  std::vector<MarkerRecord> markers_;
};

class RemoveMarkers : public MarkerEdit {
 public:
  RemoveMarkers(MarkerDocument* d, std::vector<MarkerId> ids, const QString& text)
      : MarkerEdit(d, text), ids_(std::move(ids)) {}
  void redo() override {
    removed_.clear();
    for (MarkerId id : ids_) {
      int organ = -1;
      const MarkerRecord* m = find(id, &organ);
      if (!m) continue;
      const std::vector<MarkerRecord>& markers = list(organ, m->kind);
      const auto index = static_cast<std::size_t>(m - markers.data());
      removed_.push_back({organ, index, *m});
      erase(id);
    }
  }
  void undo() override {
    // Back in reverse order, so every marker returns to the index it had.
    for (auto r = removed_.rbegin(); r != removed_.rend(); ++r)
      insert(r->organ, r->index, r->marker);
  }

 private:
  struct Removed {
    int organ;
    std::size_t index;
    MarkerRecord marker;
  };
  std::vector<MarkerId> ids_;
  std::vector<Removed> removed_;
};

class ChangeMarkers : public MarkerEdit {
 public:
  ChangeMarkers(MarkerDocument* d, std::vector<MarkerRecord> before,
                std::vector<MarkerRecord> after, const QString& text)
      : MarkerEdit(d, text), before_(std::move(before)), after_(std::move(after)) {}
  void redo() override {
    for (const MarkerRecord& m : after_) replace(m);
  }
  void undo() override {
    for (const MarkerRecord& m : before_) replace(m);
  }

 private:
  std::vector<MarkerRecord> before_, after_;
};

}  // namespace

MarkerDocument::MarkerDocument(QObject* parent)
    : QObject(parent), undo_stack_(new QUndoStack(this)) {}

MarkerDocument::~MarkerDocument() = default;

QString MarkerDocument::organName(int organ) const {
  return QString::fromStdString(organs_.at(organ).name);
}

int MarkerDocument::organIndex(const QString& name) const {
  const std::string wanted = name.toStdString();
  for (std::size_t o = 0; o < organs_.size(); ++o)
    if (organs_[o].name == wanted) return static_cast<int>(o);
  return -1;
}

int MarkerDocument::addOrgan(const QString& name) {
  const int existing = organIndex(name);
  if (existing >= 0) return existing;
  organs_.push_back({name.toStdString(), {}});
  emit organsChanged();
  return organCount() - 1;
}

const std::vector<MarkerRecord>& MarkerDocument::markers(int organ, MarkerKind kind) const {
  return organs_.at(organ).markers[static_cast<int>(kind)];
}

std::vector<MarkerRecord>& MarkerDocument::list(int organ, MarkerKind kind) {
  return organs_.at(organ).markers[static_cast<int>(kind)];
}

MarkerRecord* MarkerDocument::find(MarkerId id, int* organ) {
  for (std::size_t o = 0; o < organs_.size(); ++o)
    for (auto& markers : organs_[o].markers)
      for (MarkerRecord& m : markers)
        if (m.id == id) {
          if (organ) *organ = static_cast<int>(o);
          return &m;
        }
  return nullptr;
}

const MarkerRecord* MarkerDocument::marker(MarkerId id) const {
  return const_cast<MarkerDocument*>(this)->find(id);
}

int MarkerDocument::organOf(MarkerId id) const {
  int organ = -1;
  const_cast<MarkerDocument*>(this)->find(id, &organ);
  return organ;
}

std::string MarkerDocument::nextLabel(int organ, MarkerKind kind, int offset) const {
  // One past the largest number in use, so a deleted marker's label is not handed out again.
  const std::string prefix = label_prefix(kind);
  int largest = 0;
  for (const MarkerRecord& m : markers(organ, kind)) {
    if (m.label.size() <= prefix.size() || m.label.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = m.label.substr(prefix.size());
    if (std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
        digits.size() < 9)
      largest = std::max(largest, std::stoi(digits));
  }
  return prefix + std::to_string(largest + 1 + offset);
}

MarkerRecord MarkerDocument::newMarker(MarkerKind kind) {
  MarkerRecord m;
  m.id = next_id_++;
  m.kind = kind;
  return m;
}

void MarkerDocument::insert(int organ, std::size_t index, const MarkerRecord& marker) {
  std::vector<MarkerRecord>& markers = list(organ, marker.kind);
  markers.insert(markers.begin() + static_cast<std::ptrdiff_t>(std::min(index, markers.size())),
                 marker);
  emit markersChanged(organ);
}

void MarkerDocument::erase(MarkerId id) {
  int organ = -1;
  const MarkerRecord* m = find(id, &organ);
  if (!m) return;
  std::vector<MarkerRecord>& markers = list(organ, m->kind);
  markers.erase(markers.begin() + (m - markers.data()));
  const auto selected = std::find(selection_.begin(), selection_.end(), id);
  const bool was_selected = selected != selection_.end();
  if (was_selected) selection_.erase(selected);
  emit markersChanged(organ);
  if (was_selected) emit selectionChanged();
}

void MarkerDocument::replace(const MarkerRecord& marker) {
  int organ = -1;
  MarkerRecord* current = find(marker.id, &organ);
  if (!current) return;
  // An error belongs to the positions it was measured at.
  const double error = same_point(current->position, marker.position) &&
                               same_point(current->template_point, marker.template_point)
                           ? current->error
                           : MarkerRecord().error;
  *current = marker;
  current->error = error;
  emit markersChanged(organ);
}

MarkerId MarkerDocument::placeIcpMarker(int organ, const Eigen::Vector3d& lps) {
  MarkerRecord m = newMarker(MarkerKind::icp);
  m.label = nextLabel(organ, MarkerKind::icp);
  m.position = lps;
  undo_stack_->push(
      new AddMarkers(this, organ, {m}, "Place ICP marker " + QString::fromStdString(m.label)));
  return m.id;
}

MarkerId MarkerDocument::placeLandmarkTemplatePoint(int organ, const Eigen::Vector3d& lps) {
  MarkerRecord m = newMarker(MarkerKind::landmark);
  m.label = nextLabel(organ, MarkerKind::landmark);
  m.template_point = lps;
  undo_stack_->push(new AddMarkers(this, organ, {m},
                                   "Place template point of " + QString::fromStdString(m.label)));
  return m.id;
}

void MarkerDocument::placeLandmarkScanPoint(MarkerId id, const Eigen::Vector3d& lps) {
  const MarkerRecord* m = marker(id);
  if (!m) return;
  MarkerRecord after = *m;
  after.position = lps;
  undo_stack_->push(new ChangeMarkers(this, {*m}, {after},
                                      "Place scan point of " + QString::fromStdString(m->label)));
}

MarkerId MarkerDocument::pendingLandmark(int organ) const {
  const std::vector<MarkerRecord>& landmarks = markers(organ, MarkerKind::landmark);
  return !landmarks.empty() && !landmarks.back().hasPosition() ? landmarks.back().id : 0;
}

std::vector<MarkerId> MarkerDocument::addMarkers(int organ, std::vector<MarkerRecord> markers,
                                                 const QString& text) {
  std::array<int, 3> offsets{};
  std::vector<MarkerId> ids;
  for (MarkerRecord& m : markers) {
    const MarkerRecord fresh = newMarker(m.kind);
    m.id = fresh.id;
    if (m.label.empty()) m.label = nextLabel(organ, m.kind, offsets[static_cast<int>(m.kind)]++);
    ids.push_back(m.id);
  }
  if (!markers.empty()) undo_stack_->push(new AddMarkers(this, organ, std::move(markers), text));
  return ids;
}

bool MarkerDocument::moveMarker(MarkerId id, MarkerEnd end, const Eigen::Vector3d& lps) {
  const MarkerRecord* m = marker(id);
  if (!m || m->locked) return false;
  MarkerRecord after = *m;
  (end == MarkerEnd::Scan ? after.position : after.template_point) = lps;
  undo_stack_->push(
      new ChangeMarkers(this, {*m}, {after}, "Move " + QString::fromStdString(m->label)));
  return true;
}

void MarkerDocument::previewMove(MarkerId id, MarkerEnd end, const Eigen::Vector3d& lps) {
  MarkerRecord* m = find(id);
  if (!m || m->locked) return;
  MarkerRecord after = *m;
  (end == MarkerEnd::Scan ? after.position : after.template_point) = lps;
  replace(after);
}

void MarkerDocument::finishMove(MarkerId id, const MarkerRecord& before) {
  const MarkerRecord* m = marker(id);
  if (!m) return;
  const MarkerRecord after = *m;
  if (same_point(after.position, before.position) &&
      same_point(after.template_point, before.template_point))
    return;
  undo_stack_->push(
      new ChangeMarkers(this, {before}, {after}, "Move " + QString::fromStdString(m->label)));
}

void MarkerDocument::renameMarker(MarkerId id, const std::string& label) {
  const MarkerRecord* m = marker(id);
  if (!m || m->label == label) return;
  MarkerRecord after = *m;
  after.label = label;
  undo_stack_->push(
      new ChangeMarkers(this, {*m}, {after},
                        QString("Rename %1 to %2")
                            .arg(QString::fromStdString(m->label), QString::fromStdString(label))));
}

void MarkerDocument::setMarkerLocked(MarkerId id, bool locked) {
  const MarkerRecord* m = marker(id);
  if (!m || m->locked == locked) return;
  MarkerRecord after = *m;
  after.locked = locked;
  undo_stack_->push(new ChangeMarkers(
      this, {*m}, {after},
      QString(locked ? "Lock %1" : "Unlock %1").arg(QString::fromStdString(m->label))));
}

void MarkerDocument::removeMarkers(const std::vector<MarkerId>& ids) {
  std::vector<MarkerId> existing;
  for (MarkerId id : ids)
    if (marker(id)) existing.push_back(id);
  if (existing.empty()) return;
  const QString text = existing.size() == 1
                           ? "Delete " + QString::fromStdString(marker(existing[0])->label)
                           : QString("Delete %1 markers").arg(existing.size());
  undo_stack_->push(new RemoveMarkers(this, std::move(existing), text));
}

void MarkerDocument::changeMarkers(const std::vector<MarkerRecord>& changed, const QString& text) {
  std::vector<MarkerRecord> before, after;
  for (const MarkerRecord& m : changed) {
    const MarkerRecord* current = marker(m.id);
    if (!current) continue;
    before.push_back(*current);
    after.push_back(m);
  }
  if (!after.empty()) undo_stack_->push(new ChangeMarkers(this, before, after, text));
}

std::vector<MarkerId> MarkerDocument::importMarkers(int organ, const MarkerSet& set,
                                                    const QString& source) {
  std::vector<MarkerRecord> imported;
  const auto add_pairs = [&](const std::vector<MarkerPair>& pairs, MarkerKind kind) {
    for (const MarkerPair& pair : pairs) imported.push_back(MarkerRecord::fromPair(pair, kind));
  };
  add_pairs(set.landmarks, MarkerKind::landmark);
  for (const MarkerPoint& point : set.icp) imported.push_back(MarkerRecord::fromPoint(point));
  add_pairs(set.attachments, MarkerKind::attachment);
  return addMarkers(organ, std::move(imported),
                    QString("Import %1 markers from %2").arg(imported.size()).arg(source));
}

MarkerSet MarkerDocument::markerSet(int organ) const {
  MarkerSet set;
  for (const MarkerRecord& m : markers(organ, MarkerKind::landmark))
    if (m.complete()) set.landmarks.push_back({m.label, m.template_point, m.position, m.locked});
  for (const MarkerRecord& m : markers(organ, MarkerKind::icp))
    if (m.complete()) set.icp.push_back({m.label, m.position, m.locked});
  for (const MarkerRecord& m : markers(organ, MarkerKind::attachment))
    if (m.complete()) set.attachments.push_back({m.label, m.template_point, m.position, m.locked});
  return set;
}

std::vector<MarkerId> MarkerDocument::markerSetIds(int organ, MarkerKind kind) const {
  std::vector<MarkerId> ids;
  for (const MarkerRecord& m : markers(organ, kind))
    if (m.complete()) ids.push_back(m.id);
  return ids;
}

std::vector<BoneVertex> MarkerDocument::attachmentBoneVertices(int organ) const {
  std::vector<BoneVertex> vertices;
  for (const MarkerRecord& m : markers(organ, MarkerKind::attachment))
    if (m.complete()) vertices.push_back({m.bone, m.bone_vertex});
  return vertices;
}

void MarkerDocument::setMarkerErrors(int organ, MarkerKind kind,
                                     const std::vector<double>& errors_mm) {
  const std::vector<MarkerId> ids = markerSetIds(organ, kind);
  if (ids.size() != errors_mm.size())
    throw std::invalid_argument(std::to_string(errors_mm.size()) + " errors for " +
                                std::to_string(ids.size()) + " " + marker_kind_name(kind) +
                                "s of " + organs_.at(organ).name);
  for (std::size_t i = 0; i < ids.size(); ++i) find(ids[i])->error = errors_mm[i];
  emit errorsChanged(organ);
}

void MarkerDocument::clearMarkerErrors(int organ) {
  for (auto& markers : organs_.at(organ).markers)
    for (MarkerRecord& m : markers) m.error = MarkerRecord().error;
  emit errorsChanged(organ);
}

MarkerId MarkerDocument::worstMarker(int organ, MarkerKind kind) const {
  MarkerId worst = 0;
  double largest = -1.0;
  for (const MarkerRecord& m : markers(organ, kind))
    if (m.hasError() && m.error > largest) {
      largest = m.error;
      worst = m.id;
    }
  return worst;
}

void MarkerDocument::setSelection(const std::vector<MarkerId>& ids) {
  std::vector<MarkerId> existing;
  for (MarkerId id : ids)
    if (marker(id) && std::find(existing.begin(), existing.end(), id) == existing.end())
      existing.push_back(id);
  if (existing == selection_) return;
  selection_ = std::move(existing);
  emit selectionChanged();
}

bool MarkerDocument::isSelected(MarkerId id) const {
  return std::find(selection_.begin(), selection_.end(), id) != selection_.end();
}

void MarkerDocument::restore(std::vector<Organ> organs) {
  organs_ = std::move(organs);
  for (Organ& organ : organs_)
    for (auto& markers : organ.markers)
      for (MarkerRecord& m : markers) m.id = next_id_++;
  selection_.clear();
  undo_stack_->clear();
  emit organsChanged();
  for (int o = 0; o < organCount(); ++o) emit markersChanged(o);
  emit selectionChanged();
}

}  // namespace pf
