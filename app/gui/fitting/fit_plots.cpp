#include "app/gui/fitting/fit_plots.h"

#include "core/geometry/tet_quality.h"

#include <QHBoxLayout>

#include <algorithm>
#include <map>

namespace pf {
namespace {

const QColor kBefore(120, 120, 120);
const QColor kAfter(0, 160, 70);
const QColor kStageColors[] = {QColor(70, 110, 220), QColor(230, 140, 0), QColor(150, 60, 200),
                               QColor(0, 160, 70), QColor(200, 40, 40)};

std::vector<double> to_std(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

}  // namespace

PlotData marker_error_plot(const MarkerErrors& errors) {
  PlotData data;
  data.title = "Marker errors";
  data.x_label = "distance to the result (mm)";
  data.y_label = "markers";
  data.histogram = true;
  const std::vector<std::pair<QString, const std::vector<double>*>> kinds = {
      {"ICP markers", &errors.icp},
      {"landmarks", &errors.landmarks},
      {"attachments", &errors.attachments}};
  double high = 0.0;
  for (const auto& kind : kinds)
    for (const double e : *kind.second) high = std::max(high, e);
  if (!(high > 0)) high = 1e-3;
  const int bins = 12;
  data.bin_width = high / bins;
  int k = 0;
  for (const auto& [name, values] : kinds) {
    if (!values->empty())
      data.series.push_back(histogram_series(name, kStageColors[k], *values, 0.0, high, bins));
    ++k;
  }
  return data;
}

PlotData dihedral_angle_plot(const Mesh& tet_mesh, const Vertices& result) {
  PlotData data;
  data.title = "Minimum dihedral angle per tet";
  data.x_label = "degrees";
  data.y_label = "tets";
  data.histogram = true;
  data.bin_width = 5.0;
  data.series.push_back(histogram_series(
      "template", kBefore, to_std(min_dihedral_angles_degrees(tet_mesh.vertices, tet_mesh.tets)),
      0.0, 90.0, 18));
  if (result.rows() == tet_mesh.vertices.rows()) {
    data.series.push_back(histogram_series(
        "result", kAfter, to_std(min_dihedral_angles_degrees(result, tet_mesh.tets)), 0.0, 90.0,
        18));
  }
  return data;
}

PlotData convergence_plot(const std::vector<FitIteration>& log) {
  PlotData data;
  data.title = "Convergence";
  data.x_label = "iteration";
  data.y_label = "objective / stage start";
  data.log_y = true;
  data.integer_x = true;
  std::map<std::string, std::size_t> stage_series;
  double stage_start = 1.0;
  for (std::size_t i = 0; i < log.size(); ++i) {
    const FitIteration& it = log[i];
    auto [entry, added] = stage_series.emplace(it.stage, data.series.size());
    if (added) {
      const std::size_t k = data.series.size() % (sizeof(kStageColors) / sizeof(kStageColors[0]));
      data.series.push_back({QString::fromStdString(it.stage), kStageColors[k], {}, {}});
      stage_start = it.objective > 0 ? it.objective : 1.0;
    }
    PlotSeries& series = data.series[entry->second];
    series.x.push_back(static_cast<double>(i + 1));
    series.y.push_back(it.objective / stage_start);
  }
  return data;
}

FitPlots::FitPlots(QWidget* parent)
    : QWidget(parent),
      marker_errors_(new PlotWidget(this)),
      dihedral_angles_(new PlotWidget(this)),
      convergence_(new PlotWidget(this)) {
  setObjectName("fit_plots");
  marker_errors_->setObjectName("marker_error_plot");
  dihedral_angles_->setObjectName("dihedral_angle_plot");
  convergence_->setObjectName("convergence_plot");
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(convergence_);
  layout->addWidget(marker_errors_);
  layout->addWidget(dihedral_angles_);
}

void FitPlots::startFit(const Mesh& tet_mesh) {
  log_.clear();
  convergence_->setData(convergence_plot(log_));
  marker_errors_->setData(marker_error_plot({}));
  dihedral_angles_->setData(dihedral_angle_plot(tet_mesh, {}));
}

void FitPlots::addIteration(const FitIteration& iteration) {
  log_.push_back(iteration);
  convergence_->setData(convergence_plot(log_));
  marker_errors_->setData(marker_error_plot(iteration.errors));
}

void FitPlots::showResult(const Mesh& tet_mesh, const FitResult& result) {
  log_ = result.log;
  convergence_->setData(convergence_plot(log_));
  marker_errors_->setData(marker_error_plot(result.after));
  const Vertices shape = Eigen::Map<const Vertices>(result.x.data(), tet_mesh.vertices.rows(), 3);
  dihedral_angles_->setData(dihedral_angle_plot(tet_mesh, shape));
}

}  // namespace pf
