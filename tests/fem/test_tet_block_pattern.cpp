// The fixed sparsity patterns of K (3n x 3n) and df/ds (3n x 6m): element blocks scattered
// through the stored positions give the matrices a plain dense assembly gives, and re-assembly
// replaces the values instead of adding to them.
#include "core/fem/tet_block_pattern.h"

#include "core/meshing/box_tet_mesh.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace pf {
namespace {

std::vector<double> random_blocks(std::size_t count, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<double> blocks(count);
  for (double& b : blocks) b = normal(rng);
  return blocks;
}

TEST(TetBlockPattern, StiffnessBlocksLandWhereADenseAssemblyPutsThem) {
  const Mesh mesh = box_tet_mesh({2, 2, 1}, {0, 0, 0}, {20, 20, 10});
  const int n = static_cast<int>(mesh.vertices.rows());
  const TetBlockPattern pattern = stiffness_pattern(mesh.tets, n);
  ASSERT_EQ(pattern.matrix.rows(), 3 * n);
  ASSERT_EQ(pattern.matrix.cols(), 3 * n);
  const std::vector<double> blocks = random_blocks(144 * mesh.tets.rows(), 3);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (int t = 0; t < mesh.tets.rows(); ++t)
    for (int column = 0; column < 12; ++column)
      for (int row = 0; row < 12; ++row)
        dense(3 * mesh.tets(t, row / 3) + row % 3, 3 * mesh.tets(t, column / 3) + column % 3) +=
            blocks[144 * t + 12 * column + row];
  SparseMatrixd k = pattern.matrix;
  scatter_tet_blocks(pattern, blocks, k);
  EXPECT_LT((Eigen::MatrixXd(k) - dense).cwiseAbs().maxCoeff(), 1e-12);
  // Exactly the couplings of vertices that share a tet are stored, both triangles.
  Eigen::MatrixXi couples = Eigen::MatrixXi::Zero(n, n);
  for (int t = 0; t < mesh.tets.rows(); ++t)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) couples(mesh.tets(t, a), mesh.tets(t, b)) = 1;
  EXPECT_EQ(pattern.matrix.nonZeros(), 9 * couples.sum());
  // Assembling again replaces the values.
  scatter_tet_blocks(pattern, blocks, k);
  EXPECT_LT((Eigen::MatrixXd(k) - dense).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(TetBlockPattern, PlasticDerivativeColumnsHoldEachTetsTwelveCoordinates) {
  const Mesh mesh = box_tet_mesh({1, 2, 1}, {0, 0, 0}, {10, 20, 10});
  const int n = static_cast<int>(mesh.vertices.rows());
  const int m = static_cast<int>(mesh.tets.rows());
  const TetBlockPattern pattern = plastic_derivative_pattern(mesh.tets, n);
  ASSERT_EQ(pattern.matrix.rows(), 3 * n);
  ASSERT_EQ(pattern.matrix.cols(), 6 * m);
  EXPECT_EQ(pattern.matrix.nonZeros(), 72 * m);
  const std::vector<double> blocks = random_blocks(72 * static_cast<std::size_t>(m), 4);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(3 * n, 6 * m);
  for (int t = 0; t < m; ++t)
    for (int k = 0; k < 6; ++k)
      for (int row = 0; row < 12; ++row)
        dense(3 * mesh.tets(t, row / 3) + row % 3, 6 * t + k) += blocks[72 * t + 12 * k + row];
  SparseMatrixd d = pattern.matrix;
  scatter_tet_blocks(pattern, blocks, d);
  EXPECT_LT((Eigen::MatrixXd(d) - dense).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace pf
