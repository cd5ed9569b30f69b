// SliceView's mouse and keys: see slice_view.h for the bindings.
#include "viewers/slice_view.h"

#include "viewers/slice_view_impl.h"

#include <QEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

#include <cmath>

namespace pf {

bool SliceView::eventFilter(QObject* watched, QEvent* event) {
  if (watched != impl_->view.widget) return QWidget::eventFilter(watched, event);
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      impl_->view.widget->setFocus();
      impl_->drag_start = impl_->drag_last = mouse->pos();
      if (mouse->button() == Qt::LeftButton && (mouse->modifiers() & Qt::ShiftModifier)) {
        impl_->drag = DragMode::WindowLevel;
        impl_->drag_start_window_level = impl_->scene->windowLevel();
      } else if (mouse->button() == Qt::LeftButton) {
        impl_->drag = DragMode::Cursor;
        impl_->scene->setCursor(lpsAtPosition(mouse->pos()));
        if (impl_->scene->volume()) emit hovered(lpsAtPosition(mouse->pos()));
      } else if (mouse->button() == Qt::MiddleButton) {
        impl_->drag = DragMode::Pan;
      } else if (mouse->button() == Qt::RightButton) {
        impl_->drag = DragMode::Zoom;
      }
      return true;
    }
    case QEvent::MouseMove: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      const QPoint delta = mouse->pos() - impl_->drag_last;
      switch (impl_->drag) {
        case DragMode::Cursor:
          impl_->scene->setCursor(lpsAtPosition(mouse->pos()));
          break;
        case DragMode::WindowLevel: {
          const Volume* volume = impl_->scene->volume();
          if (!volume) break;
          const auto range = volume->value_range();
          const QPoint total = mouse->pos() - impl_->drag_start;
          impl_->scene->setWindowLevel(dragged_window_level(
              impl_->drag_start_window_level, total.x(), -total.y(), range[1] - range[0]));
          break;
        }
        case DragMode::Pan: {
          const Eigen::Vector3d shift =
              impl_->displayToWorld(impl_->drag_last) - impl_->displayToWorld(mouse->pos());
          vtkCamera* camera = impl_->view.renderer->GetActiveCamera();
          Eigen::Vector3d focal, position;
          camera->GetFocalPoint(focal.data());
          camera->GetPosition(position.data());
          focal += shift;
          position += shift;
          camera->SetFocalPoint(focal.data());
          camera->SetPosition(position.data());
          impl_->camera_adjusted = true;
          impl_->render();
          break;
        }
        case DragMode::Zoom:
          zoomBy(std::pow(1.01, -delta.y()));
          break;
        case DragMode::None:
          break;
      }
      impl_->drag_last = mouse->pos();
      if (impl_->scene->volume()) emit hovered(lpsAtPosition(mouse->pos()));
      return true;
    }
    case QEvent::MouseButtonRelease:
      impl_->drag = DragMode::None;
      return true;
    case QEvent::MouseButtonDblClick:
      return true;
    case QEvent::Wheel: {
      auto* wheel = static_cast<QWheelEvent*>(event);
      const int notches = wheel->angleDelta().y() / 120;
      if (wheel->modifiers() & Qt::ControlModifier)
        zoomBy(std::pow(1.1, wheel->angleDelta().y() / 120.0));
      else if (notches != 0)
        scrollSlices(notches);
      return true;
    }
    case QEvent::KeyPress: {
      auto* key = static_cast<QKeyEvent*>(event);
      switch (key->key()) {
        case Qt::Key_Up:
        case Qt::Key_PageUp:
          scrollSlices(1);
          return true;
        case Qt::Key_Down:
        case Qt::Key_PageDown:
          scrollSlices(-1);
          return true;
        case Qt::Key_R:
          resetView();
          return true;
        default:
          return false;
      }
    }
    case QEvent::Resize: {
      // Let the widget resize its render window first, then refit unless the user zoomed.
      const bool handled = QWidget::eventFilter(watched, event);
      if (!impl_->camera_adjusted) impl_->resetCamera();
      return handled;
    }
    default:
      return QWidget::eventFilter(watched, event);
  }
}

}  // namespace pf
