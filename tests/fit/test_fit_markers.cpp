// The marker terms of the fit objective (paper Eq. 5-6, Appendix F): embedding landmarks with
// errors that name the marker, energies and distances in mm for a known motion, the scaled rows
// R as the Jacobian of the scaled residuals (finite differences), and the one-row ICP term,
// whose gradient is that of 0.5 c dist^2 to the moving surface.
#include "core/fit/fit_markers.h"

#include "core/geometry/material_point.h"
#include "core/geometry/surface_closest_point.h"
#include "core/meshing/box_tet_mesh.h"
#include "tests/support/random_matrix.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace pf {
namespace {

// A 20 mm cube of 48 tets with outward boundary triangles.
Mesh cube() { return box_tet_mesh({2, 2, 2}, {0, 0, 0}, {20, 20, 20}); }

Eigen::VectorXd rest(const Mesh& mesh) { return as_position_vector(mesh.vertices); }

// The rest shape with every coordinate moved by up to a few mm.
Eigen::VectorXd deformed(const Mesh& mesh, unsigned seed) {
  return rest(mesh) + 1.5 * test::gaussian_matrix(3 * mesh.vertices.rows(), 1, seed).col(0);
}

std::vector<MarkerPair> landmarks() {
  return {{"nasion", {4.0, 5.0, 6.0}, {10.0, -2.0, 3.0}},
          {"", {15.0, 15.0, 1.0}, {16.0, 14.0, 0.0}},
          {"apex", {20.0, 10.0, 10.0}, {25.0, 10.0, 10.0}}};
}

std::string thrown_message(const MaterialPointEmbedder& embedder,
                           const std::vector<MarkerPair>& pairs, const std::string& kind) {
  try {
    embed_fit_pairs(embedder, pairs, kind, 1.0);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// Central differences of the scaled residuals, column by column.
Eigen::MatrixXd residual_jacobian_by_differences(const std::vector<MarkerTerm>& terms,
                                                 const Tetrahedra& tets, const Eigen::VectorXd& x) {
  const double h = 1e-4;  // mm; the residuals are affine in x, so only round-off matters
  Eigen::MatrixXd jacobian(marker_row_count(terms), x.size());
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    Eigen::VectorXd plus = x, minus = x;
    plus(j) += h;
    minus(j) -= h;
    jacobian.col(j) =
        (scaled_marker_residuals(terms, tets, plus) - scaled_marker_residuals(terms, tets, minus)) /
        (2 * h);
  }
  return jacobian;
}

TEST(FitMarkers, EmbeddedLandmarksSitWhereTheyWereMarked) {
  const Mesh mesh = cube();
  const MaterialPointEmbedder embedder(mesh);
  const std::vector<MarkerPair> pairs = landmarks();
  const std::vector<MaterialPoint> points = embed_fit_pairs(embedder, pairs, "landmark", 0.5);
  ASSERT_EQ(points.size(), pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i)
    EXPECT_LT((material_point_position(points[i], mesh.tets, rest(mesh)) - pairs[i].template_point)
                  .norm(),
              1e-10);
}

TEST(FitMarkers, APointOutsideTheTemplateIsNamedInTheError) {
  const Mesh mesh = cube();
  const MaterialPointEmbedder embedder(mesh);
  std::vector<MarkerPair> pairs = landmarks();
  pairs[0].template_point = {-5.0, 5.0, 5.0};  // 5 mm outside the x = 0 face
  const std::string labelled = thrown_message(embedder, pairs, "landmark");
  EXPECT_NE(labelled.find("landmark 'nasion'"), std::string::npos) << labelled;
  EXPECT_NE(labelled.find("5 mm outside the template (at most 1 mm allowed)"), std::string::npos)
      << labelled;
  // An unlabelled marker is named by its place in the list.
  pairs = landmarks();
  pairs[1].template_point = {15.0, 15.0, 30.0};
  const std::string numbered = thrown_message(embedder, pairs, "attachment");
  EXPECT_NE(numbered.find("attachment #2"), std::string::npos) << numbered;
  pairs = landmarks();
  pairs[2].target.y() = std::numeric_limits<double>::quiet_NaN();
  const std::string not_finite = thrown_message(embedder, pairs, "landmark");
  EXPECT_NE(not_finite.find("landmark 'apex' has a coordinate that is not finite"),
            std::string::npos)
      << not_finite;
}

// A rigid shift t of the whole template moves every marker by t: each distance is |t| mm and
// the energy is sum 0.5 c |t + p_k - y_k|^2.
TEST(FitMarkers, DistancesAndEnergyOfAShiftedTemplate) {
  const Mesh mesh = cube();
  const MaterialPointEmbedder embedder(mesh);
  std::vector<MarkerPair> pairs = landmarks();
  for (MarkerPair& p : pairs) p.target = p.template_point;
  const std::vector<MaterialPoint> points = embed_fit_pairs(embedder, pairs, "landmark", 0.5);
  const Eigen::Vector3d t(3.0, -4.0, 12.0);  // |t| = 13 mm
  Eigen::VectorXd x = rest(mesh);
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) x.segment<3>(3 * v) += t;
  for (const double d : marker_distances(points, pairs, mesh.tets, x)) EXPECT_NEAR(d, 13.0, 1e-10);
  const double c = 0.25;
  const std::vector<MarkerTerm> terms = marker_terms(points, pairs, c);
  EXPECT_NEAR(marker_energy(terms, mesh.tets, x), 3 * 0.5 * c * 169.0, 1e-9);
  EXPECT_EQ(marker_row_count(terms), 9);
}

TEST(FitMarkers, ScaledRowsAreTheJacobianOfTheScaledResiduals) {
  const Mesh mesh = cube();
  const MaterialPointEmbedder embedder(mesh);
  const std::vector<MarkerPair> pairs = landmarks();
  const std::vector<MaterialPoint> points = embed_fit_pairs(embedder, pairs, "landmark", 0.5);
  std::vector<MarkerTerm> terms = marker_terms(points, pairs, 2.0);
  terms[1].normal = Eigen::Vector3d(1.0, 2.0, -2.0) / 3.0;  // a one-row term among three-row ones
  const Eigen::VectorXd x = deformed(mesh, 21);
  const Eigen::VectorXd r = scaled_marker_residuals(terms, mesh.tets, x);
  ASSERT_EQ(r.size(), 7);
  EXPECT_NEAR(0.5 * r.squaredNorm(), marker_energy(terms, mesh.tets, x), 1e-10);
  const Eigen::MatrixXd rows(scaled_marker_rows(terms, mesh.tets, int(mesh.vertices.rows())));
  ASSERT_EQ(rows.rows(), 7);
  ASSERT_EQ(rows.cols(), x.size());
  const Eigen::MatrixXd differences = residual_jacobian_by_differences(terms, mesh.tets, x);
  EXPECT_LT((rows - differences).cwiseAbs().maxCoeff(), 1e-8);
  // The residuals are affine in x with that Jacobian: r(x) - R x does not depend on x.
  const Eigen::VectorXd other = deformed(mesh, 22);
  EXPECT_LT(
      ((r - rows * x) - (scaled_marker_residuals(terms, mesh.tets, other) - rows * other)).norm(),
      1e-10);
}

// A target 3 mm outside the x = 20 face: one row along the direction to the surface, the
// residual is sqrt(c) times the distance, and a target on the face uses the face's normal.
TEST(FitMarkers, IcpTermsMeasureTheDistanceAlongTheSurfaceNormal) {
  const Mesh mesh = cube();
  SurfaceClosestPoints closest(mesh);
  const Eigen::VectorXd x = rest(mesh);
  closest.update(x);
  const double c = 9.0;
  const std::vector<Eigen::Vector3d> targets = {
      {23.0, 6.3, 3.7}, {20.0, 12.6, 15.1}, {17.5, 8.2, 13.4}};
  const std::vector<MarkerTerm> terms = icp_terms(closest, mesh, x, targets, c);
  ASSERT_EQ(terms.size(), 3u);
  EXPECT_EQ(marker_row_count(terms), 3);
  EXPECT_LT((terms[0].normal - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-12);  // target to surface
  EXPECT_LT((terms[1].normal - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12);   // outward face normal
  EXPECT_LT((terms[2].normal - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12);   // from inside, out
  const Eigen::VectorXd r = scaled_marker_residuals(terms, mesh.tets, x);
  EXPECT_NEAR(r(0), 3.0 * std::sqrt(c), 1e-10);
  EXPECT_NEAR(r(1), 0.0, 1e-10);
  EXPECT_NEAR(r(2), 2.5 * std::sqrt(c), 1e-10);
  EXPECT_NEAR(marker_energy(terms, mesh.tets, x), 0.5 * c * (9.0 + 6.25), 1e-9);
  // Without boundary triangles the tets' own boundary faces give the same normals.
  Mesh tets_only = mesh;
  tets_only.triangles.resize(0, 3);
  SurfaceClosestPoints tet_faces(tets_only);
  tet_faces.update(x);
  const std::vector<MarkerTerm> same = icp_terms(tet_faces, tets_only, x, targets, c);
  for (std::size_t i = 0; i < terms.size(); ++i)
    EXPECT_LT((same[i].normal - terms[i].normal).norm(), 1e-12);
}

// d/dx of 0.5 c dist(z, surface(x))^2, by differences of the re-searched closest point, equals
// R^T r of the frozen one-row term: the linearization keeps the exact gradient.
TEST(FitMarkers, IcpTermGradientIsThatOfTheSquaredSurfaceDistance) {
  const Mesh mesh = cube();
  SurfaceClosestPoints closest(mesh);
  Eigen::VectorXd x =
      rest(mesh) + 0.3 * test::gaussian_matrix(3 * mesh.vertices.rows(), 1, 5).col(0);
  closest.update(x);
  const double c = 2.0;
  const Eigen::Vector3d z(24.0, 6.0, 2.5);  // off the face's diagonals
  const std::vector<MarkerTerm> terms = icp_terms(closest, mesh, x, {z}, c);
  const Eigen::VectorXd gradient =
      Eigen::MatrixXd(scaled_marker_rows(terms, mesh.tets, int(mesh.vertices.rows()))).transpose() *
      scaled_marker_residuals(terms, mesh.tets, x);
  const auto squared_distance_energy = [&](const Eigen::VectorXd& at) {
    closest.update(at);
    return 0.5 * c * std::pow(closest.closest(z).distance, 2);
  };
  const double h = 1e-6;
  Eigen::VectorXd differences(x.size());
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    Eigen::VectorXd plus = x, minus = x;
    plus(j) += h;
    minus(j) -= h;
    differences(j) = (squared_distance_energy(plus) - squared_distance_energy(minus)) / (2 * h);
  }
  EXPECT_GT(gradient.norm(), 1.0);
  EXPECT_LT((gradient - differences).norm(), 1e-6 * gradient.norm());
}

}  // namespace
}  // namespace pf
