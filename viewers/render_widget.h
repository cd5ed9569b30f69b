#pragma once
// A QVTKOpenGLNativeWidget with its render window and one renderer, as every view needs.
// Internal to pf_viewers.
#include <Eigen/Core>
#include <QImage>
#include <QPoint>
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

// A widget position (Qt pixels, origin top left) at display depth `depth` (0 = near clipping
// plane, 1 = far) in world coordinates, and a world point's widget position.
Eigen::Vector3d widget_to_world(const RenderWidget& view, const QPoint& position, double depth);
QPoint world_to_widget(const RenderWidget& view, const Eigen::Vector3d& world);

// The pixels the widget shows, read back from its framebuffer after a fresh render.
QImage render_widget_image(const RenderWidget& view);

}  // namespace pf
