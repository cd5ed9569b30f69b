// The numbers behind the app's fit figures, without a display: the fields painted on the result
// (distance to the template in mm, per-tet values on the surface), the histograms and the
// convergence curve.
#include "app/gui/fitting/fit_color_fields.h"
#include "app/gui/fitting/fit_plots.h"
#include "app/gui/fitting/plot_widget.h"
#include "core/meshing/box_tet_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace pf {
namespace {

Mesh box() {
  return box_tet_mesh(Eigen::Vector3i(4, 2, 2), Eigen::Vector3d::Zero(),
                      Eigen::Vector3d(20, 10, 10));
}

TEST(FitColorFields, DistanceToTheTemplateIsHowFarEachSurfaceVertexLeftIt) {
  const Mesh tets = box();
  const Eigen::VectorXd at_rest = distance_to_template_surface(tets, tets.vertices);
  // Stretched 1.25x along x from x = 0: the end face at x = 20 moves 5 mm out, x = 0 stays.
  Vertices stretched = tets.vertices;
  stretched.col(0) *= 1.25;
  const Eigen::VectorXd distance = distance_to_template_surface(tets, stretched);
  int surface_vertices = 0;
  for (Eigen::Index v = 0; v < tets.vertices.rows(); ++v) {
    const Eigen::Vector3d p = tets.vertices.row(v);
    const bool on_surface =
        p.x() == 0 || p.x() == 20 || p.y() == 0 || p.y() == 10 || p.z() == 0 || p.z() == 10;
    if (!on_surface) {
      EXPECT_TRUE(std::isnan(distance[v])) << "interior vertex " << v;
      continue;
    }
    ++surface_vertices;
    EXPECT_NEAR(at_rest[v], 0.0, 1e-12) << v;
    if (p.x() == 20) {
      EXPECT_NEAR(distance[v], 5.0, 1e-12) << v;
    } else if (p.x() == 0) {
      EXPECT_NEAR(distance[v], 0.0, 1e-12) << v;
    }
  }
  EXPECT_GT(surface_vertices, 0);
  EXPECT_LT(surface_vertices, tets.vertices.rows());
}

TEST(FitColorFields, EachSurfaceTriangleShowsItsTetsValue) {
  const Mesh tets = box();
  Eigen::VectorXd per_tet(tets.tets.rows());
  std::iota(per_tet.data(), per_tet.data() + per_tet.size(), 0.0);
  const Eigen::VectorXd per_triangle = per_boundary_triangle(tets, per_tet);
  ASSERT_EQ(per_triangle.size(), tets.triangles.rows());
  for (Eigen::Index t = 0; t < tets.triangles.rows(); ++t) {
    const int tet = static_cast<int>(per_triangle[t]);
    int shared = 0;
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 4; ++k) shared += tets.tets(tet, k) == tets.triangles(t, c);
    EXPECT_EQ(shared, 3) << "triangle " << t << " is not a face of tet " << tet;
  }
  EXPECT_THROW(per_boundary_triangle(tets, Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

TEST(FitPlots, HistogramsCountEveryValueOnceWithOutliersInTheEndBins) {
  const PlotSeries s =
      histogram_series("e", Qt::red, {0.1, 0.2, 0.95, 1.5, -1.0, 0.5}, 0.0, 1.0, 4);
  ASSERT_EQ(s.y.size(), 4u);
  EXPECT_EQ(s.y, (std::vector<double>{3, 0, 1, 2}));
  EXPECT_DOUBLE_EQ(s.x[0], 0.125);
  EXPECT_DOUBLE_EQ(s.x[3], 0.875);
}

TEST(FitPlots, DihedralAnglesBeforeAndAfterCountEveryTet) {
  const Mesh tets = box();
  const PlotData data = dihedral_angle_plot(tets, tets.vertices);
  ASSERT_EQ(data.series.size(), 2u);
  for (const PlotSeries& s : data.series)
    EXPECT_EQ(std::accumulate(s.y.begin(), s.y.end(), 0.0), tets.tets.rows());
  EXPECT_EQ(dihedral_angle_plot(tets, {}).series.size(), 1u);
}

TEST(FitPlots, ConvergenceIsRelativeToEachStagesFirstObjective) {
  std::vector<FitIteration> log(4);
  log[0].stage = log[1].stage = "attachments";
  log[2].stage = log[3].stage = "attachments + ICP markers";
  log[0].objective = 10, log[1].objective = 1, log[2].objective = 400, log[3].objective = 4;
  const PlotData data = convergence_plot(log);
  ASSERT_EQ(data.series.size(), 2u);
  EXPECT_EQ(data.series[0].y, (std::vector<double>{1.0, 0.1}));
  EXPECT_EQ(data.series[1].y, (std::vector<double>{1.0, 0.01}));
  EXPECT_EQ(data.series[1].x, (std::vector<double>{3, 4}));
  EXPECT_TRUE(data.log_y);
}

TEST(FitPlots, MarkerErrorsHaveOneSeriesPerKindWithMarkers) {
  MarkerErrors errors;
  errors.icp = {0.1, 0.4, 0.2};
  errors.attachments = {0.05};
  const PlotData data = marker_error_plot(errors);
  ASSERT_EQ(data.series.size(), 2u);
  EXPECT_EQ(data.series[0].name, "ICP markers");
  EXPECT_EQ(std::accumulate(data.series[0].y.begin(), data.series[0].y.end(), 0.0), 3.0);
  EXPECT_EQ(data.series[1].name, "attachments");
}

}  // namespace
}  // namespace pf
