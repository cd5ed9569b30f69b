#pragma once
// Draws the document's markers in the four views and answers "which marker is under the
// mouse": in a slice view the markers within half a slice of its plane, in the 3D view all of
// them; landmark pairs as their two points joined by a line. Selected markers and the worst
// error of each kind are drawn larger (white and pink).
#include "app/gui/marking/marker_document.h"

#include <QColor>
#include <QObject>
#include <QPoint>

#include <memory>
#include <vector>

namespace pf {

class FourUpView;
class ViewerScene;

struct MarkerColors {
  static QColor of(MarkerKind kind, MarkerEnd end);
  static QColor selected() { return QColor(255, 255, 255); }
  static QColor worst() { return QColor(255, 40, 160); }
  static QColor link() { return QColor(255, 255, 140); }
};

// A marker point under the mouse.
struct MarkerHit {
  MarkerId id = 0;
  MarkerEnd end = MarkerEnd::Scan;
  explicit operator bool() const { return id != 0; }
};

class MarkerDisplay : public QObject {
  Q_OBJECT

 public:
  MarkerDisplay(MarkerDocument* document, ViewerScene* scene, FourUpView* views,
                QObject* parent = nullptr);
  ~MarkerDisplay() override;

  // The shown point of `organ` nearest to `position` in `view` (renderArea() of a slice view or
  // of the 3D view) within `pixels`, of `kind` only; none when there is none.
  MarkerHit hitAt(const QWidget* view, const QPoint& position, int organ, MarkerKind kind,
                  int pixels) const;
  // Redraws every view once the event loop runs (the document's changes call it).
  void refresh();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf
