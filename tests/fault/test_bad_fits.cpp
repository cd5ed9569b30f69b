// Templates the FEM model cannot use and markers it cannot meet: a clear error for inverted or
// flat tets; for markers far outside the template or contradicting each other, a fit that
// reports how far it got and returns its best shape (never a worse or broken one).
#include "core/fit/plastic_fit.h"
#include "core/meshing/box_tet_mesh.h"

#include <gtest/gtest.h>

#include <string>

namespace pf {
namespace {

// A 40 x 10 x 10 mm bar held at its x = 0 end, with ICP markers on its far end moved by `shift`.
FitInput held_bar(const Eigen::Vector3d& shift) {
  FitInput input;
  input.tet_mesh = box_tet_mesh({4, 1, 1}, Eigen::Vector3d::Zero(), Eigen::Vector3d(40, 10, 10));
  const Vertices& v = input.tet_mesh.vertices;
  for (Eigen::Index i = 0; i < v.rows(); ++i) {
    const Eigen::Vector3d p = v.row(i);
    if (p.x() == 0.0) input.attachments.push_back({"held " + std::to_string(i), p, p});
    if (p.x() == 40.0) input.icp_targets.push_back(p + shift);
  }
  return input;
}

FitSettings quick_settings() {
  FitSettings settings;
  settings.max_iterations_per_stage = 4;
  return settings;
}

void expect_refused(FitInput input, const std::string& fragment,
                    const FitSettings& settings = quick_settings()) {
  try {
    fit_template(input, settings);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(BadTemplate, AnInvertedTetIsRefusedByIndex) {
  FitInput input = held_bar(Eigen::Vector3d(0, 2, 0));
  std::swap(input.tet_mesh.tets(7, 0), input.tet_mesh.tets(7, 1));
  expect_refused(
      input, "1 of 24 tetrahedra have zero or negative volume (inverted or degenerate): tets 7");
}

TEST(BadTemplate, AZeroVolumeTetIsRefusedByIndex) {
  FitInput input = held_bar(Eigen::Vector3d(0, 2, 0));
  // Tet 5 flattened: its fourth corner moved onto the plane of the other three.
  Mesh& mesh = input.tet_mesh;
  const Eigen::RowVector3d a = mesh.vertices.row(mesh.tets(5, 0));
  const Eigen::RowVector3d b = mesh.vertices.row(mesh.tets(5, 1));
  const Eigen::RowVector3d c = mesh.vertices.row(mesh.tets(5, 2));
  mesh.vertices.conservativeResize(mesh.vertices.rows() + 1, 3);
  mesh.vertices.row(mesh.vertices.rows() - 1) = (a + b + c) / 3.0;
  mesh.tets(5, 3) = static_cast<int>(mesh.vertices.rows() - 1);
  expect_refused(input, "tets 5");
}

void expect_best_shape_kept(const FitInput& input, const FitResult& result) {
  ASSERT_EQ(result.x.size(), 3 * input.tet_mesh.vertices.rows());
  EXPECT_TRUE(result.x.allFinite());
  EXPECT_FALSE(result.stop_reason.empty());
  ASSERT_EQ(result.after.icp.size(), input.icp_targets.size());
  for (const double e : result.after.icp) EXPECT_TRUE(std::isfinite(e));
  // Never worse than the template it started from.
  const double before = result.before.max(result.before.icp);
  EXPECT_LE(result.after.max(result.after.icp), before + 1e-6 * before);
}

TEST(BadSettings, IterationCountsBelowOneAreRefused) {
  FitSettings no_iterations = quick_settings();
  no_iterations.max_iterations_per_stage = 0;
  expect_refused(held_bar(Eigen::Vector3d(0, 2, 0)), "max_iterations_per_stage must be >= 1",
                 no_iterations);
  FitSettings no_stall_window = quick_settings();
  no_stall_window.stall_iterations = 0;
  expect_refused(held_bar(Eigen::Vector3d(0, 2, 0)), "stall_iterations must be >= 1",
                 no_stall_window);
}

TEST(UnreachableMarkers, FarOutsideTheTemplateTheFitReportsAndKeepsTheBestShape) {
  // A metre away from a 4 cm bar held at one end: out of reach of any sensible deformation.
  const FitInput input = held_bar(Eigen::Vector3d(0, 1000, 0));
  const FitResult result = fit_template(input, quick_settings());
  expect_best_shape_kept(input, result);
  EXPECT_GT(result.after.max(result.after.icp), 100.0);  // reported, not hidden
}

TEST(UnreachableMarkers, ContradictoryLandmarksGiveTheBestCompromise) {
  FitInput input = held_bar(Eigen::Vector3d(0, 0, 0));
  const Eigen::Vector3d tip(40, 5, 5);
  input.landmarks.push_back({"tip up", tip, tip + Eigen::Vector3d(0, 0, 20)});
  input.landmarks.push_back({"tip down", tip, tip - Eigen::Vector3d(0, 0, 20)});
  const FitResult result = fit_template(input, quick_settings());
  expect_best_shape_kept(input, result);
  ASSERT_EQ(result.after.landmarks.size(), 2u);
  // Both cannot be met: each stays about 20 mm off, and neither is given up for the other.
  for (const double e : result.after.landmarks) {
    EXPECT_GT(e, 15.0);
    EXPECT_LT(e, 25.0);
  }
}

}  // namespace
}  // namespace pf
