#include "core/fit/woodbury_solver.h"

#include "core/fit/plastic_laplacian.h"
#include "core/meshing/box_tet_mesh.h"
#include "core/numerics/conjugate_gradient.h"
#include "tests/support/random_matrix.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

namespace pf {
namespace {

using test::gaussian_matrix;

// Marker rows shaped like sqrt(c) A_k J (c = 1e3 for landmarks and ICP markers, 10 for
// attachments, the values in mm of docs/design.md "Units"): a marker's sensitivity to the plastic
// strain is a smooth field over the tets (J integrates strain along the body) of size
// ~ organ size / tet count, here random quadratics of the tet centroids plus 1 % noise.
Eigen::MatrixXd realistic_marker_rows(Eigen::Index rows, const Mesh& mesh, unsigned seed,
                                      double weight = 1e3) {
  const Eigen::Index m = mesh.tets.rows();
  const Eigen::RowVector3d lower = mesh.vertices.colwise().minCoeff();
  const Eigen::RowVector3d upper = mesh.vertices.colwise().maxCoeff();
  const double size = (upper - lower).norm();
  Eigen::MatrixXd basis(m, 10);  // 1, x, y, z, x^2, y^2, z^2, xy, yz, zx on [-1, 1]^3
  for (Eigen::Index t = 0; t < m; ++t) {
    Eigen::RowVector3d p = Eigen::RowVector3d::Zero();
    for (int a = 0; a < 4; ++a) p += 0.25 * mesh.vertices.row(mesh.tets(t, a));
    const Eigen::Array3d u =
        (2.0 * (p - lower).array() / (upper - lower).array() - 1.0).transpose();
    basis.row(t) << 1.0, u.x(), u.y(), u.z(), u.x() * u.x(), u.y() * u.y(), u.z() * u.z(),
        u.x() * u.y(), u.y() * u.z(), u.z() * u.x();
  }
  const Eigen::MatrixXd coefficients = gaussian_matrix(10, 6 * rows, seed);
  const Eigen::MatrixXd smooth = basis * coefficients;  // m x 6 rows, column 6 i + k
  const Eigen::MatrixXd noise = gaussian_matrix(rows, 6 * m, seed + 1);
  Eigen::MatrixXd z(rows, 6 * m);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index t = 0; t < m; ++t)
      for (int k = 0; k < 6; ++k) z(i, 6 * t + k) = smooth(t, 6 * i + k);
  z += 0.01 * noise;
  return std::sqrt(weight) * size / static_cast<double>(m) * z;
}

struct SmallFit {
  Mesh mesh = box_tet_mesh({4, 3, 3}, {0, 0, 0}, {40, 30, 30});  // 216 tets
  Eigen::Index m = mesh.tets.rows();
  Eigen::SparseMatrix<double> scalar = tet_adjacency_laplacian(mesh.tets);
  Eigen::SparseMatrix<double> sparse_laplacian = plastic_strain_laplacian(scalar);
  Eigen::MatrixXd laplacian_squared = Eigen::MatrixXd(sparse_laplacian * sparse_laplacian);
  Eigen::MatrixXd psi = plastic_laplacian_nullspace(static_cast<int>(m));
  Eigen::MatrixXd base = laplacian_squared - psi * psi.transpose();
};

TEST(WoodburySolver, BaseActsAsMinusIdentityOnTheConstantFields) {
  const SmallFit fit;
  const WoodburySolver solver(fit.scalar);
  for (int i = 0; i < 6; ++i) {
    const Eigen::VectorXd psi = fit.psi.col(i);
    EXPECT_LT((solver.apply_base(psi) + psi).norm(), 1e-12) << "psi_" << i;
    EXPECT_LT((solver.apply_base_inverse(psi) + psi).norm(), 1e-12) << "psi_" << i;
    EXPECT_LT(solver.apply_laplacian(psi).norm(), 1e-12) << "psi_" << i;
  }
}

TEST(WoodburySolver, BaseAndItsInverseMatchTheDenseMatrices) {
  const SmallFit fit;
  const WoodburySolver solver(fit.scalar);
  const Eigen::MatrixXd g = gaussian_matrix(6 * fit.m, 3, 7);
  const Eigen::PartialPivLU<Eigen::MatrixXd> dense(fit.base);
  for (int j = 0; j < g.cols(); ++j) {
    const Eigen::VectorXd gj = g.col(j);
    const Eigen::VectorXd bg = fit.base * gj;
    EXPECT_LT((solver.apply_base(gj) - bg).norm(), 1e-12 * bg.norm());
    const Eigen::VectorXd expected = dense.solve(gj);
    EXPECT_LT((solver.apply_base_inverse(gj) - expected).norm(), 1e-10 * expected.norm());
  }
}

TEST(WoodburySolver, RefinedSolveMatchesADenseSolveOfH) {
  const SmallFit fit;
  WoodburySolver solver(fit.scalar);
  const Eigen::MatrixXd z = realistic_marker_rows(60, fit.mesh, 11);
  const Eigen::MatrixXd h_dense = fit.laplacian_squared + z.transpose() * z;
  const Eigen::VectorXd eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(h_dense, Eigen::EigenvaluesOnly).eigenvalues();
  const double condition = eigenvalues.maxCoeff() / eigenvalues.minCoeff();
  std::printf("cond(H) = %.3g (6m = %ld, %ld marker rows)\n", condition,
              static_cast<long>(6 * fit.m), static_cast<long>(z.rows()));
  ASSERT_GT(condition, 1e6) << "the test needs a realistically ill-conditioned H";

  solver.prepare(z);
  const Eigen::VectorXd h = gaussian_matrix(6 * fit.m, 1, 13);
  const WoodburySolution solution = solver.solve(h);
  WoodburyOptions unrefined;
  unrefined.max_refinement_steps = 0;
  std::printf("relative residual %.3g without refinement, %.3g after %d refinement steps\n",
              solver.solve(h, unrefined).relative_residual, solution.relative_residual,
              solution.refinement_steps);
  EXPECT_LE(solution.relative_residual, 1e-10);
  EXPECT_LT((h - h_dense * solution.y).norm(), 1e-10 * h.norm());

  const Eigen::VectorXd expected = h_dense.llt().solve(h);
  std::printf("the dense solve's own relative residual %.3g\n",
              (h - h_dense * expected).norm() / h.norm());
  const double tolerance = 10.0 * condition * std::numeric_limits<double>::epsilon();
  const double error = (solution.y - expected).norm() / expected.norm();
  std::printf("relative difference to the dense solve %.3g (tolerance %.3g)\n", error, tolerance);
  EXPECT_LT(error, tolerance);
}

TEST(WoodburySolver, RefinementRecoversTheDigitsTheCapacitanceMatrixLoses) {
  const SmallFit fit;
  WoodburySolver solver(fit.scalar);
  solver.prepare(realistic_marker_rows(60, fit.mesh, 17));
  const Eigen::VectorXd h = gaussian_matrix(6 * fit.m, 1, 19);
  WoodburyOptions unrefined;
  unrefined.max_refinement_steps = 0;
  const WoodburySolution plain = solver.solve(h, unrefined);
  const WoodburySolution refined = solver.solve(h);
  EXPECT_EQ(plain.refinement_steps, 0);
  EXPECT_GE(refined.refinement_steps, 1);
  EXPECT_LE(refined.relative_residual, 1e-10);
  EXPECT_LT(refined.relative_residual, 0.05 * plain.relative_residual);
}

TEST(WoodburySolver, MediumMeshAgreesWithConjugateGradients) {
  const Mesh mesh = box_tet_mesh({7, 7, 7}, {0, 0, 0}, {50, 50, 50});  // 2058 tets
  const Eigen::Index m = mesh.tets.rows();
  WoodburySolver solver(tet_adjacency_laplacian(mesh.tets));
  // Attachment-weight rows keep plain CG's iteration count (and the test's time) moderate.
  solver.prepare(realistic_marker_rows(45, mesh, 23, 10.0));
  const Eigen::VectorXd h = gaussian_matrix(6 * m, 1, 29);
  const WoodburySolution solution = solver.solve(h);
  EXPECT_LE(solution.relative_residual, 1e-10);
  const ConjugateGradientResult cg = conjugate_gradient(
      [&](const Eigen::VectorXd& v) { return solver.apply_hessian(v); }, h, 1e-10, 200000);
  std::printf("CG: %d iterations, %.3g s\n", cg.iterations, cg.seconds);
  ASSERT_TRUE(cg.converged);
  EXPECT_LT((solution.y - cg.y).norm(), 1e-6 * cg.y.norm());
}

TEST(WoodburySolver, RejectsBadInput) {
  const SmallFit fit;
  WoodburySolver solver(fit.scalar);
  EXPECT_THROW(solver.solve(Eigen::VectorXd::Ones(6 * fit.m)), std::logic_error);
  EXPECT_THROW(solver.prepare(Eigen::MatrixXd::Zero(3, 6 * fit.m - 1)), std::invalid_argument);
  Eigen::MatrixXd nan_rows = Eigen::MatrixXd::Zero(3, 6 * fit.m);
  nan_rows(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(solver.prepare(nan_rows), std::invalid_argument);
  solver.prepare(Eigen::MatrixXd::Zero(3, 6 * fit.m));
  EXPECT_THROW(solver.solve(Eigen::VectorXd::Ones(5)), std::invalid_argument);

  // Two separate boxes: the grounded Laplacian is singular.
  Mesh two = box_tet_mesh({1, 1, 1}, {0, 0, 0}, {1, 1, 1});
  Tetrahedra tets(12, 4);
  tets << two.tets, (two.tets.array() + 8).matrix();
  EXPECT_THROW(WoodburySolver(tet_adjacency_laplacian(tets)), std::invalid_argument);
}

}  // namespace
}  // namespace pf
