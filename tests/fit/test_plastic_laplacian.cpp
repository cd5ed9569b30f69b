// The plastic-strain Laplacian of Appendix A: face adjacency, the sqrt(2) weights, and its
// nullspace being exactly the six constant fields on a connected mesh.
#include "core/fit/plastic_laplacian.h"
#include "core/meshing/box_tet_mesh.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>

namespace pf {
namespace {

TEST(PlasticLaplacian, ScalarLaplacianCountsFaceNeighbours) {
  const Mesh mesh = box_tet_mesh({2, 2, 2}, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  const Eigen::SparseMatrix<double> L = tet_adjacency_laplacian(mesh.tets);
  const Eigen::MatrixXd dense(L);
  EXPECT_LT((dense - dense.transpose()).norm(), 1e-15);
  EXPECT_LT(dense.rowwise().sum().cwiseAbs().maxCoeff(), 1e-15);
  // 4 faces per tet: the faces not on the boundary are shared by exactly two tets.
  const double interior_faces = (4.0 * mesh.tets.rows() - mesh.triangles.rows()) / 2.0;
  EXPECT_DOUBLE_EQ(dense.diagonal().sum(), 2.0 * interior_faces);
  EXPECT_LE(dense.diagonal().maxCoeff(), 4.0);
  EXPECT_EQ(tet_connected_components(mesh.tets), 1);
}

TEST(PlasticLaplacian, WeightsTheOffDiagonalComponentsBySqrt2) {
  const Mesh mesh = box_tet_mesh({1, 1, 2}, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  const Eigen::SparseMatrix<double> scalar = tet_adjacency_laplacian(mesh.tets);
  const Eigen::SparseMatrix<double> L = plastic_strain_laplacian(mesh.tets);
  ASSERT_EQ(L.rows(), 6 * mesh.tets.rows());
  const double weights[6] = {1.0, std::sqrt(2.0), std::sqrt(2.0), 1.0, std::sqrt(2.0), 1.0};
  for (int i = 0; i < scalar.rows(); ++i)
    for (int j = 0; j < scalar.cols(); ++j)
      for (int k = 0; k < 6; ++k) {
        EXPECT_DOUBLE_EQ(L.coeff(6 * i + k, 6 * j + k), weights[k] * scalar.coeff(i, j));
        EXPECT_EQ(L.coeff(6 * i + k, 6 * j + (k + 1) % 6), 0.0);
      }
}

TEST(PlasticLaplacian, NullspaceIsExactlyTheSixConstantFields) {
  const Mesh mesh = box_tet_mesh({2, 2, 1}, Eigen::Vector3d::Zero(), Eigen::Vector3d(2, 3, 1));
  const int m = static_cast<int>(mesh.tets.rows());
  const Eigen::MatrixXd L(plastic_strain_laplacian(mesh.tets));
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(L.transpose() * L);
  const Eigen::VectorXd values = eigen.eigenvalues();
  const double largest = values.maxCoeff();
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(values(i)), 1e-12 * largest) << i;
  EXPECT_GT(values(6), 1e-4 * largest);
  const Eigen::MatrixXd psi = plastic_laplacian_nullspace(m);
  EXPECT_LT((L * psi).norm(), 1e-12);
  EXPECT_LT((psi.transpose() * psi - Eigen::MatrixXd::Identity(6, 6)).norm(), 1e-12);
  // The numerical nullspace and the psi_i span the same space.
  const Eigen::MatrixXd null = eigen.eigenvectors().leftCols(6);
  EXPECT_LT((null - psi * (psi.transpose() * null)).norm(), 1e-8);
}

TEST(PlasticLaplacian, CountsDisconnectedPieces) {
  Mesh a = box_tet_mesh({1, 1, 1}, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  Tetrahedra two(2 * a.tets.rows(), 4);
  two << a.tets, (a.tets.array() + static_cast<int>(a.vertices.rows())).matrix();
  EXPECT_EQ(tet_connected_components(two), 2);
}

}  // namespace
}  // namespace pf
