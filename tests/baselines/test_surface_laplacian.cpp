// The cotangent Laplacian against identities that hold exactly for piecewise-linear functions.
#include "tests/baselines/surface_laplacian.h"
#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace {

double area_of(const pf::Mesh& surface) {
  return pf::baselines::vertex_areas(surface.vertices, surface.triangles).sum();
}

// Constants are harmonic, and the three coordinate functions have Dirichlet energy
// sum_c integral |grad_S x_c|^2 = 2 x area on any flat-faced surface (the tangent projector has
// trace 2), however irregular its triangles.
TEST(SurfaceLaplacian, ConstantsAndCoordinates) {
  pf::Mesh surface = pf::test::torus(30.0, 9.0, 24, 11);
  surface.vertices.col(0) *= 1.7;  // uneven triangles
  const Eigen::SparseMatrix<double> l =
      pf::baselines::cotangent_laplacian(surface.vertices, surface.triangles);
  EXPECT_LT((l * Eigen::VectorXd::Ones(l.cols())).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::MatrixXd x = surface.vertices;
  EXPECT_NEAR((x.transpose() * (l * x)).trace(), 2.0 * area_of(surface), 1e-9 * area_of(surface));
  EXPECT_NEAR(Eigen::MatrixXd(l - Eigen::SparseMatrix<double>(l.transpose())).norm(), 0.0, 1e-12);
}

// The lumped areas of a sphere add up to its polyhedral area, close to 4 pi r^2.
TEST(SurfaceLaplacian, VertexAreasAddUpToTheSurface) {
  const pf::Mesh sphere = pf::test::icosphere(4, 10.0);
  EXPECT_NEAR(area_of(sphere), 4 * M_PI * 100.0, 0.01 * 4 * M_PI * 100.0);
  const Eigen::VectorXd areas = pf::baselines::vertex_areas(sphere.vertices, sphere.triangles);
  EXPECT_GT(areas.minCoeff(), 0.0);
}

}  // namespace
