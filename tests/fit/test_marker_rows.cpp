// The linear marker rows A_k of the Gauss-Newton system (paper Eq. 12, Appendix F): applied to
// any vertex positions they give where the material point is, dense and triplet forms agree,
// rows accumulate, and out-of-range tets, rows or vertices are refused.
#include "core/fit/marker_rows.h"

#include "core/geometry/material_point.h"
#include "core/meshing/box_tet_mesh.h"
#include "tests/support/random_matrix.h"

#include <gtest/gtest.h>

#include <Eigen/SparseCore>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace pf {
namespace {

// A 20 mm cube of 48 tets, its vertices moved by up to a few mm (a deformed template).
struct DeformedCube {
  Mesh mesh = box_tet_mesh({2, 2, 2}, {0, 0, 0}, {20, 20, 20});
  Eigen::VectorXd x = as_position_vector(mesh.vertices) +
                      2.0 * test::gaussian_matrix(3 * mesh.vertices.rows(), 1, 11).col(0);
  int columns() const { return static_cast<int>(x.size()); }
};

MaterialPoint point_in(int tet) { return {tet, Eigen::Vector4d(0.1, 0.2, 0.3, 0.4)}; }

TEST(MarkerRows, DenseRowsGiveTheMaterialPointPosition) {
  const DeformedCube cube;
  for (const int tet : {0, 17, 47}) {
    const MaterialPoint p = point_in(tet);
    Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(3, cube.columns());
    add_marker_rows(p, cube.mesh.tets, 1.0, 0, rows);
    EXPECT_LT((rows * cube.x - material_point_position(p, cube.mesh.tets, cube.x)).norm(), 1e-12);
    // Only the tet's 12 coordinates are coupled.
    EXPECT_EQ((rows.array() != 0.0).count(), 12);
  }
}

// sqrt(c) A_k x - sqrt(c) y is the scaled residual of a marker at target y: two markers in rows
// 0..2 and 3..5 reproduce 0.5 c |x(p) - y|^2 through 0.5 |R x - sqrt(c) y|^2.
TEST(MarkerRows, ScaledRowsReproduceTheMarkerEnergy) {
  const DeformedCube cube;
  const double c = 4.0;
  const MaterialPoint first = point_in(3), second = point_in(30);
  const Eigen::Vector3d y1(5.0, 6.0, 7.0), y2(18.0, 2.0, 11.0);
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(6, cube.columns());
  add_marker_rows(first, cube.mesh.tets, std::sqrt(c), 0, rows);
  add_marker_rows(second, cube.mesh.tets, std::sqrt(c), 3, rows);
  Eigen::VectorXd target(6);
  target << std::sqrt(c) * y1, std::sqrt(c) * y2;
  const double energy =
      0.5 * c * (material_point_position(first, cube.mesh.tets, cube.x) - y1).squaredNorm() +
      0.5 * c * (material_point_position(second, cube.mesh.tets, cube.x) - y2).squaredNorm();
  EXPECT_NEAR(0.5 * (rows * cube.x - target).squaredNorm(), energy, 1e-10 * energy);
}

TEST(MarkerRows, RowsAccumulate) {
  const DeformedCube cube;
  const MaterialPoint p = point_in(9);
  Eigen::MatrixXd once = Eigen::MatrixXd::Zero(3, cube.columns());
  add_marker_rows(p, cube.mesh.tets, 3.0, 0, once);
  Eigen::MatrixXd twice = Eigen::MatrixXd::Zero(3, cube.columns());
  add_marker_rows(p, cube.mesh.tets, 1.0, 0, twice);
  add_marker_rows(p, cube.mesh.tets, 2.0, 0, twice);
  EXPECT_LT((once - twice).norm(), 1e-15);
}

TEST(MarkerRows, TripletsBuildTheSameRowsAsTheDenseForm) {
  const DeformedCube cube;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(9, cube.columns());
  for (int k = 0; k < 3; ++k) {
    append_marker_row_triplets(point_in(5 + 13 * k), cube.mesh.tets, 0.5 + k, 3 * k, triplets);
    add_marker_rows(point_in(5 + 13 * k), cube.mesh.tets, 0.5 + k, 3 * k, dense);
  }
  EXPECT_EQ(triplets.size(), 36u);
  Eigen::SparseMatrix<double> sparse(9, cube.columns());
  sparse.setFromTriplets(triplets.begin(), triplets.end());
  EXPECT_LT((Eigen::MatrixXd(sparse) - dense).norm(), 1e-15);
}

TEST(MarkerRows, RefusesTetsRowsAndVerticesOutsideTheMatrix) {
  const DeformedCube cube;
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(6, cube.columns());
  std::vector<Eigen::Triplet<double>> triplets;
  EXPECT_THROW(add_marker_rows(point_in(48), cube.mesh.tets, 1.0, 0, rows), std::invalid_argument);
  EXPECT_THROW(add_marker_rows(point_in(-1), cube.mesh.tets, 1.0, 0, rows), std::invalid_argument);
  EXPECT_THROW(append_marker_row_triplets(point_in(48), cube.mesh.tets, 1.0, 0, triplets),
               std::invalid_argument);
  EXPECT_TRUE(triplets.empty());
  EXPECT_THROW(add_marker_rows(point_in(0), cube.mesh.tets, 1.0, 4, rows), std::invalid_argument);
  EXPECT_THROW(add_marker_rows(point_in(0), cube.mesh.tets, 1.0, -1, rows), std::invalid_argument);
  // A matrix with columns for fewer vertices than the tet names.
  Eigen::MatrixXd narrow = Eigen::MatrixXd::Zero(3, 6);
  EXPECT_THROW(add_marker_rows(point_in(47), cube.mesh.tets, 1.0, 0, narrow),
               std::invalid_argument);
  try {
    add_marker_rows(point_in(60), cube.mesh.tets, 1.0, 0, rows);
    ADD_FAILURE() << "tet 60 of 48 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tet 60 is not in the mesh of 48 tets"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pf
