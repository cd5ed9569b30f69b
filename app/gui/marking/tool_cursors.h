#pragma once
// The mouse cursor and toolbar icon of each marking tool: a thin crosshair (its hot spot is
// the exact point placed) in the tool's colour with its letter (L, I, A) beside it.
#include <QColor>
#include <QCursor>
#include <QIcon>

namespace pf {

QCursor tool_cursor(const QColor& color, QChar letter);
QIcon tool_icon(const QColor& color, QChar letter);

}  // namespace pf
