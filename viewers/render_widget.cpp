#include "viewers/render_widget.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include <cmath>

namespace pf {

RenderWidget make_render_widget(QWidget* parent) {
  RenderWidget view;
  view.widget = new QVTKOpenGLNativeWidget(parent);
  auto window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  view.widget->setRenderWindow(window);
  view.renderer = vtkSmartPointer<vtkRenderer>::New();
  view.renderer->SetBackground(0.0, 0.0, 0.0);
  window->AddRenderer(view.renderer);
  view.widget->setMinimumSize(160, 160);
  return view;
}

Eigen::Vector3d widget_to_world(const RenderWidget& view, const QPoint& position, double depth) {
  const double ratio = view.widget->devicePixelRatioF();
  const int* size = view.widget->renderWindow()->GetSize();
  view.renderer->SetDisplayPoint(position.x() * ratio, size[1] - 1 - position.y() * ratio, depth);
  view.renderer->DisplayToWorld();
  const double* w = view.renderer->GetWorldPoint();
  return Eigen::Vector3d(w[0], w[1], w[2]) / (w[3] != 0.0 ? w[3] : 1.0);
}

QPoint world_to_widget(const RenderWidget& view, const Eigen::Vector3d& world) {
  view.renderer->SetWorldPoint(world.x(), world.y(), world.z(), 1.0);
  view.renderer->WorldToDisplay();
  const double* d = view.renderer->GetDisplayPoint();
  const double ratio = view.widget->devicePixelRatioF();
  const int* size = view.widget->renderWindow()->GetSize();
  return QPoint(static_cast<int>(std::lround(d[0] / ratio)),
                static_cast<int>(std::lround((size[1] - 1 - d[1]) / ratio)));
}

QImage render_widget_image(const RenderWidget& view) {
  view.widget->renderWindow()->Render();
  return view.widget->grabFramebuffer();
}

}  // namespace pf
