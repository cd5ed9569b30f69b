#include "viewers/volume_view_3d.h"

#include "viewers/render_widget.h"
#include "viewers/slice_image.h"
#include "viewers/surface_actor.h"
#include "viewers/viewer_scene.h"

#include <QKeyEvent>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkImageActor.h>
#include <vtkLookupTable.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>

#include <vector>

namespace pf {

struct VolumeView3D::Impl {
  ViewerScene* scene;
  RenderWidget view;
  std::vector<std::unique_ptr<SliceImage>> planes;
  std::vector<vtkSmartPointer<vtkActor>> surfaces;
  vtkSmartPointer<vtkScalarBarActor> color_bar = vtkSmartPointer<vtkScalarBarActor>::New();

  explicit Impl(ViewerScene* s) : scene(s) {
    for (SliceOrientation orientation : all_slice_orientations)
      planes.push_back(std::make_unique<SliceImage>(orientation));
    color_bar->SetNumberOfLabels(5);
    color_bar->SetLabelFormat("%.3g");
    // Along the bottom, where the title has the view's width.
    color_bar->SetOrientationToHorizontal();
    color_bar->SetPosition(0.1, 0.02);
    color_bar->SetWidth(0.8);
    color_bar->SetHeight(0.14);
    color_bar->UnconstrainedFontSizeOn();
    color_bar->GetTitleTextProperty()->SetFontSize(14);
    color_bar->GetLabelTextProperty()->SetFontSize(12);
    color_bar->VisibilityOff();
  }

  // The bar shows the first visible mesh painted with a field.
  void rebuildSurfaces() {
    for (auto& actor : surfaces) view.renderer->RemoveActor(actor);
    surfaces.clear();
    color_bar->VisibilityOff();
    for (int m = 0; m < scene->meshCount(); ++m) {
      const MeshColoring& coloring = scene->meshColoring(m);
      auto actor = surface_actor(scene->meshSurface(m), scene->meshColor(m), coloring);
      actor->SetVisibility(scene->meshVisible(m));
      if (!coloring.empty() && scene->meshVisible(m) && !color_bar->GetVisibility()) {
        color_bar->SetLookupTable(coloring_lookup_table(coloring));
        color_bar->SetTitle(coloring.title.toStdString().c_str());
        color_bar->VisibilityOn();
      }
      view.renderer->AddActor(actor);
      surfaces.push_back(actor);
    }
  }

  void resetCamera() {
    vtkCamera* camera = view.renderer->GetActiveCamera();
    // Seen from the front (anterior = -y in LPS), a little from the patient's left and above so
    // all three planes show, head up.
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(0.5, -1, 0.4);
    camera->SetViewUp(0, 0, 1);
    view.renderer->ResetCamera();
  }

  void render() { view.widget->renderWindow()->Render(); }
};

VolumeView3D::VolumeView3D(ViewerScene* scene, QWidget* parent)
    : QWidget(parent), impl_(std::make_unique<Impl>(scene)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  impl_->view = make_render_widget(this);
  layout->addWidget(impl_->view.widget);
  impl_->view.renderer->SetBackground(0.1, 0.1, 0.15);
  impl_->view.widget->interactor()->SetInteractorStyle(
      vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New());
  impl_->view.widget->installEventFilter(this);
  setObjectName("view_3d");
  for (auto& plane : impl_->planes) impl_->view.renderer->AddViewProp(plane->actor());
  impl_->view.renderer->AddViewProp(impl_->color_bar);

  connect(scene, &ViewerScene::volumeChanged, this, [this] {
    for (auto& plane : impl_->planes) {
      plane->setVolume(impl_->scene->volume(), impl_->scene->voxelImage());
      plane->setPlanePoint(impl_->scene->cursor());
    }
    impl_->resetCamera();
    impl_->render();
  });
  connect(scene, &ViewerScene::meshesChanged, this, [this] {
    impl_->rebuildSurfaces();
    if (!impl_->scene->volume()) impl_->resetCamera();
    impl_->render();
  });
  connect(scene, &ViewerScene::meshStyleChanged, this, [this] {
    impl_->rebuildSurfaces();
    impl_->render();
  });
  connect(scene, &ViewerScene::meshGeometryChanged, this, [this] {
    impl_->view.renderer->ResetCameraClippingRange();
    impl_->render();
  });
  connect(scene, &ViewerScene::cursorChanged, this, [this](const Eigen::Vector3d& lps) {
    for (auto& plane : impl_->planes) plane->setPlanePoint(lps);
    impl_->view.renderer->ResetCameraClippingRange();
    impl_->render();
  });
  connect(scene, &ViewerScene::windowLevelChanged, this, [this] {
    for (auto& plane : impl_->planes) plane->setWindowLevel(impl_->scene->windowLevel());
    impl_->render();
  });
}

VolumeView3D::~VolumeView3D() = default;

QWidget* VolumeView3D::renderArea() const { return impl_->view.widget; }

QPoint VolumeView3D::positionOfLps(const Eigen::Vector3d& lps) const {
  return world_to_widget(impl_->view, lps);
}

void VolumeView3D::rayAtPosition(const QPoint& position, Eigen::Vector3d* near_point,
                                 Eigen::Vector3d* far_point) const {
  *near_point = widget_to_world(impl_->view, position, 0.0);
  *far_point = widget_to_world(impl_->view, position, 1.0);
}

vtkRenderer* VolumeView3D::renderer() const { return impl_->view.renderer; }

void VolumeView3D::resetView() {
  impl_->resetCamera();
  impl_->render();
}

QString VolumeView3D::colorBarTitle() const {
  return impl_->color_bar->GetVisibility() ? QString(impl_->color_bar->GetTitle()) : QString();
}

QImage VolumeView3D::renderedImage() const { return render_widget_image(impl_->view); }

bool VolumeView3D::eventFilter(QObject* watched, QEvent* event) {
  if (watched == impl_->view.widget && event->type() == QEvent::KeyPress &&
      static_cast<QKeyEvent*>(event)->key() == Qt::Key_R) {
    resetView();
    return true;
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace pf
