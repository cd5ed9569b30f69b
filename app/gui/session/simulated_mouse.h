#pragma once
// Simulated mouse input on a render widget, as a person's hand gives it: the buttons held
// during moves are set (QTest's own mouseMove does not), so the views see real drags. Used by
// --test-script and the GUI tests.
#include <QEvent>
#include <QPoint>
#include <QWidget>

#include <vector>

namespace pf {

void send_mouse(QWidget* area, QEvent::Type type, const QPoint& at, Qt::MouseButton button,
                Qt::MouseButtons buttons);
// Left press and release at one point.
void left_click(QWidget* area, const QPoint& at);
// Left press at `path.front()`, moves through the rest of `path`, release at its last point.
void left_drag(QWidget* area, const std::vector<QPoint>& path);
// `path` from `from` to `to` in `steps` equal moves.
std::vector<QPoint> straight_path(const QPoint& from, const QPoint& to, int steps);

}  // namespace pf
