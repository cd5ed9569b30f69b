#include "core/geometry/surface_closest_point.h"

#include "core/fem/attachment_springs.h"
#include "core/fit/marker_rows.h"
#include "core/geometry/tet_boundary.h"
#include "core/meshing/box_tet_mesh.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace pf {
namespace {

const Eigen::Vector3d kLower(-10, -20, 0), kUpper(30, 20, 25);  // mm

Eigen::VectorXd flat(const Vertices& x) {
  return Eigen::Map<const Eigen::VectorXd>(x.data(), x.size());
}

Mesh box() { return box_tet_mesh({4, 4, 3}, kLower, kUpper); }

// Distance from p to the surface of the box [kLower, kUpper], for p inside or outside.
double box_surface_distance(const Eigen::Vector3d& p) {
  const Eigen::Vector3d outside =
      (kLower - p).cwiseMax(Eigen::Vector3d::Zero()).cwiseMax(p - kUpper);
  if (outside.maxCoeff() > 0.0) return outside.norm();
  return std::min((p - kLower).minCoeff(), (kUpper - p).minCoeff());
}

void expect_consistent(const SurfacePoint& sp, const Mesh& mesh, const Vertices& x,
                       const Eigen::Vector3d& target) {
  ASSERT_GE(sp.point.tet, 0);
  EXPECT_NEAR(sp.point.weights.sum(), 1.0, 1e-12);
  EXPECT_GE(sp.point.weights.minCoeff(), 0.0);
  const Eigen::Vector3d reproduced =
      material_point_position(sp.point, mesh.tets, as_position_vector(x));
  EXPECT_LT((reproduced - sp.closest).norm(), 1e-10);
  EXPECT_NEAR((sp.closest - target).norm(), sp.distance, 1e-10);
  // Zero weight on the corner opposite the boundary face.
  int zero_weights = 0;
  for (int a = 0; a < 4; ++a) zero_weights += sp.point.weights[a] == 0.0;
  EXPECT_GE(zero_weights, 1);
}

TEST(SurfaceClosestPoints, DistanceToABoxMatchesTheAnalyticDistance) {
  const Mesh mesh = box();
  const SurfaceClosestPoints surface(mesh);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d centre = 0.5 * (kLower + kUpper), half = 0.5 * (kUpper - kLower);
  for (int i = 0; i < 200; ++i) {
    // Points outside (up to 1.5 half-widths away) and inside.
    const Eigen::Vector3d p =
        centre + 1.5 * half.cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    const SurfacePoint sp = surface.closest(p);
    EXPECT_NEAR(sp.distance, box_surface_distance(p), 1e-9) << p.transpose();
    expect_consistent(sp, mesh, mesh.vertices, p);
  }
}

TEST(SurfaceClosestPoints, InsidePointsGetTheirClosestBoundaryPoint) {
  const Mesh mesh = box();
  const SurfaceClosestPoints surface(mesh);
  const Eigen::Vector3d p(10, 0, 3);  // 3 mm above the bottom face z = 0
  const SurfacePoint sp = surface.closest(p);
  EXPECT_NEAR(sp.distance, 3.0, 1e-12);
  EXPECT_LT((sp.closest - Eigen::Vector3d(10, 0, 0)).norm(), 1e-12);
}

TEST(SurfaceClosestPoints, MatchesABruteForceSearchOnADeformedMesh) {
  const Mesh mesh = box();
  // A smooth non-affine deformation: bend and twist, as a Gauss-Newton iterate would be.
  Vertices x = mesh.vertices;
  for (Eigen::Index v = 0; v < x.rows(); ++v) {
    const double z = x(v, 2), angle = 0.02 * z;
    const double px = x(v, 0), py = x(v, 1);
    x(v, 0) = std::cos(angle) * px - std::sin(angle) * py + 0.01 * z * z;
    x(v, 1) = std::sin(angle) * px + std::cos(angle) * py;
    x(v, 2) = z * (1.0 + 0.005 * px);
  }
  SurfaceClosestPoints surface(mesh);
  surface.update(flat(x));
  const std::vector<TetFace> faces = tet_boundary_faces(mesh.tets);
  ASSERT_EQ(surface.face_count(), static_cast<int>(faces.size()));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-40.0, 50.0);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    double brute = std::numeric_limits<double>::infinity();
    for (const TetFace& face : faces) {
      const Eigen::Vector3i v = tet_face_vertices(mesh.tets, face);
      // Dense sampling is not exact; project onto the triangle's plane and its edges instead.
      const Eigen::Vector3d a = x.row(v[0]), b = x.row(v[1]), c = x.row(v[2]);
      const auto segment = [&](const Eigen::Vector3d& s, const Eigen::Vector3d& e) {
        const double t = std::clamp((p - s).dot(e - s) / (e - s).squaredNorm(), 0.0, 1.0);
        return (s + t * (e - s) - p).norm();
      };
      double d = std::min({segment(a, b), segment(b, c), segment(c, a)});
      const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
      const Eigen::Vector3d q = p - n.dot(p - a) * n;
      const bool inside = n.dot((b - a).cross(q - a)) >= 0 && n.dot((c - b).cross(q - b)) >= 0 &&
                          n.dot((a - c).cross(q - c)) >= 0;
      if (inside) d = std::min(d, (q - p).norm());
      brute = std::min(brute, d);
    }
    const SurfacePoint sp = surface.closest(p);
    EXPECT_NEAR(sp.distance, brute, 1e-9) << p.transpose();
    expect_consistent(sp, mesh, x, p);
  }
}

