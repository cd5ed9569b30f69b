#pragma once
// A separation as the views show it: each separated organ's surface before and after as review
// meshes in the organ's colour, with its triangles inside another organ drawn apart in the
// highlight colour (in 3D, and as highlighted stretches of its contour on the slices, which
// outline the overlap region between the two organs' contours). One of the two states is
// shown at a time.
#include "app/gui/separation/separation_runner.h"

#include <QColor>
#include <QObject>

#include <vector>

class vtkPolyData;

namespace pf {

class ViewerScene;

class SeparationOverlay : public QObject {
  Q_OBJECT

 public:
  // Magenta: it stands out on grey-scale scans and against the (reddish) muscle colours, and no
  // blend of red, green and grey surfaces in 3D looks like it.
  static QColor highlightColor() { return QColor(255, 0, 255); }

  explicit SeparationOverlay(ViewerScene* scene, QObject* parent = nullptr);

  // Replaces a previous overlay by the outcome's organs, drawn in `colors` (one per muscle).
  void show(const SeparationOutcome& outcome, const std::vector<QColor>& colors);
  void clear();
  bool isEmpty() const { return parts_.empty(); }
  // False once the scene has dropped every part (another project opened).
  bool inScene() const;

  // Before (the input shapes and their overlaps) or after the separation.
  void setShowingBefore(bool before);
  bool showingBefore() const { return showing_before_; }
  void setVisible(bool visible);
  bool isVisible() const { return visible_; }

  // The scene index of a muscle's part (its overlapping triangles, or the rest of its surface)
  // before or after; -1 when that part has no triangles or is not shown.
  int partIndex(int muscle, bool before, bool overlapping) const;

 private:
  struct Part {
    int muscle = 0;
    bool before = false;
    bool overlapping = false;
    const vtkPolyData* surface = nullptr;
  };
  void addPart(const Mesh& surface, const QString& name, const QColor& color, Part part);
  void updateVisibility();
  int indexOf(const vtkPolyData* surface) const;

  ViewerScene* scene_;
  std::vector<Part> parts_;
  bool showing_before_ = false;
  bool visible_ = true;
};

}  // namespace pf
