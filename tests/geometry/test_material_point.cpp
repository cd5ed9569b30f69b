#include "core/geometry/material_point.h"
#include "core/geometry/tet_boundary.h"
#include "core/meshing/tet_mesher.h"
#include "tests/support/test_surfaces.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace pf {
namespace {

class MaterialPoints : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Mesh sphere = test::icosphere(2, kRadius);
    TetMeshOptions options;
    options.max_volume = 200.0;
    mesh_ = new Mesh(tetrahedralize_surface(sphere.vertices, sphere.triangles, options));
  }
  static void TearDownTestSuite() { delete mesh_; }

  static void expect_valid_weights(const MaterialPoint& point) {
    ASSERT_GE(point.tet, 0);
    ASSERT_LT(point.tet, mesh_->tets.rows());
    EXPECT_NEAR(point.weights.sum(), 1.0, 1e-14);
    EXPECT_GE(point.weights.minCoeff(), -1e-10);
  }

  static constexpr double kRadius = 20.0;
  static Mesh* mesh_;
};
Mesh* MaterialPoints::mesh_ = nullptr;

TEST_F(MaterialPoints, InteriorPointsRoundTrip) {
  const MaterialPointEmbedder embedder(*mesh_);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-kRadius, kRadius);
  int tested = 0;
  while (tested < 500) {
    const Eigen::Vector3d p(coordinate(random), coordinate(random), coordinate(random));
    if (p.norm() > 0.9 * kRadius) continue;  // inside the inscribed polyhedron
    const Embedding e = embedder.embed(p);
    expect_valid_weights(e.point);
    EXPECT_EQ(e.distance, 0.0);
    EXPECT_LT(
        (material_point_position(e.point, mesh_->tets, as_position_vector(mesh_->vertices)) - p)
            .norm(),
        1e-12);
    ++tested;
  }
  // Mesh vertices and tet centroids are inside too.
  for (Eigen::Index v = 0; v < mesh_->vertices.rows(); v += 17) {
    const Eigen::Vector3d p = mesh_->vertices.row(v);
    const Embedding e = embedder.embed(p);
    EXPECT_EQ(e.distance, 0.0);
    EXPECT_LT(
        (material_point_position(e.point, mesh_->tets, as_position_vector(mesh_->vertices)) - p)
            .norm(),
        1e-12);
  }
}

TEST_F(MaterialPoints, PositionFollowsTheDeformedMesh) {
  const MaterialPointEmbedder embedder(*mesh_);
  const Eigen::Vector3d p(3.0, -2.0, 5.0);
  const MaterialPoint point = embedder.embed(p).point;
  // An affine deformation of the vertices moves every material point by the same map.
  Eigen::Matrix3d a;
  a << 1.2, 0.1, 0.0, -0.3, 0.9, 0.2, 0.0, 0.4, 1.5;
  const Eigen::Vector3d t(10.0, -4.0, 2.5);
  const Vertices deformed = (mesh_->vertices * a.transpose()).rowwise() + t.transpose();
  EXPECT_LT(
      (material_point_position(point, mesh_->tets, as_position_vector(deformed)) - (a * p + t))
          .norm(),
      1e-12);
}

TEST_F(MaterialPoints, SurfacePointsSnapToTheBoundary) {
  const MaterialPointEmbedder embedder(*mesh_);
  const std::vector<TetFace> faces = boundary_face_tets(*mesh_);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    // A point on a random surface triangle, pushed off it a little along the normal.
    const int t = static_cast<int>(unit(random) * mesh_->triangles.rows()) %
                  static_cast<int>(mesh_->triangles.rows());
    double u = unit(random), v = unit(random);
    if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
    const Eigen::Vector3d a = mesh_->vertices.row(mesh_->triangles(t, 0));
    const Eigen::Vector3d b = mesh_->vertices.row(mesh_->triangles(t, 1));
    const Eigen::Vector3d c = mesh_->vertices.row(mesh_->triangles(t, 2));
    const Eigen::Vector3d on = a + u * (b - a) + v * (c - a);
    const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
    const double offset = 0.01 * (unit(random) - 0.5);
    const Embedding e = embedder.snap_to_boundary(on + offset * normal);

    expect_valid_weights(e.point);
    EXPECT_NEAR(e.distance, std::abs(offset), 1e-9);
    EXPECT_LT(
        (material_point_position(e.point, mesh_->tets, as_position_vector(mesh_->vertices)) - on)
            .norm(),
        1e-9);
    // The snapped point lies on a boundary face: zero weight on the corner opposite it.
    bool on_boundary_face = false;
    for (const TetFace& f : faces) {
      if (f.tet == e.point.tet && e.point.weights[f.face] == 0.0) on_boundary_face = true;
    }
    EXPECT_TRUE(on_boundary_face);
  }
}

TEST_F(MaterialPoints, OutsidePointsGetTheClosestBoundaryPointAndItsDistance) {
  const MaterialPointEmbedder embedder(*mesh_);
  // Straight above a vertex of the sphere the closest point of the mesh is that vertex.
  const Eigen::Vector3d vertex = mesh_->vertices.row(0);
  const Eigen::Vector3d outside = vertex * 1.5;
  const Embedding e = embedder.embed(outside);
  expect_valid_weights(e.point);
  EXPECT_NEAR(e.distance, 0.5 * kRadius, 1e-9);
  EXPECT_LT(
      (material_point_position(e.point, mesh_->tets, as_position_vector(mesh_->vertices)) - vertex)
          .norm(),
      1e-9);

  const Embedding far = embedder.embed(Eigen::Vector3d(1000.0, 0.0, 0.0));
  EXPECT_GT(far.distance, 1000.0 - kRadius - 1e-9);
  EXPECT_LT(far.distance, 1000.0 - 0.9 * kRadius);
}

TEST(MaterialPointEmbedding, WorksWithoutSurfaceTrianglesAndRefusesSurfaces) {
  Mesh tet;
  tet.vertices.resize(4, 3);
  tet.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  tet.tets.resize(1, 4);
  tet.tets << 0, 1, 2, 3;
  const MaterialPointEmbedder embedder(tet);
  const Embedding inside = embedder.embed({0.1, 0.2, 0.3});
  EXPECT_EQ(inside.point.tet, 0);
  EXPECT_LT((inside.point.weights - Eigen::Vector4d(0.4, 0.1, 0.2, 0.3)).norm(), 1e-15);
  const Embedding below = embedder.embed({0.2, 0.2, -0.5});
  EXPECT_NEAR(below.distance, 0.5, 1e-15);
  EXPECT_LT((below.point.weights - Eigen::Vector4d(0.6, 0.2, 0.2, 0.0)).norm(), 1e-15);

  Mesh surface_only;
  surface_only.vertices = tet.vertices;
  surface_only.triangles.resize(1, 3);
  surface_only.triangles << 0, 1, 2;
  EXPECT_THROW(MaterialPointEmbedder{surface_only}, std::invalid_argument);
}

}  // namespace
}  // namespace pf
