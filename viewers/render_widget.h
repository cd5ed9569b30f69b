#pragma once
// A QVTKOpenGLNativeWidget with its render window and one renderer, as every view needs.
// Internal to pf_viewers.
#include <QImage>
#include <vtkSmartPointer.h>

class QVTKOpenGLNativeWidget;
class QWidget;
class vtkRenderer;

namespace pf {

struct RenderWidget {
  QVTKOpenGLNativeWidget* widget = nullptr;  // owned by its Qt parent
  vtkSmartPointer<vtkRenderer> renderer;
};

RenderWidget make_render_widget(QWidget* parent);

// The pixels the widget shows, read back from its framebuffer after a fresh render.
QImage render_widget_image(const RenderWidget& view);

}  // namespace pf
