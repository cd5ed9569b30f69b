#pragma once
// A small QPainter plot for the fit's figures: histograms with shared bins (one bar per series
// in each bin, paper Fig. 16-17) and curves over iterations, optionally on a log scale (Fig. 9).
#include <QColor>
#include <QString>
#include <QWidget>

#include <vector>

namespace pf {

struct PlotSeries {
  QString name;
  QColor color;
  std::vector<double> x, y;  // histograms: x = bin centres, y = counts
};

struct PlotData {
  QString title, x_label, y_label;
  bool histogram = false;  // bars of width bin_width around each x
  double bin_width = 1.0;
  bool log_y = false;
  bool integer_x = false;  // x ticks on whole numbers only (iterations)
  std::vector<PlotSeries> series;
};

// Equal bins over [low, high] (values outside go to the end bins): the counts as a series.
PlotSeries histogram_series(const QString& name, const QColor& color,
                            const std::vector<double>& values, double low, double high, int bins);

class PlotWidget : public QWidget {
  Q_OBJECT

 public:
  explicit PlotWidget(QWidget* parent = nullptr);

  void setData(PlotData data);
  const PlotData& data() const { return data_; }
  QSize sizeHint() const override { return {360, 220}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  PlotData data_;
};

}  // namespace pf
