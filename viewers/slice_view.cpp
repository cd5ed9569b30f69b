#include "viewers/slice_view.h"

#include "viewers/slice_view_impl.h"

#include <QVBoxLayout>

#include <vtkImageActor.h>

#include <cmath>

namespace pf {

SliceView::SliceView(ViewerScene* scene, SliceOrientation orientation, QWidget* parent)
    : QWidget(parent), impl_(std::make_unique<Impl>(scene, orientation)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  impl_->view = make_render_widget(this);
  layout->addWidget(impl_->view.widget);
  QVTKOpenGLNativeWidget* widget = impl_->view.widget;
  // All interaction is handled here in Qt terms; VTK's interactor style would fight it.
  widget->interactor()->SetInteractorStyle(nullptr);
  widget->setMouseTracking(true);
  widget->setFocusPolicy(Qt::StrongFocus);
  widget->installEventFilter(this);
  setObjectName(QString(slice_orientation_name(orientation)).toLower() + "_view");

  vtkRenderer* renderer = impl_->view.renderer;
  renderer->AddViewProp(impl_->image.actor());
  renderer->AddActor(impl_->crosshair.actor());
  impl_->labels = std::make_unique<ViewLabels>(renderer);
  impl_->updateLabels();

  connect(scene, &ViewerScene::volumeChanged, this, [this] {
    impl_->image.setVolume(impl_->scene->volume(), impl_->scene->voxelImage());
    impl_->followCursor();
    impl_->resetCamera();
    impl_->render();
  });
  connect(scene, &ViewerScene::meshesChanged, this, [this] {
    impl_->rebuildContours();
    impl_->render();
  });
  connect(scene, &ViewerScene::meshStyleChanged, this, [this] {
    impl_->rebuildContours();
    impl_->render();
  });
  // The cutters read the moved points on the next render.
  connect(scene, &ViewerScene::meshGeometryChanged, this, [this] { impl_->render(); });
  connect(scene, &ViewerScene::cursorChanged, this, [this] {
    impl_->followCursor();
    impl_->render();
  });
  connect(scene, &ViewerScene::windowLevelChanged, this, [this] {
    impl_->image.setWindowLevel(impl_->scene->windowLevel());
    impl_->render();
  });
}

SliceView::~SliceView() = default;

SliceOrientation SliceView::orientation() const { return impl_->orientation; }

QWidget* SliceView::renderArea() const { return impl_->view.widget; }

Eigen::Vector3d SliceView::lpsAtPosition(const QPoint& position) const {
  const Eigen::Vector3d world = impl_->displayToWorld(position);
  const Eigen::Vector3d& n = impl_->axes.toward_viewer;
  return world - n * n.dot(world - impl_->scene->cursor());
}

QPoint SliceView::positionOfLps(const Eigen::Vector3d& lps) const {
  return world_to_widget(impl_->view, lps);
}

Eigen::Vector3d SliceView::viewCentre() const {
  Eigen::Vector3d focal;
  impl_->view.renderer->GetActiveCamera()->GetFocalPoint(focal.data());
  return focal;
}

double SliceView::millimetresPerPixel() const {
  const double scale = impl_->view.renderer->GetActiveCamera()->GetParallelScale();
  return 2.0 * scale / std::max(1, impl_->view.widget->height());
}

double SliceView::slicePosition() const { return impl_->axes.scroll.dot(impl_->scene->cursor()); }

QString SliceView::title() const { return QString::fromStdString(impl_->title); }

double SliceView::sliceStep() const {
  const Volume* volume = impl_->scene->volume();
  return volume ? slice_step(*volume, impl_->axes.scroll) : 1.0;
}

void SliceView::centreOn(const Eigen::Vector3d& lps) {
  vtkCamera* camera = impl_->view.renderer->GetActiveCamera();
  Eigen::Vector3d focal, position;
  camera->GetFocalPoint(focal.data());
  camera->GetPosition(position.data());
  const Eigen::Vector3d& n = impl_->axes.toward_viewer;
  const Eigen::Vector3d in_plane = (lps - focal) - n * n.dot(lps - focal);
  focal += in_plane;
  position += in_plane;
  camera->SetFocalPoint(focal.data());
  camera->SetPosition(position.data());
  impl_->camera_adjusted = true;
  impl_->render();
}

vtkRenderer* SliceView::renderer() const { return impl_->view.renderer; }

void SliceView::scrollSlices(int count) {
  if (!impl_->scene->volume()) return;
  impl_->scene->setCursor(impl_->scene->cursor() + impl_->axes.scroll * (count * sliceStep()));
}

void SliceView::zoomBy(double factor) {
  impl_->view.renderer->GetActiveCamera()->Zoom(factor);
  impl_->camera_adjusted = true;
  impl_->render();
}

void SliceView::resetView() {
  impl_->resetCamera();
  impl_->render();
}

QImage SliceView::renderedImage() const { return render_widget_image(impl_->view); }

}  // namespace pf
