#pragma once
// The 3D view of a ViewerScene: the three slice planes (textured with the scan) at the linked
// cursor and the template meshes as surfaces, in LPS mm. Rotate with the left mouse button,
// pan with the middle one, zoom with the wheel or right drag; R resets the view (seen from the
// front, a little from the left and above, head up). A mesh painted with a scalar field
// (ViewerScene::setMeshColoring) gets a colour bar along the bottom.
#include <Eigen/Core>
#include <QImage>
#include <QPoint>
#include <QString>
#include <QWidget>

#include <memory>

class vtkRenderer;

namespace pf {

class ViewerScene;

class VolumeView3D : public QWidget {
  Q_OBJECT

 public:
  explicit VolumeView3D(ViewerScene* scene, QWidget* parent = nullptr);
  ~VolumeView3D() override;

  QWidget* renderArea() const;
  // Where an LPS point appears in renderArea() (Qt pixels), and the line of sight through a
  // position of renderArea(): its points on the near and far clipping planes (LPS mm).
  QPoint positionOfLps(const Eigen::Vector3d& lps) const;
  void rayAtPosition(const QPoint& position, Eigen::Vector3d* near_point,
                     Eigen::Vector3d* far_point) const;
  // For overlays drawn in LPS mm (markers, result surfaces); render them with the view.
  vtkRenderer* renderer() const;
  void resetView();
  QImage renderedImage() const;
  // The colour bar's title while a mesh painted with a field is shown, else empty.
  QString colorBarTitle() const;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf
