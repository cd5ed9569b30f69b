// The un-attached fit (paper §3.5–3.7, Fig. 11–12) on a sphere template turned into a kidney-like
// shape: the marker errors the issue asks for, invariance under a rigid motion of the targets,
// no rigid drift or spin across iterations, and clear errors for unusable markers.
#include "kidney_case.h"

#include "core/fit/plastic_fit.h"
#include "core/fit/rigid_gauge.h"
#include "core/geometry/material_point.h"
#include "core/geometry/rigid_motion.h"
#include "core/geometry/surface_closest_point.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace pf {
namespace {

void print_fit(const char* name, const FitResult& r) {
  std::printf("%s: %zu iterations, stop: %s\n", name, r.log.size(), r.stop_reason.c_str());
  for (const FitIteration& i : r.log)
    std::printf(
        "    %-24s %2d objective %.6g eta %.3f evals %d clamped %d ICP mean "
        "%.3f max %.3f LM max %.3f\n",
        i.stage.c_str(), i.iteration, i.objective, i.eta, i.line_search_evaluations, i.clamped_tets,
        i.errors.mean(i.errors.icp), i.errors.max(i.errors.icp), i.errors.max(i.errors.landmarks));
  const MarkerErrors& b = r.before;
  const MarkerErrors& e = r.after;
  std::printf("  before (similarity alignment): ICP %.3f/%.3f mm, landmarks %.3f/%.3f mm\n",
              b.mean(b.icp), b.max(b.icp), b.mean(b.landmarks), b.max(b.landmarks));
  std::printf("  after: ICP mean %.4f max %.4f mm, landmarks mean %.4f max %.4f mm\n",
              e.mean(e.icp), e.max(e.icp), e.mean(e.landmarks), e.max(e.landmarks));
  for (const auto& [phase, seconds] : r.phase_seconds)
    std::printf("  %-24s %.2f s\n", phase.c_str(), seconds);
}

// Each test gets the same case; building it (TetGen) is quick.
const test::KidneyCase& kidney() {
  static const test::KidneyCase c = test::kidney_case(3, 0.0, 300);
  return c;
}

struct LoggedFit {
  FitResult result;
  std::vector<Eigen::VectorXd> shapes;  // from the progress callback, one per iteration
  std::vector<std::string> stages;
};

const LoggedFit& logged_kidney_fit() {
  static const LoggedFit fit = [] {
    LoggedFit f;
    f.result = fit_template(kidney().input, FitSettings{}, [&f](const FitProgress& p) {
      f.shapes.push_back(p.x);
      f.stages.push_back(p.iteration.stage);
    });
    return f;
  }();
  return fit;
}

const FitResult& kidney_fit() { return logged_kidney_fit().result; }

void expect_no_drift_or_spin();

TEST(UnattachedFit, TurnsASphereIntoAKidneyWithoutDriftOrSpin) {
  const FitResult& r = kidney_fit();
  std::printf("template: %ld tets\n", static_cast<long>(kidney().template_mesh.tets.rows()));
  print_fit("kidney", r);
  EXPECT_FALSE(r.diverged);
  EXPECT_FALSE(r.cancelled);
  // The paper's hip bone: 0.25 / 1.30 mm.
  EXPECT_LE(r.after.mean(r.after.icp), 0.25);
  EXPECT_LE(r.after.max(r.after.icp), 1.3);
  // The similarity alignment alone is far off: the shape change is what the fit found.
  EXPECT_GT(r.before.max(r.before.icp), 5.0);
  EXPECT_GT(r.alignment.scale, 1.2);
  // The whole surface, not just the markers: the result's surface near the truth's.
  SurfaceClosestPoints truth(kidney().truth);
  truth.update(as_position_vector(kidney().truth.vertices));
  const std::vector<int> surface = test::boundary_vertices(kidney().template_mesh);
  double mean = 0;
  for (const int v : surface)
    mean += truth.closest(r.x.segment<3>(3 * v)).distance / static_cast<double>(surface.size());
  std::printf("mean distance of the result's surface vertices to the truth's surface %.3f mm\n",
              mean);
  EXPECT_LT(mean, 0.25);
  expect_no_drift_or_spin();
}

// The line search judges the stage's own objective, ICP closest points re-found, so no accepted
// iterate may be worse than the one before it in its stage (issue 14: it oscillated), and the
// equilibria it solves start near their answer.
TEST(UnattachedFit, EveryAcceptedStepLowersItsStagesObjective) {
  const FitResult& r = kidney_fit();
  ASSERT_GE(r.log.size(), 2u);
  for (std::size_t i = 1; i < r.log.size(); ++i)
    if (r.log[i].stage == r.log[i - 1].stage) {
      EXPECT_LT(r.log[i].objective, r.log[i - 1].objective)
          << r.log[i].stage << " iteration " << r.log[i].iteration;
    }
  std::vector<int> factorizations = r.line_search_factorizations;
  ASSERT_FALSE(factorizations.empty());
  std::sort(factorizations.begin(), factorizations.end());
  EXPECT_LE(factorizations[factorizations.size() / 2], 5);
}

// Without the landmark stage the landmarks guide only the uniform stage and stay in the ICP
// stage at their low weight: no iteration meets them on their own.
TEST(UnattachedFit, WithoutTheLandmarkStageGoesFromTheUniformStageToTheICPMarkers) {
  FitSettings settings;
  settings.landmark_stage = false;
  settings.max_iterations_per_stage = 3;
  const FitResult r = fit_template(kidney().input, settings);
  ASSERT_FALSE(r.log.empty());
  std::vector<std::string> stages;
  for (const FitIteration& i : r.log)
    if (stages.empty() || stages.back() != i.stage) stages.push_back(i.stage);
  EXPECT_EQ(stages, (std::vector<std::string>{"uniform plastic strain", "ICP markers"}));
  EXPECT_LT(r.after.mean(r.after.icp), r.before.mean(r.before.icp));
}

FitInput rigidly_moved(const FitInput& input, const RigidMotion& m) {
  FitInput moved = input;
  for (MarkerPair& l : moved.landmarks) l.target = m.apply(l.target);
  for (Eigen::Vector3d& z : moved.icp_targets) z = m.apply(z);
  return moved;
}

RigidMotion a_rigid_motion() {
  RigidMotion m;
  m.rotation = Eigen::AngleAxisd(1.1, Eigen::Vector3d(-1, 3, 2).normalized()).toRotationMatrix();
  m.translation = Eigen::Vector3d(-250, 80, 35);
  return m;
}

double max_difference(const FitResult& moved, const FitResult& reference, const RigidMotion& m) {
  return (moved.x - m.apply(reference.x)).cwiseAbs().maxCoeff();
}

// The fit runs in the markers' own frame, on targets snapped to a grid there
// (core/fit/marker_frame.h): for a rigidly moved scan every step and every stopping decision of a
// whole default fit is the same computation, so its vertices move with the scan to round-off.
TEST(UnattachedFit, ARigidMotionOfTheTargetsMovesAWholeFitByThatMotion) {
  const RigidMotion m = a_rigid_motion();
  const FitResult& reference = kidney_fit();
  const FitResult r = fit_template(rigidly_moved(kidney().input, m), FitSettings{});
  const double size = bounding_box_diagonal(kidney().truth.vertices);
  EXPECT_EQ(r.log.size(), reference.log.size());
  EXPECT_EQ(r.stop_reason, reference.stop_reason);
  EXPECT_LT((r.alignment.rotation - m.rotation * reference.alignment.rotation).norm(), 1e-12);
  EXPECT_LT((r.alignment.translation - m.apply(reference.alignment.translation)).norm(),
            1e-12 * size);
  const double difference = max_difference(r, reference, m);
  std::printf(
      "whole fit (%zu iterations): the vertices move with the scan to %.2e mm (%.2e of "
      "the size)\n",
      r.log.size(), difference, difference / size);
  EXPECT_LT(difference, 1e-6 * size);
  EXPECT_LE(r.after.max(r.after.icp), 1.3);
}

// The rigid part of a shape change on the template's surface vertices (equal weights).
RigidMotion rigid_part(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                       const std::vector<int>& vertices) {
  std::vector<Eigen::Vector3d> from, to;
  for (const int v : vertices) {
    from.push_back(a.segment<3>(3 * v));
    to.push_back(b.segment<3>(3 * v));
  }
  return best_rigid_motion(from, to, std::vector<double>(from.size(), 1.0));
}

// The gauge fixes the centroid and the polar rotation of the marker points D (Eq. 19-20);
// between iterations only the closed-form (R, t) step moves them, and it settles as the markers
// are met: the logged shapes do not drift or spin. (Part of the kidney test, which has the
// logged fit at hand: each test runs in its own process under ctest.)
void expect_no_drift_or_spin() {
  const std::vector<Eigen::VectorXd>& shapes = logged_kidney_fit().shapes;
  const std::vector<std::string>& stages = logged_kidney_fit().stages;
  const FitResult& r = kidney_fit();
  ASSERT_GE(shapes.size(), 4u);
  // D as the fit makes it: the landmarks, and the ICP markers' closest points on the aligned
  // template.
  const Mesh& mesh = kidney().template_mesh;
  const Vertices aligned = r.alignment.apply(mesh.vertices);
  SurfaceClosestPoints closest(mesh);
  closest.update(as_position_vector(aligned));
  const MaterialPointEmbedder embedder(mesh);
  std::vector<MaterialPoint> d;
  for (const MarkerPair& l : kidney().input.landmarks)
    d.push_back(embedder.embed(l.template_point).point);
  for (const Eigen::Vector3d& z : kidney().input.icp_targets) d.push_back(closest.closest(z).point);
  const RigidGauge gauge(d, mesh.tets, as_position_vector(mesh.vertices));
  const double size = bounding_box_diagonal(kidney().truth.vertices);
  const std::vector<int> surface = test::boundary_vertices(mesh);
  for (std::size_t i = 1; i < shapes.size(); ++i) {
    const RigidFrame before = gauge.frame_of(shapes[i - 1]);
    const RigidFrame after = gauge.frame_of(shapes[i]);
    const double spin =
        Eigen::AngleAxisd(after.rotation * before.rotation.transpose()).angle() * 180 / M_PI;
    const double drift = (after.translation - before.translation).norm();
    const RigidMotion surface_change = rigid_part(shapes[i - 1], shapes[i], surface);
    std::printf(
        "%-22s %2zu: markers' frame spins %.2e deg, drifts %.2e mm (the surface's "
        "rigid part: %.2e deg, %.2e mm)\n",
        stages[i].c_str(), i, spin, drift, surface_change.angle() * 180 / M_PI,
        surface_change.translation.norm());
    if (i + 3 >= shapes.size()) {
      EXPECT_LT(spin, 0.02);
      EXPECT_LT(drift, 1e-4 * size);
    }
  }
}

std::string fit_error(const FitInput& input) {
  try {
    fit_template(input, FitSettings{});
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(UnattachedFit, RefusesMarkersThatCannotFixTheRotation) {
  FitInput few = kidney().input;
  few.landmarks.clear();
  few.icp_targets.resize(3);
  EXPECT_NE(fit_error(few).find("too few"), std::string::npos) << fit_error(few);

  // Every marker on one plane of the scan (e.g. all clicked on one slice).
  FitInput flat = kidney().input;
  flat.landmarks.clear();
  for (Eigen::Vector3d& z : flat.icp_targets) z.z() = 60.0;
  EXPECT_NE(fit_error(flat).find("lie on one plane"), std::string::npos) << fit_error(flat);
}

TEST(UnattachedFit, RefusesAMirroredScan) {
  FitInput mirrored = kidney().input;
  for (MarkerPair& l : mirrored.landmarks) l.target.x() = -l.target.x();
  for (Eigen::Vector3d& z : mirrored.icp_targets) z.x() = -z.x();
  const std::string error = fit_error(mirrored);
  EXPECT_NE(error.find("mirror"), std::string::npos) << error;
}

}  // namespace
}  // namespace pf
