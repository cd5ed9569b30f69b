// The initial similarity alignment of a template to markers: from landmarks, and from ICP
// markers alone on an asymmetric shape (so the rotation is determined), and its invariance
// under a rigid motion of the scan.
#include "core/fit/similarity_alignment.h"

#include "core/geometry/tet_boundary.h"
#include "core/meshing/box_tet_mesh.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <random>
#include <stdexcept>
#include <string>

namespace {

using pf::SimilarityTransform;

// A 40 x 25 x 15 mm block, tapered along x and bent in z, so that no rotation maps it onto
// itself (a box or an ellipsoid has 180-degree symmetries that ICP cannot tell apart).
pf::Mesh asymmetric_template() {
  pf::Mesh mesh = pf::box_tet_mesh({8, 5, 3}, {0, 0, 0}, {40, 25, 15});
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
    const double x = mesh.vertices(v, 0);
    mesh.vertices(v, 1) *= 1.0 + 0.6 * x / 40.0;
    mesh.vertices(v, 2) += 0.01 * (x - 20.0) * (x - 20.0);
  }
  return mesh;
}

SimilarityTransform scan_pose() {
  SimilarityTransform t;
  t.scale = 1.3;
  t.rotation = Eigen::AngleAxisd(30.0 * M_PI / 180.0, Eigen::Vector3d(1, 2, 3).normalized())
                   .toRotationMatrix();
  t.translation = Eigen::Vector3d(10.0, -5.0, 20.0);
  return t;
}

// Points spread uniformly by area over the template's boundary, then moved by `pose`.
std::vector<Eigen::Vector3d> surface_samples(const pf::Mesh& mesh, const SimilarityTransform& pose,
                                             int count, unsigned seed) {
  const std::vector<pf::TetFace> faces = pf::tet_boundary_faces(mesh.tets);
  std::vector<double> areas;
  for (const pf::TetFace& face : faces) {
    const Eigen::Vector3i f = pf::tet_face_vertices(mesh.tets, face);
    const Eigen::Vector3d a = mesh.vertices.row(f(0)), b = mesh.vertices.row(f(1)),
                          c = mesh.vertices.row(f(2));
    areas.push_back((b - a).cross(c - a).norm());
  }
  std::mt19937 rng(seed);
  std::discrete_distribution<int> pick(areas.begin(), areas.end());
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> samples;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3i f = pf::tet_face_vertices(mesh.tets, faces[pick(rng)]);
    double u = unit(rng), w = unit(rng);
    if (u + w > 1.0) {
      u = 1.0 - u;
      w = 1.0 - w;
    }
    const Eigen::Vector3d p = (1.0 - u - w) * mesh.vertices.row(f(0)).transpose() +
                              u * mesh.vertices.row(f(1)).transpose() +
                              w * mesh.vertices.row(f(2)).transpose();
    samples.push_back(pose.apply(p));
  }
  return samples;
}

double rotation_angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

TEST(SimilarityAlignment, MarkersAloneRecoverTheScanPoseOfAnAsymmetricTemplate) {
  const pf::Mesh mesh = asymmetric_template();
  const SimilarityTransform truth = scan_pose();
  const std::vector<Eigen::Vector3d> targets = surface_samples(mesh, truth, 300, 11);
  const SimilarityTransform fit = pf::align_template_to_markers(mesh, {}, targets);
  EXPECT_LT(rotation_angle_between(fit.rotation, truth.rotation), 1e-3);
  EXPECT_NEAR(fit.scale / truth.scale, 1.0, 1e-3);
  const pf::Vertices moved = fit.apply(mesh.vertices);
  const pf::Vertices expected = truth.apply(mesh.vertices);
  EXPECT_LT((moved - expected).rowwise().norm().maxCoeff(), 1e-6);  // mm, on a ~60 mm organ
}

TEST(SimilarityAlignment, MarkersAloneFindTheFlipOfTheAxesForALargeRotation) {
  const pf::Mesh mesh = asymmetric_template();
  SimilarityTransform truth = scan_pose();
  truth.rotation = Eigen::AngleAxisd(160.0 * M_PI / 180.0, Eigen::Vector3d(-2, 1, 1).normalized())
                       .toRotationMatrix();
  const SimilarityTransform fit =
      pf::align_template_to_markers(mesh, {}, surface_samples(mesh, truth, 300, 14));
  EXPECT_LT(rotation_angle_between(fit.rotation, truth.rotation), 1e-3);
  EXPECT_NEAR(fit.scale / truth.scale, 1.0, 1e-3);
}

TEST(SimilarityAlignment, NoisyMarkersGiveThePoseWithinTheNoise) {
  const pf::Mesh mesh = asymmetric_template();
  const SimilarityTransform truth = scan_pose();
  std::vector<Eigen::Vector3d> targets = surface_samples(mesh, truth, 300, 15);
  std::mt19937 rng(16);
  std::normal_distribution<double> noise(0.0, 0.2);  // mm
  for (Eigen::Vector3d& z : targets) z += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  const SimilarityTransform fit = pf::align_template_to_markers(mesh, {}, targets);
  const pf::Vertices moved = fit.apply(mesh.vertices);
  const pf::Vertices expected = truth.apply(mesh.vertices);
  EXPECT_LT((moved - expected).rowwise().norm().maxCoeff(), 0.3);
}

