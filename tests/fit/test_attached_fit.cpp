// The attached fit on synthetic cases with a known truth: paper Fig. 4 (bent, stretched beam),
// Fig. 21 (a forward-simulated anisotropic plastic strain), Fig. 2/14 (one landmark pulled
// outward), the size-scaled defaults, and cancel/resume.
#include "fit_test_cases.h"
#include "tests/support/test_surfaces.h"

#include "core/fem/equilibrium_solver.h"
#include "core/fem/plastic_strain.h"
#include "core/fit/fit_defaults.h"
#include "core/fit/plastic_fit.h"
#include "core/geometry/material_point.h"
#include "core/meshing/box_tet_mesh.h"
#include "core/meshing/tet_mesher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace pf {
namespace {

using test::boundary_vertices;
using test::points_of;

void print_fit(const char* name, const FitResult& r) {
  std::printf("%s: %zu iterations, stop: %s, clamps %d\n", name, r.log.size(),
              r.stop_reason.c_str(), r.clamp_events);
  for (const FitIteration& i : r.log)
    std::printf(
        "    %-28s %2d objective %.6g eta %.3f evals %d clamped %d ICP max "
        "%.3f LM max %.3f att max %.3f (%.2f s)\n",
        i.stage.c_str(), i.iteration, i.objective, i.eta, i.line_search_evaluations, i.clamped_tets,
        i.errors.max(i.errors.icp), i.errors.max(i.errors.landmarks),
        i.errors.max(i.errors.attachments), i.seconds);
  for (const auto& [stage, seconds] : r.stage_seconds)
    std::printf("  stage %-28s %.2f s\n", stage.c_str(), seconds);
  const MarkerErrors& e = r.after;
  std::printf(
      "  errors (mm) mean/max: ICP %.4f/%.4f, landmarks %.4f/%.4f, attachments "
      "%.4f/%.4f\n",
      e.mean(e.icp), e.max(e.icp), e.mean(e.landmarks), e.max(e.landmarks), e.mean(e.attachments),
      e.max(e.attachments));
}

double max_vertex_error(const Eigen::VectorXd& x, const Mesh& truth) {
  double worst = 0;
  for (Eigen::Index v = 0; v < truth.vertices.rows(); ++v)
    worst = std::max(worst, (x.segment<3>(3 * v) - truth.vertices.row(v).transpose()).norm());
  return worst;
}

// Paper Fig. 4.
TEST(AttachedFit, RecoversABentBeamStretchedTwiceInTheMiddle) {
  const test::BeamCase beam = test::bent_stretched_beam({20, 4, 4}, 150);
  const FitResult r = fit_template(beam.input, FitSettings{});
  print_fit("beam", r);
  EXPECT_FALSE(r.diverged);
  EXPECT_LE(r.after.mean(r.after.icp), 0.1);
  EXPECT_LE(r.after.max(r.after.icp), 0.5);
  const Mesh target_surface = test::mapped_mesh(
      box_tet_mesh({50, 10, 10}, Eigen::Vector3d(0, -10, -10), Eigen::Vector3d(100, 10, 10)),
      beam.truth);
  const test::Distances d =
      test::distances_to_surface(points_of(r.x, boundary_vertices(beam.mesh)), target_surface);
  const Mesh truth = test::mapped_mesh(beam.mesh, beam.truth);
  std::printf(
      "  result surface to target surface: mean %.3f mm, max %.3f mm; max vertex error "
      "%.3f mm (template: %.3f mm)\n",
      d.mean, d.max, max_vertex_error(r.x, truth),
      max_vertex_error(
          Eigen::Map<const Eigen::VectorXd>(beam.mesh.vertices.data(), beam.mesh.vertices.size()),
          truth));
  EXPECT_LE(d.mean, 0.5);
}

// Paper Fig. 21: a known smooth anisotropic Fp, forward-simulated on a spindle-shaped blob
// held by springs at both ends, is recovered from ~300 sparse surface points and a few
// landmarks. As in a real case, the attachment targets are where the organ's attachment
// points are in the "scan" (the truth), not where the springs of the forward simulation
// pulled them from.
TEST(AttachedFit, RecoversAForwardSimulatedAnisotropicPlasticStrain) {
  const double length = 60.0;
  Mesh surface = test::icosphere(3, 1.0);
  surface.vertices.col(0) *= 0.5 * length;
  surface.vertices.rightCols(2) *= 10.0;
  TetMeshOptions options;
  options.max_volume = 40.0;
  const Mesh mesh = tetrahedralize_surface(surface.vertices, surface.triangles, options);
  std::printf("Fig. 21 blob: %ld tets\n", static_cast<long>(mesh.tets.rows()));
  const int m = static_cast<int>(mesh.tets.rows());
  Eigen::VectorXd s_true(6 * m);
  // Fp = I where the ends are attached (the template fits its bones), rising smoothly (C1) to
  // an anisotropic stretch and shear in the middle.
  const double attached_from = 0.4 * length;
  const auto middle_weight = [&](double x) {
    return std::abs(x) >= attached_from ? 0.0
                                        : std::pow(std::cos(0.5 * M_PI * x / attached_from), 2);
  };
  for (int t = 0; t < m; ++t) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int a = 0; a < 4; ++a) c += 0.25 * mesh.vertices.row(mesh.tets(t, a)).transpose();
    const double bump = middle_weight(c.x());
    Vector6d st;
    st << 1.0 + 0.2 * bump, 0.05 * bump, 0.0, 1.0 + 0.25 * bump * (1.0 + 0.04 * c.z()),
        0.05 * bump * std::sin(2 * M_PI * c.x() / length), 1.0 - bump * (0.1 - 0.01 * c.y());
    s_true.segment<6>(6 * t) = st;
  }
  const double size = bounding_box_diagonal(mesh.vertices);
  const FitSettings settings;
  const double c_att = resolve_fit_weights(settings, size, m).attachment_stiffness;
  const ElasticModel model(mesh.vertices, mesh.tets,
                           StableNeoHookean::from_youngs_modulus(1.0, settings.poisson_ratio));
  const MaterialPointEmbedder embedder(mesh);
  // The attachments are the surface of the two end caps (as tendons on bone).
  std::vector<AttachmentSpring> springs;
  for (const int v : boundary_vertices(mesh)) {
    const Eigen::Vector3d p = mesh.vertices.row(v);
    if (std::abs(p.x()) >= attached_from) springs.push_back({embedder.embed(p).point, p, c_att});
  }
  EquilibriumSolver solver(model, springs);
  const EquilibriumResult truth_eq = solver.solve(s_true, model.rest_positions());
  ASSERT_TRUE(truth_eq.converged) << truth_eq.reason;
  Mesh truth = mesh;
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v)
    truth.vertices.row(v) = truth_eq.x.segment<3>(3 * v).transpose();
  const auto truth_position = [&](const Eigen::Vector3d& template_point) {
    return material_point_position(embedder.embed(template_point).point, mesh.tets, truth_eq.x);
  };
  FitInput input;
  input.tet_mesh = mesh;
  double pulled = 0;
  for (const AttachmentSpring& a : springs) {
    input.attachments.push_back({"", a.target, truth_position(a.target)});
    pulled = std::max(pulled, (input.attachments.back().target - a.target).norm());
  }
  input.icp_targets = test::surface_samples(truth, 300, 11);
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(-0.25 * length, 9.5, 0), Eigen::Vector3d(0, -9.5, 0),
        Eigen::Vector3d(0.25 * length, 0, 9.5), Eigen::Vector3d(0, 0, -9.5),
        Eigen::Vector3d(0, 6, 6), Eigen::Vector3d(-0.25 * length, -6, -6)})
    input.landmarks.push_back({"", p, truth_position(p)});
  const FitResult r = fit_template(input, settings);
  print_fit("Fig. 21", r);
  EXPECT_FALSE(r.diverged);

  // Sparse surface points fix the surface, not where each vertex slides along it (only the
  // few landmarks and the smoothness of Fp do): the shape is judged by the two-sided distance
  // between the surfaces; the vertex error, sliding included, must still be well below the
  // template's, and so must the error of Fp.
  Mesh result = mesh;
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v)
    result.vertices.row(v) = r.x.segment<3>(3 * v).transpose();
  const std::vector<int> boundary = boundary_vertices(mesh);
  const double to_truth = test::distances_to_surface(points_of(r.x, boundary), truth).max;
  const double to_result = test::distances_to_surface(points_of(truth_eq.x, boundary), result).max;
  const double vertex_error = max_vertex_error(r.x, truth);
  const double template_vertex_error = max_vertex_error(model.rest_positions(), truth);
  double fp_error = 0, template_fp_error = 0;
  for (int t = 0; t < m; ++t) {
    const Eigen::Matrix3d fp_true = plastic_strain_matrix(s_true.segment<6>(6 * t));
    fp_error += (plastic_strain_matrix(r.s.segment<6>(6 * t)) - fp_true).norm() / fp_true.norm();
    template_fp_error += (Eigen::Matrix3d::Identity() - fp_true).norm() / fp_true.norm();
  }
  fp_error /= m;
  template_fp_error /= m;
  std::printf(
      "  attachment points pulled up to %.3f mm by the forward simulation; surface distance "
      "result->truth %.3f mm, truth->result %.3f mm (%.2f %% of the size %.1f mm); max vertex "
      "error %.3f mm = %.2f %% (template: %.3f mm); mean relative Fp error %.3f (template: "
      "%.3f)\n",
      pulled, to_truth, to_result, 100 * std::max(to_truth, to_result) / size, size, vertex_error,
      100 * vertex_error / size, template_vertex_error, fp_error, template_fp_error);
  EXPECT_LE(std::max(to_truth, to_result), 0.01 * size);
  EXPECT_LE(vertex_error, 0.6 * template_vertex_error);
  EXPECT_LE(fp_error, 0.85 * template_fp_error);
}

