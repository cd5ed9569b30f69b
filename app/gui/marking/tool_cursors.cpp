#include "app/gui/marking/tool_cursors.h"

#include <QFont>
#include <QPainter>
#include <QPixmap>

namespace pf {
namespace {

QPixmap tool_pixmap(const QColor& color, QChar letter, int size, bool crosshair) {
  QPixmap pixmap(size, size);
  pixmap.fill(Qt::transparent);
  QPainter painter(&pixmap);
  painter.setRenderHint(QPainter::Antialiasing, !crosshair);
  const int c = size / 2;
  if (crosshair) {
    // Dark outline first so the cursor shows on bright and dark images alike.
    for (const auto& [pen_color, width] : {std::pair{QColor(0, 0, 0), 3}, std::pair{color, 1}}) {
      painter.setPen(QPen(pen_color, width));
      painter.drawLine(c, 0, c, c - 3);
      painter.drawLine(c, c + 3, c, size - 1);
      painter.drawLine(0, c, c - 3, c);
      painter.drawLine(c + 3, c, size - 1, c);
    }
  } else {
    painter.setPen(Qt::NoPen);
    painter.setBrush(color);
    painter.drawEllipse(QPointF(c, c), size * 0.22, size * 0.22);
  }
  QFont font = painter.font();
  font.setBold(true);
  font.setPixelSize(crosshair ? size / 3 : size / 2);
  painter.setFont(font);
  painter.setPen(crosshair ? color : QColor(20, 20, 20));
  const QRect box = crosshair ? QRect(c + 2, 0, c - 2, c - 2) : QRect(0, 0, size, size);
  painter.drawText(box, Qt::AlignCenter, QString(letter));
  return pixmap;
}

}  // namespace

QCursor tool_cursor(const QColor& color, QChar letter) {
  return QCursor(tool_pixmap(color, letter, 32, true), 16, 16);
}

QIcon tool_icon(const QColor& color, QChar letter) {
  return QIcon(tool_pixmap(color, letter, 32, false));
}

}  // namespace pf
