#pragma once
// One anatomical slice view (axial, coronal or sagittal) of a ViewerScene.
// Mouse and keys (close to ITK-SNAP and 3D Slicer):
//   left click / drag        move the linked cursor (all views follow)
//   Shift + left drag        window/level (right = wider window, up = brighter)
//   middle drag              pan            right drag (up/down), Ctrl + wheel   zoom
//   wheel, Up/Down, PageUp/PageDown   previous/next slice (one voxel spacing)
//   R                        reset the view (zoom and pan)
#include "viewers/slice_geometry.h"

#include <QImage>
#include <QPoint>
#include <QWidget>

#include <Eigen/Core>

#include <memory>

class vtkRenderer;

namespace pf {

class ViewerScene;

class SliceView : public QWidget {
  Q_OBJECT

 public:
  SliceView(ViewerScene* scene, SliceOrientation orientation, QWidget* parent = nullptr);
  ~SliceView() override;

  SliceOrientation orientation() const;
  // The widget that receives the mouse and keys (the VTK render widget).
  QWidget* renderArea() const;

  // The LPS point (mm) on this view's slice under a position of renderArea() (Qt pixels).
  Eigen::Vector3d lpsAtPosition(const QPoint& position) const;
  // Where an LPS point appears in renderArea() (Qt pixels), after projecting it on the view.
  QPoint positionOfLps(const Eigen::Vector3d& lps) const;
  // The LPS point at the centre of the view (the camera's focal point) and the size of a screen
  // pixel in mm (parallel projection: the same everywhere in the view).
  Eigen::Vector3d viewCentre() const;
  double millimetresPerPixel() const;
  // The slice position in mm along the view's scroll direction (S, A or R).
  double slicePosition() const;
  double sliceStep() const;
  // The title line in the upper-left corner (slice_title()).
  QString title() const;

  // Pans (keeping the zoom) so that `lps` projects onto the centre of the view.
  void centreOn(const Eigen::Vector3d& lps);
  // For overlays drawn in LPS mm (markers, result contours); render() after changing them.
  vtkRenderer* renderer() const;

  void scrollSlices(int count);
  void zoomBy(double factor);
  void resetView();
  QImage renderedImage() const;

 signals:
  // The LPS point under the mouse, for the status bar.
  void hovered(const Eigen::Vector3d& lps);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf
