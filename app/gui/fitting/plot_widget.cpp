#include "app/gui/fitting/plot_widget.h"

#include <QPainter>
#include <QPolygonF>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pf {
namespace {

// About `count` round tick values (1, 2 or 5 times a power of ten apart) covering [low, high].
std::vector<double> ticks(double low, double high, int count, bool integers = false) {
  const double raw = std::max(integers ? 1.0 : 0.0, (high - low) / std::max(1, count));
  if (!(raw > 0)) return {low};
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / power < 1.5 ? power : raw / power < 3.5 ? 2 * power : 5 * power;
  std::vector<double> values;
  for (double v = std::ceil(low / step - 1e-9) * step; v <= high + 1e-9 * step; v += step)
    values.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return values;
}

struct Range {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    low = std::min(low, v);
    high = std::max(high, v);
  }
  void widenIfFlat() {
    if (!(low <= high)) low = 0, high = 1;
    if (high - low < 1e-12 * std::max(1.0, std::abs(high))) low -= 0.5, high += 0.5;
  }
};

}  // namespace

PlotSeries histogram_series(const QString& name, const QColor& color,
                            const std::vector<double>& values, double low, double high, int bins) {
  PlotSeries series{name, color, {}, {}};
  const double width = (high - low) / bins;
  series.x.resize(static_cast<std::size_t>(bins));
  series.y.assign(static_cast<std::size_t>(bins), 0.0);
  for (int b = 0; b < bins; ++b) series.x[static_cast<std::size_t>(b)] = low + (b + 0.5) * width;
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    const int b = std::clamp(static_cast<int>(std::floor((v - low) / width)), 0, bins - 1);
    series.y[static_cast<std::size_t>(b)] += 1.0;
  }
  return series;
}

PlotWidget::PlotWidget(QWidget* parent) : QWidget(parent) {
  setMinimumSize(240, 160);
  setAutoFillBackground(true);
  QPalette p = palette();
  p.setColor(QPalette::Window, Qt::white);
  setPalette(p);
}

void PlotWidget::setData(PlotData data) {
  data_ = std::move(data);
  update();
}

void PlotWidget::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  const QFontMetrics metrics = painter.fontMetrics();
  const int line = metrics.height();
  const QRect area(QPoint(8 + 5 * metrics.averageCharWidth() + line, 6 + line),
                   QPoint(width() - 12, height() - 8 - 2 * line));
  painter.setPen(Qt::black);
  painter.drawText(QRect(0, 2, width(), line), Qt::AlignHCenter, data_.title);
  if (area.width() < 20 || area.height() < 20) return;

  const auto y_value = [&](double y) { return data_.log_y ? std::log10(y) : y; };
  Range xs, ys;
  for (const PlotSeries& s : data_.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      xs.add(s.x[i]);
      if (!data_.log_y || s.y[i] > 0) ys.add(y_value(s.y[i]));
    }
  }
  if (data_.histogram) {
    xs.low -= 0.5 * data_.bin_width;
    xs.high += 0.5 * data_.bin_width;
    ys.add(0.0);
  }
  xs.widenIfFlat();
  ys.widenIfFlat();
  if (!data_.log_y) ys.high += 0.05 * (ys.high - ys.low);
  const auto px = [&](double x) {
    return area.left() + (x - xs.low) / (xs.high - xs.low) * area.width();
  };
  const auto py = [&](double y) {
    return area.bottom() - (y - ys.low) / (ys.high - ys.low) * area.height();
  };

  painter.setPen(QColor(200, 200, 200));
  for (const double t : ticks(ys.low, ys.high, 4))
    painter.drawLine(QPointF(area.left(), py(t)), QPointF(area.right(), py(t)));
  painter.setPen(Qt::black);
  painter.drawRect(area);
  for (const double t : ticks(xs.low, xs.high, 5, data_.integer_x)) {
    painter.drawLine(QPointF(px(t), area.bottom()), QPointF(px(t), area.bottom() + 3));
    painter.drawText(QRectF(px(t) - 40, area.bottom() + 3, 80, line), Qt::AlignHCenter,
                     QString::number(t, 'g', 3));
  }
  for (const double t : ticks(ys.low, ys.high, 4)) {
    const QString label =
        data_.log_y ? QString("1e%1").arg(t, 0, 'g', 3) : QString::number(t, 'g', 3);
    painter.drawText(QRectF(0, py(t) - line / 2.0, area.left() - 4, line),
                     Qt::AlignRight | Qt::AlignVCenter, label);
  }
  painter.drawText(QRect(area.left(), height() - line - 2, area.width(), line), Qt::AlignHCenter,
                   data_.x_label);
  painter.save();
  painter.translate(2, area.center().y());
  painter.rotate(-90);
  painter.drawText(QRect(-area.height() / 2, 0, area.height(), line), Qt::AlignHCenter,
                   data_.y_label);
  painter.restore();

  const int count = static_cast<int>(data_.series.size());
  painter.setClipRect(area);
  for (int k = 0; k < count; ++k) {
    const PlotSeries& s = data_.series[static_cast<std::size_t>(k)];
    if (data_.histogram) {
      const double bar = data_.bin_width / std::max(1, count);
      painter.setPen(Qt::NoPen);
      painter.setBrush(s.color);
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        const double left = s.x[i] - 0.5 * data_.bin_width + k * bar;
        painter.drawRect(QRectF(QPointF(px(left), py(s.y[i])), QPointF(px(left + bar), py(0))));
      }
      continue;
    }
    QPolygonF points;
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (!data_.log_y || s.y[i] > 0) points << QPointF(px(s.x[i]), py(y_value(s.y[i])));
    painter.setPen(QPen(s.color, 2));
    painter.setBrush(s.color);
    painter.drawPolyline(points);
    for (const QPointF& p : points) painter.drawEllipse(p, 2.5, 2.5);
  }
  painter.setClipping(false);
  int legend_width = 0;
  for (const PlotSeries& s : data_.series)
    legend_width = std::max(legend_width, metrics.horizontalAdvance(s.name));
  const int legend_left = area.right() - legend_width - 20;
  for (int k = 0; k < count; ++k) {
    const PlotSeries& s = data_.series[static_cast<std::size_t>(k)];
    const int y = area.top() + 4 + k * line;
    painter.fillRect(QRect(legend_left, y + line / 4, 10, line / 2), s.color);
    painter.setPen(Qt::black);
    painter.drawText(QRect(legend_left + 14, y, legend_width + 4, line), Qt::AlignLeft, s.name);
  }
}

}  // namespace pf
