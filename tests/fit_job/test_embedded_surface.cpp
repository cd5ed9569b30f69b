// A high-resolution surface carried by the tets (paper Fig. 12): under an affine deformation of
// the tets it moves by exactly that map, keeping its triangles and texture coordinates, points
// slightly outside the template included (carried at their offset from its surface).
#include "core/meshing/box_tet_mesh.h"
#include "core/geometry/embedded_surface.h"
#include "core/fem/principal_stretches.h"
#include "core/fem/plastic_strain.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <stdexcept>

namespace pf {
namespace {

// An octahedron inside the 20 x 10 x 10 mm box, one corner 0.02 mm beyond the end face x = 20.
Mesh octahedron_with_uvs() {
  Mesh surface;
  surface.vertices.resize(6, 3);
  surface.vertices << 10, 5, 5.5,  //
      10, 5, 1.5,                  //
      3, 5, 3.5,                   //
      20.02, 5.3, 3.7,             // outside
      10, 1, 3.5,                  //
      10, 9, 3.5;
  surface.triangles.resize(8, 3);
  surface.triangles << 0, 2, 4, 0, 4, 3, 0, 3, 5, 0, 5, 2, 1, 4, 2, 1, 3, 4, 1, 5, 3, 1, 2, 5;
  surface.uvs.resize(6, 2);
  surface.uvs << 0.5, 1, 0.5, 0, 0, 0.5, 1, 0.5, 0.25, 0.5, 0.75, 0.5;
  surface.uv_triangles = surface.triangles;
  return surface;
}

TEST(EmbeddedSurface, AffineDeformationOfTheTetsMapsTheSurfaceExactly) {
  const Mesh tets = box_tet_mesh({4, 2, 2}, {0, 0, 0}, {20, 10, 10});
  const Mesh surface = octahedron_with_uvs();
  const EmbeddedSurface embedded = embed_surface(surface, tets);
  ASSERT_EQ(embedded.points.size(), 6u);
  EXPECT_NEAR(embedded.max_snap_distance, 0.02, 1e-12);

  Eigen::Matrix3d A;
  A << 1.3, 0.2, -0.1,  //
      0.05, 0.8, 0.3,   //
      -0.2, 0.1, 1.6;
  const Eigen::Vector3d b(-4, 7.5, 12);
  const Vertices x = ((tets.vertices * A.transpose()).rowwise() + b.transpose()).eval();
  const Mesh moved = deformed_surface(embedded, tets, x);

  ASSERT_EQ(moved.vertices.rows(), 6);
  EXPECT_NEAR(embedded.offsets(3, 0), 0.02, 1e-12);
  for (Eigen::Index v = 0; v < 6; ++v) {
    const Eigen::Vector3d expected = A * surface.vertices.row(v).transpose() + b;
    EXPECT_LT((moved.vertices.row(v).transpose() - expected).norm(), 1e-10) << "vertex " << v;
  }
  EXPECT_EQ(moved.triangles, surface.triangles);
  EXPECT_EQ(moved.uvs, surface.uvs);
  EXPECT_EQ(moved.uv_triangles, surface.uv_triangles);
}

TEST(EmbeddedSurface, TheRestShapeGivesTheSurfaceBack) {
  const Mesh tets = box_tet_mesh({3, 2, 2}, {0, 0, 0}, {20, 10, 10});
  Mesh surface = octahedron_with_uvs();
  surface.vertices(3, 0) = 19.0;  // all inside
  const EmbeddedSurface embedded = embed_surface(surface, tets);
  EXPECT_EQ(embedded.max_snap_distance, 0.0);
  const Mesh same = deformed_surface(embedded, tets, tets.vertices);
  EXPECT_TRUE(same.vertices == surface.vertices);
}

TEST(EmbeddedSurface, RefusesAnEmptySurface) {
  const Mesh tets = box_tet_mesh({1, 1, 1}, {0, 0, 0}, {1, 1, 1});
  EXPECT_THROW(embed_surface(Mesh{}, tets), std::invalid_argument);
}

TEST(PrincipalStretches, EigenvaluesOfFpDescendingAndTheirRatio) {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -1).normalized()).toRotationMatrix();
  const Eigen::Matrix3d Fp = R * Eigen::Vector3d(0.5, 3, 2).asDiagonal() * R.transpose();
  Eigen::VectorXd s = uniform_plastic_strains(2, Fp);
  s.tail<6>() = identity_plastic_strains(1);
  const PrincipalStretches stretches = principal_stretches(s);
  ASSERT_EQ(stretches.rows(), 2);
  EXPECT_LT((stretches.row(0) - Eigen::RowVector3d(3, 2, 0.5)).norm(), 1e-12);
  EXPECT_LT((stretches.row(1) - Eigen::RowVector3d(1, 1, 1)).norm(), 1e-12);
  const Eigen::VectorXd ratios = stretch_ratios(stretches);
  EXPECT_NEAR(ratios(0), 6.0, 1e-12);
  EXPECT_NEAR(ratios(1), 1.0, 1e-12);
  EXPECT_THROW(principal_stretches(Eigen::VectorXd::Zero(7)), std::invalid_argument);
}

}  // namespace
}  // namespace pf
