#pragma once
// The marking tools and what the mouse does with them in the four views (one tool at a time,
// like Slicer's place mode):
//   Landmark pair  1st click: on the template (3D view, or its contour in a slice view: snapped
//                  to the surface); 2nd click: the same point in the scan (a slice view).
//   ICP marker     a click on the organ boundary in any slice view.
//   Attachment     paint the insertion region on a bone in the 3D view (press and drag on the
//                  bone): each bone vertex within the brush radius becomes an attachment.
// A press and release within click_tolerance_pixels is a click, placed at the press point;
// moving farther makes it a pan (slice views) or a rotation (3D), which never places or moves
// a marker. Markers of the tool's kind move only when dragged themselves (slice views; a
// landmark's template point also along the template in 3D); locked ones do not move.
// Middle/right buttons and modified clicks keep their navigation meaning.
#include "app/gui/marking/marker_document.h"

#include <Eigen/Core>
#include <QObject>
#include <QString>

#include <memory>

class QAction;
class QActionGroup;

namespace pf {

class FourUpView;
class MarkerDisplay;
class ViewerScene;

enum class MarkingTool { Navigate, Landmark, Icp, Attachment };

class MarkingTools : public QObject {
  Q_OBJECT

 public:
  static constexpr int click_tolerance_pixels = 4;
  static constexpr int marker_grab_pixels = 7;

  MarkingTools(MarkerDocument* document, MarkerDisplay* display, ViewerScene* scene,
               FourUpView* views, QObject* parent = nullptr);
  ~MarkingTools() override;

  MarkingTool tool() const;
  void setTool(MarkingTool tool);
  // Checkable actions with icon, shortcut (Esc, L, I, A) and tool tip, one per tool.
  QAction* action(MarkingTool tool) const;

  // The organ the tools mark (an index of the document), -1 for none. New template meshes of
  // the scene become organs; the first one is active until the user picks another.
  int activeOrgan() const;
  void setActiveOrgan(int organ);

  // Scene meshes that are bones (by mesh name): the attachment tool paints on them, they are
  // no organs. Call before the mesh is added to the scene.
  void addBone(const QString& mesh_name);
  bool isBone(const QString& mesh_name) const;
  // Another case: no mesh is a bone (and no bone has patient targets) until added again.
  void forgetBones();
  // The patient's bone, same vertex order as the bone `mesh_name`: the targets of its
  // attachments (without it, a bone vertex is its own target). Updates the existing
  // attachments of that bone in one undoable edit. Throws std::invalid_argument when the
  // vertex count differs.
  void setBoneTargets(const QString& mesh_name, const Eigen::MatrixX3d& vertices);

  double brushRadius() const;  // mm
  void setBrushRadius(double mm);

 signals:
  void toolChanged(MarkingTool tool);
  void activeOrganChanged(int organ);
  void message(const QString& text);  // for the status bar

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf
