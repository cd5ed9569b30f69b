#pragma once
// The fit's figures in one panel: the marker-error histogram (paper Fig. 16), the minimum
// dihedral angles of the tets before and after (Fig. 17) and the convergence curve (Fig. 9).
#include "app/gui/fitting/plot_widget.h"
#include "core/fit/plastic_fit.h"
#include "core/types/mesh.h"

#include <QWidget>

#include <vector>

namespace pf {

// Per-marker distances (mm) of the markers the errors hold, one series per kind.
PlotData marker_error_plot(const MarkerErrors& errors);

// Minimum dihedral angle per tet (degrees, 5-degree bins over 0-90) of the template and, when
// given, of the result (`result` empty: the template only).
PlotData dihedral_angle_plot(const Mesh& tet_mesh, const Vertices& result);

// The objective per iteration divided by its stage's first objective, one curve per stage,
// on a log scale (each stage minimises its own objective, so they are not comparable).
PlotData convergence_plot(const std::vector<FitIteration>& log);

class FitPlots : public QWidget {
  Q_OBJECT

 public:
  explicit FitPlots(QWidget* parent = nullptr);

  // Clears the plots for a new fit of `tet_mesh` (its dihedral angles before are shown).
  void startFit(const Mesh& tet_mesh);
  void addIteration(const FitIteration& iteration);
  void showResult(const Mesh& tet_mesh, const FitResult& result);

  PlotWidget* markerErrors() const { return marker_errors_; }
  PlotWidget* dihedralAngles() const { return dihedral_angles_; }
  PlotWidget* convergence() const { return convergence_; }

 private:
  PlotWidget* marker_errors_;
  PlotWidget* dihedral_angles_;
  PlotWidget* convergence_;
  std::vector<FitIteration> log_;
};

}  // namespace pf