TEST(SimilarityAlignment, ARigidMotionOfTheTargetsMovesTheAlignmentByThatMotion) {
  const pf::Mesh mesh = asymmetric_template();
  const std::vector<Eigen::Vector3d> targets = surface_samples(mesh, scan_pose(), 300, 12);
  const Eigen::Matrix3d motion_rotation =
      Eigen::AngleAxisd(2.0, Eigen::Vector3d(-1, 0.3, 0.8).normalized()).toRotationMatrix();
  const Eigen::Vector3d motion_translation(-70.0, 15.0, 42.0);
  std::vector<Eigen::Vector3d> moved_targets;
  for (const Eigen::Vector3d& z : targets) {
    moved_targets.push_back(motion_rotation * z + motion_translation);
  }
  const SimilarityTransform fit = pf::align_template_to_markers(mesh, {}, targets);
  const SimilarityTransform moved_fit = pf::align_template_to_markers(mesh, {}, moved_targets);
  const pf::Vertices expected = (fit.apply(mesh.vertices) * motion_rotation.transpose()).rowwise() +
                                motion_translation.transpose();
  const double size = pf::bounding_box_diagonal(expected);
  EXPECT_LT((moved_fit.apply(mesh.vertices) - expected).rowwise().norm().maxCoeff(), 1e-6 * size);
}

TEST(SimilarityAlignment, LandmarksAloneGiveTheirUmeyamaFit) {
  const pf::Mesh mesh = asymmetric_template();
  const SimilarityTransform truth = scan_pose();
  std::vector<pf::MarkerPair> landmarks;
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(40, 0, 0), Eigen::Vector3d(0, 25, 15)}) {
    landmarks.push_back({"", p, truth.apply(p)});
  }
  const SimilarityTransform fit = pf::align_template_to_markers(mesh, landmarks, {});
  EXPECT_LT((fit.rotation - truth.rotation).norm(), 1e-10);
  EXPECT_NEAR(fit.scale, truth.scale, 1e-10);
  EXPECT_LT((fit.translation - truth.translation).norm(), 1e-9);
}

TEST(SimilarityAlignment, RoughLandmarksAreRefinedByTheMarkers) {
  const pf::Mesh mesh = asymmetric_template();
  const SimilarityTransform truth = scan_pose();
  std::vector<pf::MarkerPair> landmarks;
  const Eigen::Vector3d errors[] = {{1.5, -1, 0.5}, {-1, 1, 1}, {0.5, 1.5, -1.5}, {-1, -1, 1}};
  const Eigen::Vector3d points[] = {{0, 0, 0}, {40, 0, 4}, {0, 25, 15}, {40, 40, 19}};
  for (int i = 0; i < 4; ++i) {
    landmarks.push_back({"", points[i], truth.apply(points[i]) + errors[i]});
  }
  const std::vector<Eigen::Vector3d> targets = surface_samples(mesh, truth, 300, 13);
  pf::SimilarityAlignmentOptions landmarks_only;
  landmarks_only.refine_with_icp = false;
  const SimilarityTransform rough =
      pf::align_template_to_markers(mesh, landmarks, targets, landmarks_only);
  const SimilarityTransform refined = pf::align_template_to_markers(mesh, landmarks, targets);
  const pf::Vertices expected = truth.apply(mesh.vertices);
  const double rough_error = (rough.apply(mesh.vertices) - expected).rowwise().norm().maxCoeff();
  const double refined_error =
      (refined.apply(mesh.vertices) - expected).rowwise().norm().maxCoeff();
  EXPECT_GT(rough_error, 0.5);
  EXPECT_LT(refined_error, 0.5 * rough_error);
}

TEST(SimilarityAlignment, TooFewMarkersAreAClearError) {
  const pf::Mesh mesh = asymmetric_template();
  const std::vector<pf::MarkerPair> two = {{"a", {0, 0, 0}, {1, 1, 1}},
                                           {"b", {40, 0, 0}, {9, 9, 9}}};
  try {
    pf::align_template_to_markers(mesh, two, {});
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2 landmarks and 0 ICP markers cannot fix"),
              std::string::npos)
        << e.what();
  }
}

TEST(SimilarityAlignment, MirroredLandmarksAreReportedAsAReflection) {
  const pf::Mesh mesh = asymmetric_template();
  std::vector<pf::MarkerPair> landmarks;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(40, 0, 0),
                                   Eigen::Vector3d(0, 25, 0), Eigen::Vector3d(0, 0, 15)}) {
    landmarks.push_back({"", p, Eigen::Vector3d(-p.x(), p.y(), p.z())});
  }
  try {
    pf::align_template_to_markers(mesh, landmarks, {});
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reflection"), std::string::npos) << e.what();
  }
}

}  // namespace