// Paper Fig. 2/14: one landmark pulled outward on an attached blob. A plain FEM solve (Fp = I,
// a stiff spring at the landmark) makes a spike; the plastic fit spreads the change smoothly.
TEST(AttachedFit, OneLandmarkPulledOutwardMakesNoSpike) {
  const double radius = 20.0;
  const Mesh sphere = test::icosphere(2, radius);
  TetMeshOptions options;
  options.max_volume = 20.0;
  const Mesh mesh = tetrahedralize_surface(sphere.vertices, sphere.triangles, options);
  const double size = bounding_box_diagonal(mesh.vertices);
  const FitSettings settings;
  const double c_att =
      resolve_fit_weights(settings, size, static_cast<int>(mesh.tets.rows())).attachment_stiffness;
  const MaterialPointEmbedder embedder(mesh);
  FitInput input;
  input.tet_mesh = mesh;
  std::vector<AttachmentSpring> springs;
  Eigen::Index top = 0;
  for (Eigen::Index v = 0; v < sphere.vertices.rows(); ++v) {
    const Eigen::Vector3d p = mesh.vertices.row(v);
    if (p.z() > mesh.vertices(top, 2)) top = v;
    if (p.z() > -0.5 * radius) continue;
    input.attachments.push_back({"", p, p});
    springs.push_back({embedder.embed(p).point, p, c_att});
  }
  const Eigen::Vector3d p = mesh.vertices.row(top);
  const Eigen::Vector3d pulled = p + 0.25 * radius * p.normalized();
  input.landmarks.push_back({"top", p, pulled});
  springs.push_back({embedder.embed(p).point, pulled, 1e3 * c_att});

  const ElasticModel model(mesh.vertices, mesh.tets,
                           StableNeoHookean::from_youngs_modulus(1.0, settings.poisson_ratio));
  EquilibriumSolver fem(model, springs);
  const EquilibriumResult plain =
      fem.solve(identity_plastic_strains(model.tet_count()), model.rest_positions());
  ASSERT_TRUE(plain.converged) << plain.reason;
  const FitResult ours = fit_template(input, settings);
  print_fit("blob", ours);
  const double fem_landmark = (plain.x.segment<3>(3 * top) - pulled).norm();
  const double bend_rest =
      test::max_dihedral_bend_degrees(sphere.triangles, model.rest_positions());
  const double bend_fem = test::max_dihedral_bend_degrees(sphere.triangles, plain.x);
  const double bend_ours = test::max_dihedral_bend_degrees(sphere.triangles, ours.x);
  std::printf(
      "  %ld tets; landmark error: FEM %.3f mm, ours %.3f mm; max bend between adjacent "
      "faces: template %.1f deg, FEM %.1f deg, ours %.1f deg\n",
      static_cast<long>(mesh.tets.rows()), fem_landmark, ours.after.landmarks[0], bend_rest,
      bend_fem, bend_ours);
  EXPECT_LE(ours.after.landmarks[0], 0.05 * 0.25 * radius);
  EXPECT_LE(fem_landmark, 0.05 * 0.25 * radius);
  EXPECT_LT(bend_ours, 0.5 * bend_fem);
}

