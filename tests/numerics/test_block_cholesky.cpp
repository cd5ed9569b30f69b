#include "core/numerics/block_cholesky.h"

#include "core/fit/plastic_laplacian.h"
#include "core/meshing/box_tet_mesh.h"
#include "tests/support/random_matrix.h"

#include <Eigen/Cholesky>
#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

namespace pf {
namespace {

using test::gaussian_matrix;

// The tet Laplacian grounded at tet 0 (positive definite, supernodes of many sizes) plus
// `shift` on the diagonal.
Eigen::SparseMatrix<double> grounded_laplacian(double shift = 0.0) {
  const Mesh mesh = box_tet_mesh({7, 6, 5}, {0, 0, 0}, {70, 60, 50});  // 1260 tets
  const Eigen::SparseMatrix<double> l = tet_adjacency_laplacian(mesh.tets);
  const Eigen::Index n = l.rows() - 1;
  Eigen::SparseMatrix<double> identity(n, n);
  identity.setIdentity();
  Eigen::SparseMatrix<double> a = l.bottomRightCorner(n, n);
  a += shift * identity;
  a.makeCompressed();
  return a;
}

double relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / b.norm();
}

constexpr BlockCholesky::Kernels kBothKernels[] = {BlockCholesky::Kernels::triangular,
                                                   BlockCholesky::Kernels::inverted};

TEST(BlockCholesky, SolvesMatchASimplicialCholeskyForAnyNumberOfColumns) {
  const Eigen::SparseMatrix<double> a = grounded_laplacian();
  const Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> reference(a);
  for (const BlockCholesky::Kernels kernels : kBothKernels) {
    BlockCholesky cholesky(kernels);
    ASSERT_TRUE(cholesky.factorize(a));
    for (const int columns : {1, 2, 5, 100}) {
      const Eigen::MatrixXd b = gaussian_matrix(a.rows(), columns, 3 + columns);
      const Eigen::MatrixXd expected = reference.solve(b);
      EXPECT_LT(relative_difference(cholesky.solve(b), expected), 1e-12) << columns;
      RowMajorMatrixXd rows = b;
      cholesky.solve_rows_in_place(rows);
      EXPECT_LT(relative_difference(rows, expected), 1e-12) << columns;
      EXPECT_LT((a * rows - b).norm(), 1e-12 * b.norm()) << columns;
    }
  }
}

TEST(BlockCholesky, SolvesRightHandSidesGatheredInTheFactorsOrder) {
  const Eigen::SparseMatrix<double> a = grounded_laplacian();
  const Eigen::MatrixXd b = gaussian_matrix(a.rows(), 70, 17);
  const Eigen::MatrixXd expected = Eigen::SimplicialLLT<Eigen::SparseMatrix<double>>(a).solve(b);
  for (const BlockCholesky::Kernels kernels : kBothKernels) {
    BlockCholesky cholesky(kernels);
    ASSERT_TRUE(cholesky.factorize(a));
    const std::vector<int>& position = cholesky.factor_positions();
    ASSERT_EQ(static_cast<Eigen::Index>(position.size()), a.rows());
    RowMajorMatrixXd gathered(b.rows(), b.cols());
    for (Eigen::Index i = 0; i < b.rows(); ++i) gathered.row(position[i]) = b.row(i);
    cholesky.solve_rows_in_factor_order(gathered);
    Eigen::MatrixXd solved(b.rows(), b.cols());
    for (Eigen::Index i = 0; i < b.rows(); ++i) solved.row(i) = gathered.row(position[i]);
    EXPECT_LT(relative_difference(solved, expected), 1e-12);
  }
}

TEST(BlockCholesky, SolvesABlockOfColumnsInPlaceAndLeavesTheOthers) {
  const Eigen::SparseMatrix<double> a = grounded_laplacian();
  BlockCholesky cholesky;
  ASSERT_TRUE(cholesky.factorize(a));
  const Eigen::MatrixXd b = gaussian_matrix(a.rows(), 90, 11);
  Eigen::MatrixXd columns = b;
  cholesky.solve_in_place(columns.middleCols(10, 70));
  RowMajorMatrixXd rows = b;
  cholesky.solve_rows_in_place(rows.middleCols(10, 70));
  const Eigen::MatrixXd expected = Eigen::MatrixXd(a).llt().solve(b.middleCols(10, 70));
  EXPECT_LT(relative_difference(columns.middleCols(10, 70), expected), 1e-12);
  EXPECT_LT(relative_difference(rows.middleCols(10, 70), expected), 1e-12);
  for (const Eigen::MatrixXd& solved : {columns, Eigen::MatrixXd(rows)}) {
    EXPECT_EQ(solved.leftCols(10), b.leftCols(10));
    EXPECT_EQ(solved.rightCols(10), b.rightCols(10));
  }
}

TEST(BlockCholesky, RefactorizesNewValuesOnTheSamePattern) {
  for (const BlockCholesky::Kernels kernels : kBothKernels) {
    BlockCholesky cholesky(kernels);
    ASSERT_TRUE(cholesky.factorize(grounded_laplacian()));
    const Eigen::SparseMatrix<double> shifted = grounded_laplacian(0.5);
    ASSERT_TRUE(cholesky.factorize(shifted));
    const Eigen::MatrixXd b = gaussian_matrix(shifted.rows(), 40, 5);
    EXPECT_LT((shifted * cholesky.solve(b) - b).norm(), 1e-12 * b.norm());
  }
}

TEST(BlockCholesky, RefusesIndefiniteMatricesAndWrongRightHandSides) {
  BlockCholesky cholesky;
  EXPECT_THROW(cholesky.solve(Eigen::MatrixXd::Ones(3, 1)), std::logic_error);
  EXPECT_FALSE(cholesky.factorize(grounded_laplacian(-1.0)));  // the shift passes eigenvalues
  EXPECT_FALSE(cholesky.factorized());
  EXPECT_THROW(cholesky.solve(Eigen::MatrixXd::Ones(cholesky.size(), 1)), std::logic_error);
  ASSERT_TRUE(cholesky.factorize(grounded_laplacian()));
  EXPECT_THROW(cholesky.solve(Eigen::MatrixXd::Ones(cholesky.size() + 1, 1)),
               std::invalid_argument);
  RowMajorMatrixXd wrong = RowMajorMatrixXd::Ones(cholesky.size() - 1, 4);
  EXPECT_THROW(cholesky.solve_rows_in_place(wrong), std::invalid_argument);
}

}  // namespace
}  // namespace pf