TEST(SurfaceClosestPoints, UsesTheMeshTrianglesWhenGiven) {
  Mesh mesh = box();
  ASSERT_GT(mesh.triangles.rows(), 0);
  // Keep only the triangles of the top face z = kUpper.z().
  Triangles top(0, 3);
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    bool on_top = true;
    for (int j = 0; j < 3; ++j) on_top &= mesh.vertices(mesh.triangles(f, j), 2) == kUpper.z();
    if (on_top) {
      top.conservativeResize(top.rows() + 1, 3);
      top.row(top.rows() - 1) = mesh.triangles.row(f);
    }
  }
  mesh.triangles = top;
  const SurfaceClosestPoints surface(mesh);
  const SurfacePoint sp =
      surface.closest({10, 0, 1});  // nearest to the bottom, but only top counts
  EXPECT_NEAR(sp.distance, kUpper.z() - 1.0, 1e-12);
}

TEST(SurfaceClosestPoints, RejectsBadInput) {
  Mesh no_tets;
  no_tets.vertices = Vertices::Zero(3, 3);
  EXPECT_THROW(SurfaceClosestPoints{no_tets}, std::invalid_argument);
  Mesh mesh = box();
  SurfaceClosestPoints surface(mesh);
  EXPECT_THROW(surface.update(Eigen::VectorXd(Eigen::VectorXd::Zero(7))), std::invalid_argument);
  EXPECT_THROW(surface.update(Eigen::VectorXd(Eigen::VectorXd::Zero(9))), std::invalid_argument);
  Eigen::VectorXd x = flat(mesh.vertices);
  x(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(surface.update(x), std::invalid_argument);
  // Corners 0 and n-1 of the box are opposite: no face holds both.
  mesh.triangles.row(0) << 0, 1, static_cast<int>(mesh.vertices.rows() - 1);
  EXPECT_THROW(SurfaceClosestPoints{mesh}, std::invalid_argument);
}

TEST(MarkerRows, RowsTimesXIsTheMaterialPointPosition) {
  const Mesh mesh = box();
  const Eigen::VectorXd x =
      flat(mesh.vertices) + Eigen::VectorXd::LinSpaced(mesh.vertices.size(), 0.0, 1.0);
  MaterialPoint point{7, Eigen::Vector4d(0.1, 0.2, 0.3, 0.4)};
  const double sqrt_c = std::sqrt(1e3);
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(6, x.size());
  add_marker_rows(point, mesh.tets, sqrt_c, 3, rows);
  EXPECT_EQ(rows.topRows(3).norm(), 0.0);
  const Eigen::Vector3d expected = sqrt_c * material_point_position(point, mesh.tets, x);
  EXPECT_LT((rows.bottomRows(3) * x - expected).norm(), 1e-10 * expected.norm());

  std::vector<Eigen::Triplet<double>> triplets;
  append_marker_row_triplets(point, mesh.tets, sqrt_c, 3, triplets);
  Eigen::SparseMatrix<double> sparse(6, x.size());
  sparse.setFromTriplets(triplets.begin(), triplets.end());
  EXPECT_EQ((Eigen::MatrixXd(sparse) - rows).norm(), 0.0);

  EXPECT_THROW(add_marker_rows({-1, point.weights}, mesh.tets, 1.0, 0, rows),
               std::invalid_argument);
  EXPECT_THROW(add_marker_rows(point, mesh.tets, 1.0, 4, rows), std::invalid_argument);
}

}  // namespace
}  // namespace pf
