#include "viewers/render_widget.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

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

QImage render_widget_image(const RenderWidget& view) {
  view.widget->renderWindow()->Render();
  return view.widget->grabFramebuffer();
}

}  // namespace pf