// The same case 2 cm and 30 cm long reaches the same relative accuracy with default settings.
TEST(AttachedFit, DefaultsWorkFromTwoToThirtyCentimetres) {
  std::vector<double> relative_mean, relative_max;
  for (const double scale : {0.2, 3.0}) {
    const test::BeamCase beam = test::bent_stretched_beam({12, 3, 3}, 80, scale);
    const FitResult r = fit_template(beam.input, FitSettings{});
    print_fit(scale < 1 ? "beam 2 cm" : "beam 30 cm", r);
    const double size = bounding_box_diagonal(beam.mesh.vertices);
    relative_mean.push_back(r.after.mean(r.after.icp) / size);
    relative_max.push_back(r.after.max(r.after.icp) / size);
    EXPECT_FALSE(r.diverged);
    EXPECT_LE(relative_max.back(), 1e-3) << "scale " << scale;
  }
  std::printf("  relative ICP error mean/max: 2 cm %.2e/%.2e, 30 cm %.2e/%.2e\n", relative_mean[0],
              relative_max[0], relative_mean[1], relative_max[1]);
  EXPECT_NEAR(relative_mean[0], relative_mean[1],
              0.1 * std::max(relative_mean[0], relative_mean[1]) + 1e-6);
}

// A cancel flag set from the progress callback stops the fit at the next safe point with the
// best iterate; a fit resumed from its s continues to convergence.
TEST(AttachedFit, CancelReturnsTheBestIterateAndResumeContinues) {
  const test::BeamCase beam = test::bent_stretched_beam({12, 3, 3}, 80);
  std::atomic<bool> cancel{false};
  int calls = 0;
  Eigen::VectorXd last_x;
  const FitResult stopped = fit_template(
      beam.input, FitSettings{},
      [&](const FitProgress& p) {
        last_x = p.x;
        if (++calls == 3) cancel = true;
      },
      &cancel);
  print_fit("cancelled", stopped);
  EXPECT_TRUE(stopped.cancelled);
  EXPECT_EQ(stopped.log.size(), 3u);
  EXPECT_EQ(stopped.x, last_x);
  FitInput resume = beam.input;
  resume.initial_s = stopped.s;
  const FitResult resumed = fit_template(resume, FitSettings{});
  print_fit("resumed", resumed);
  EXPECT_FALSE(resumed.cancelled);
  EXPECT_LT(resumed.after.max(resumed.after.icp), stopped.after.max(stopped.after.icp));
  EXPECT_LE(resumed.after.max(resumed.after.icp), 1e-3 * bounding_box_diagonal(beam.mesh.vertices));
}

// Without attachments the fit is un-attached (tests/unattached); one or two do not hold it.
TEST(AttachedFit, RefusesAttachmentsThatDoNotHoldTheObject) {
  test::BeamCase beam = test::bent_stretched_beam({4, 1, 1}, 10);
  beam.input.attachments.resize(2);
  try {
    fit_template(beam.input, FitSettings{});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("do not hold"), std::string::npos) << e.what();
  }
}

TEST(AttachedFit, RefusesALandmarkFarOutsideTheTemplate) {
  test::BeamCase beam = test::bent_stretched_beam({4, 1, 1}, 10);
  beam.input.landmarks.push_back({"tip", Eigen::Vector3d(50, 60, 0), Eigen::Vector3d(50, 70, 0)});
  try {
    fit_template(beam.input, FitSettings{});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("landmark 'tip'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("outside the template"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pf
