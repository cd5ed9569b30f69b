#include "app/gui/session/simulated_mouse.h"

#include <QApplication>
#include <QMouseEvent>

#include <cmath>

namespace pf {

void send_mouse(QWidget* area, QEvent::Type type, const QPoint& at, Qt::MouseButton button,
                Qt::MouseButtons buttons) {
  QMouseEvent event(type, at, area->mapToGlobal(at), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(area, &event);
}

void left_click(QWidget* area, const QPoint& at) { left_drag(area, {at}); }

void left_drag(QWidget* area, const std::vector<QPoint>& path) {
  send_mouse(area, QEvent::MouseButtonPress, path.front(), Qt::LeftButton, Qt::LeftButton);
  for (std::size_t k = 1; k < path.size(); ++k)
    send_mouse(area, QEvent::MouseMove, path[k], Qt::NoButton, Qt::LeftButton);
  send_mouse(area, QEvent::MouseButtonRelease, path.back(), Qt::LeftButton, Qt::NoButton);
}

std::vector<QPoint> straight_path(const QPoint& from, const QPoint& to, int steps) {
  std::vector<QPoint> path{from};
  for (int k = 1; k <= steps; ++k) {
    const double t = double(k) / steps;
    path.emplace_back(static_cast<int>(std::lround(from.x() + t * (to.x() - from.x()))),
                      static_cast<int>(std::lround(from.y() + t * (to.y() - from.y()))));
  }
  return path;
}

}  // namespace pf
