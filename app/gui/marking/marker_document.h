#pragma once
// The clinician's markers of every organ (template) in the app: landmark pairs, ICP markers and
// attachments, each with a label, LPS mm positions, a lock flag and, after a fit, its error.
// Every edit is one QUndoCommand on undoStack() (Ctrl+Z / Ctrl+Shift+Z); selection and fit
// errors are view state, not edits. Qt Core/Widgets only (no VTK).
#include "core/types/markers.h"
#include "io/project/project_edit.h"  // pf::MarkerKind, shared with the project journal

#include <Eigen/Core>
#include <QObject>
#include <QString>

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

class QUndoStack;

namespace pf {

inline constexpr std::array<MarkerKind, 3> all_marker_kinds{MarkerKind::landmark, MarkerKind::icp,
                                                            MarkerKind::attachment};

using MarkerId = std::uint64_t;  // unique within a document, never reused; 0 = none

inline const Eigen::Vector3d unset_position =
    Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());

struct MarkerRecord {
  MarkerId id = 0;
  MarkerKind kind = MarkerKind::icp;
  std::string label;
  // ICP marker: the point on the organ boundary in the scan. Landmark: its position in the scan
  // (unset until the second click). Attachment: the bone vertex on the patient's bone.
  Eigen::Vector3d position = unset_position;
  // Landmark: the template's point. Attachment: the bone vertex where the template is.
  Eigen::Vector3d template_point = unset_position;
  // Attachment: the bone mesh and its vertex (-1: read from a file without vertex indices).
  std::string bone;
  int bone_vertex = -1;
  bool locked = false;
  double error = std::numeric_limits<double>::quiet_NaN();  // mm after a fit; NaN: none

  bool hasPosition() const { return position.allFinite(); }
  bool hasTemplatePoint() const { return template_point.allFinite(); }
  bool hasError() const { return error == error; }
  // What a fit can use: both points of a pair, the position of an ICP marker.
  bool complete() const { return hasPosition() && (kind == MarkerKind::icp || hasTemplatePoint()); }

  // A landmark or attachment read from a file, and an ICP marker (no id yet).
  static MarkerRecord fromPair(const MarkerPair& pair, MarkerKind kind);
  static MarkerRecord fromPoint(const MarkerPoint& point);
};

// Which point of a marker: its position in the scan or (pairs) its point on the template.
enum class MarkerEnd { Scan, Template };

class MarkerDocument : public QObject {
  Q_OBJECT

 public:
  explicit MarkerDocument(QObject* parent = nullptr);
  ~MarkerDocument() override;

  QUndoStack* undoStack() const { return undo_stack_; }

  // Organs are named after their template mesh. Adding one is not an edit (it has no markers).
  int organCount() const { return static_cast<int>(organs_.size()); }
  QString organName(int organ) const;
  int organIndex(const QString& name) const;  // -1: none
  int addOrgan(const QString& name);          // the existing index when already there

  const std::vector<MarkerRecord>& markers(int organ, MarkerKind kind) const;
  const MarkerRecord* marker(MarkerId id) const;  // nullptr: no such marker (deleted)
  int organOf(MarkerId id) const;                 // -1: none

  // Edits, each one undoable command. Positions are LPS mm. Labels left empty get the next
  // free one of their kind ("L3", "I12", "A7").
  MarkerId placeIcpMarker(int organ, const Eigen::Vector3d& lps);
  // A landmark pair is placed in two clicks: the template point, then the scan point.
  MarkerId placeLandmarkTemplatePoint(int organ, const Eigen::Vector3d& lps);
  void placeLandmarkScanPoint(MarkerId id, const Eigen::Vector3d& lps);
  // The landmark waiting for its scan point (the latest one), or 0.
  MarkerId pendingLandmark(int organ) const;
  // Several new markers of one kind at once (an attachment brush stroke, an import).
  std::vector<MarkerId> addMarkers(int organ, std::vector<MarkerRecord> markers,
                                   const QString& text);
  // Returns false (and changes nothing) for a locked or missing marker.
  bool moveMarker(MarkerId id, MarkerEnd end, const Eigen::Vector3d& lps);
  void renameMarker(MarkerId id, const std::string& label);
  void setMarkerLocked(MarkerId id, bool locked);
  void removeMarkers(const std::vector<MarkerId>& ids);
  // Replaces markers (same ids) in one command, e.g. new attachment targets from a bone.
  void changeMarkers(const std::vector<MarkerRecord>& changed, const QString& text);
  // Every kind of `markers` appended to `organ` in one command; returns the new ids.
  std::vector<MarkerId> importMarkers(int organ, const MarkerSet& markers, const QString& source);

  // A drag shows the marker where the mouse is without an undo step; finishMove() then records
  // the whole drag as one move (or nothing when it ends where it began).
  void previewMove(MarkerId id, MarkerEnd end, const Eigen::Vector3d& lps);
  void finishMove(MarkerId id, const MarkerRecord& before);

  // For a fit: the complete markers of an organ in the engine's types, and the ids of the
  // markers behind each list entry (landmarks without their scan point are left out).
  MarkerSet markerSet(int organ) const;
  std::vector<MarkerId> markerSetIds(int organ, MarkerKind kind) const;
  // The bone vertex of each attachment of markerSet(organ), in its order (vertex -1: none).
  std::vector<BoneVertex> attachmentBoneVertices(int organ) const;
  // Per-marker errors (mm) after a fit, in the order of markerSet(organ)'s list of that kind.
  // Throws std::invalid_argument when the count differs. Moving a marker clears its error.
  void setMarkerErrors(int organ, MarkerKind kind, const std::vector<double>& errors_mm);
  void clearMarkerErrors(int organ);
  // The marker with the largest error of that kind, or 0 when none has one.
  MarkerId worstMarker(int organ, MarkerKind kind) const;

  const std::vector<MarkerId>& selection() const { return selection_; }
  void setSelection(const std::vector<MarkerId>& ids);
  bool isSelected(MarkerId id) const;

  // Everything, e.g. for a project file or the journal; restore() replaces all and clears the
  // undo history.
  struct Organ {
    std::string name;
    std::array<std::vector<MarkerRecord>, 3> markers;  // indexed by MarkerKind
  };
  const std::vector<Organ>& organs() const { return organs_; }
  void restore(std::vector<Organ> organs);

 signals:
  void organsChanged();
  void markersChanged(int organ);
  void errorsChanged(int organ);
  void selectionChanged();

 private:
  friend class MarkerEdit;
  std::vector<MarkerRecord>& list(int organ, MarkerKind kind);
  MarkerRecord* find(MarkerId id, int* organ = nullptr);
  std::string nextLabel(int organ, MarkerKind kind, int offset = 0) const;
  MarkerRecord newMarker(MarkerKind kind);
  // The primitive changes the commands make.
  void insert(int organ, std::size_t index, const MarkerRecord& marker);
  void erase(MarkerId id);
  void replace(const MarkerRecord& marker);

  QUndoStack* undo_stack_;
  std::vector<Organ> organs_;
  std::vector<MarkerId> selection_;
  MarkerId next_id_ = 1;
};

}  // namespace pf
