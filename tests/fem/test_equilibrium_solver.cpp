// Static equilibrium under plastic strains: the template is its own equilibrium, a uniform
// plastic stretch with matching attachments gives the analytically stretched mesh, a free
// object's equilibrium has the six rigid motions in the nullspace of the exact K (and only
// there), warm starts converge in a few Newton steps, and failures are reported.
#include "core/fem/equilibrium_solver.h"
#include "core/fem/plastic_strain.h"
#include "core/fem/rigid_pin.h"
#include "fem_test_support.h"

#include <Eigen/Dense>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <stdexcept>

namespace pf {
namespace {

const StableNeoHookean kMaterial = StableNeoHookean::from_youngs_modulus(1.0, 0.45);

Mesh test_mesh() { return test::jittered_box_mesh({4, 3, 3}, {24.0, 15.0, 18.0}, 0.25, 21); }

// Translations and infinitesimal rotations about the centroid of x, as 3n-vectors.
Eigen::MatrixXd rigid_motions(const Eigen::VectorXd& x) {
  const Eigen::Index n = x.size() / 3;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (Eigen::Index v = 0; v < n; ++v) centroid += x.segment<3>(3 * v) / double(n);
  Eigen::MatrixXd psi = Eigen::MatrixXd::Zero(x.size(), 6);
  for (Eigen::Index v = 0; v < n; ++v)
    for (int i = 0; i < 3; ++i) {
      psi(3 * v + i, i) = 1.0;
      psi.block<3, 1>(3 * v, 3 + i) =
          Eigen::Vector3d::Unit(i).cross(x.segment<3>(3 * v) - centroid);
    }
  return psi;
}

// |K psi_i| / (|K| |psi_i|) per rigid motion.
Eigen::VectorXd rigid_motion_residuals(const SparseMatrixd& K, const Eigen::MatrixXd& psi) {
  const double norm = K.norm();
  Eigen::VectorXd r(psi.cols());
  for (Eigen::Index i = 0; i < psi.cols(); ++i)
    r(i) = (K * psi.col(i)).norm() / (norm * psi.col(i).norm());
  return r;
}

TEST(EquilibriumSolver, TemplateUnderIdentityStrainIsItsOwnEquilibrium) {
  const Mesh mesh = test_mesh();
  const ElasticModel model(mesh.vertices, mesh.tets, kMaterial);
  EquilibriumSolver solver(model, {}, three_two_one_pinned_coordinates(mesh.vertices));
  const Eigen::VectorXd s = identity_plastic_strains(model.tet_count());
  const Eigen::VectorXd rest = model.rest_positions();
  EXPECT_LT(solver.total_gradient(rest, s).cwiseAbs().maxCoeff(), 1e-14 * solver.force_scale());
  const EquilibriumResult result = solver.solve(s, rest);
  ASSERT_TRUE(result.converged) << result.reason;
  EXPECT_EQ(result.iterations, 0);
  EXPECT_EQ(result.x, rest);
}

TEST(EquilibriumSolver, UniformPlasticStretchWithMatchingAttachmentsGivesTheStretchedMesh) {
  const Mesh mesh = test_mesh();
  const ElasticModel model(mesh.vertices, mesh.tets, kMaterial);
  const Eigen::Matrix3d Fp = Eigen::Vector3d(1.5, 1.0, 1.0).asDiagonal();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  const Eigen::Vector3d t(4.0, -2.0, 7.0);
  const Eigen::VectorXd rest = model.rest_positions();
  Eigen::VectorXd expected(rest.size());
  for (int v = 0; v < model.vertex_count(); ++v)
    expected.segment<3>(3 * v) = R * Fp * rest.segment<3>(3 * v) + t;
  // Attachments at a few spread-out material points, targets where the stretched mesh has them.
  std::vector<AttachmentSpring> springs;
  for (const int tet : {0, 40, 100, 150, 200}) {
    AttachmentSpring spring;
    spring.point.tet = tet;
    spring.point.weights = Eigen::Vector4d(0.1, 0.2, 0.3, 0.4);
    spring.target = material_point_position(spring.point, mesh.tets, expected);
    spring.stiffness = 10.0;
    springs.push_back(spring);
  }
  EquilibriumSolver solver(model, springs);
  const EquilibriumResult result =
      solver.solve(uniform_plastic_strains(model.tet_count(), Fp), rest);
  ASSERT_TRUE(result.converged) << result.reason;
  EXPECT_LT((result.x - expected).cwiseAbs().maxCoeff(), 1e-6 * model.size());
}

struct FreeEquilibrium : ::testing::Test {
  Mesh mesh = test_mesh();
  ElasticModel model{mesh.vertices, mesh.tets, kMaterial};
  Eigen::VectorXd s = test::smooth_plastic_strains(mesh, 0.5);
  EquilibriumSolver solver{model, {}, three_two_one_pinned_coordinates(mesh.vertices)};
  EquilibriumResult result = solver.solve(s, model.rest_positions());
};

TEST_F(FreeEquilibrium, ConvergesWithZeroReactionAtThePins) {
  ASSERT_TRUE(result.converged) << result.reason;
  EXPECT_GT(result.iterations, 2);
  EXPECT_LE(result.relative_residual(), 1e-10);
  // The pins only fix the rigid motion: the full gradient, pinned coordinates included, is zero.
  EXPECT_LT(solver.total_gradient(result.x, s).cwiseAbs().maxCoeff(), 1e-9 * solver.force_scale());
  EXPECT_FALSE(model.has_inverted_tet(result.x));
}

TEST_F(FreeEquilibrium, RigidMotionsSpanTheNullspaceOfTheExactHessianOnlyAtEquilibrium) {
  ASSERT_TRUE(result.converged) << result.reason;
  const SparseMatrixd K = model.hessian(result.x, s, HessianKind::exact);
  const Eigen::VectorXd at_equilibrium = rigid_motion_residuals(K, rigid_motions(result.x));
  EXPECT_LT(at_equilibrium.maxCoeff(), 1e-9) << at_equilibrium.transpose();
  // Exactly six: the seventh eigenvalue is clearly positive.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen{Eigen::MatrixXd(K)};
  const double largest = eigen.eigenvalues().maxCoeff();
  EXPECT_LT(eigen.eigenvalues().head(6).cwiseAbs().maxCoeff(), 1e-9 * largest);
  EXPECT_GT(eigen.eigenvalues()(6), 1e-5 * largest);
  // Away from equilibrium (the template shape under the same strain) rotations leave it.
  const Eigen::VectorXd rest = model.rest_positions();
  const Eigen::VectorXd away =
      rigid_motion_residuals(model.hessian(rest, s, HessianKind::exact), rigid_motions(rest));
  EXPECT_LT(away.head(3).maxCoeff(), 1e-12) << away.transpose();
  EXPECT_GT(away.tail(3).minCoeff(), 1e-4) << away.transpose();
}

TEST_F(FreeEquilibrium, WarmStartAfterASmallStrainChangeNeedsFewNewtonSteps) {
  ASSERT_TRUE(result.converged) << result.reason;
  const Eigen::VectorXd changed = s + 0.01 * test::smooth_plastic_strains(mesh, 1.0);
  const EquilibriumResult warm = solver.solve(changed, result.x);
  ASSERT_TRUE(warm.converged) << warm.reason;
  EXPECT_LE(warm.iterations, 5);
}

TEST(EquilibriumSolver, WarmStartOfAnAttachedObjectAgreesWithAColdStart) {
  const Mesh mesh = test_mesh();
  const ElasticModel model(mesh.vertices, mesh.tets, kMaterial);
  // Both ends attached where they are in the template, the plastic strain stretches between.
  std::vector<AttachmentSpring> springs;
  for (int t = 0; t < model.tet_count(); ++t) {
    const double x = mesh.vertices(mesh.tets(t, 0), 0);
    if (x > 1e-9 && x < 24.0 - 1e-9) continue;
    AttachmentSpring spring;
    spring.point.tet = t;
    spring.point.weights = Eigen::Vector4d::Constant(0.25);
    spring.target = material_point_position(spring.point, mesh.tets, model.rest_positions());
    spring.stiffness = 10.0;
    springs.push_back(spring);
  }
  EquilibriumSolver solver(model, springs);
  const Eigen::VectorXd s = test::smooth_plastic_strains(mesh, 0.5);
  const EquilibriumResult first = solver.solve(s, model.rest_positions());
  ASSERT_TRUE(first.converged) << first.reason;
  const Eigen::VectorXd changed = s + 0.01 * test::smooth_plastic_strains(mesh, 1.0);
  const EquilibriumResult warm = solver.solve(changed, first.x);
  ASSERT_TRUE(warm.converged) << warm.reason;
  EXPECT_LE(warm.iterations, 4);
  const EquilibriumResult cold = solver.solve(changed, model.rest_positions());
  ASSERT_TRUE(cold.converged) << cold.reason;
  EXPECT_GT(cold.iterations, warm.iterations);
  EXPECT_LT((warm.x - cold.x).cwiseAbs().maxCoeff(), 1e-8 * model.size());
}

TEST(EquilibriumSolver, ChordStepsNearTheSolutionReachTheSameEquilibriumWithFewerFactorizations) {
  const Mesh mesh = test_mesh();
  const ElasticModel model(mesh.vertices, mesh.tets, kMaterial);
  const Eigen::VectorXd s = test::smooth_plastic_strains(mesh, 0.3);
  EquilibriumSettings newton;
  newton.reuse_factorization_below = 0.0;
  EquilibriumSolver with_chords(model, {}, three_two_one_pinned_coordinates(mesh.vertices));
  EquilibriumSolver newton_only(model, {}, three_two_one_pinned_coordinates(mesh.vertices), newton);
  const EquilibriumResult chords = with_chords.solve(s, model.rest_positions());
  const EquilibriumResult plain = newton_only.solve(s, model.rest_positions());
  ASSERT_TRUE(chords.converged) << chords.reason;
  ASSERT_TRUE(plain.converged) << plain.reason;
  EXPECT_EQ(plain.chord_iterations, 0);
  EXPECT_GT(chords.chord_iterations, 0);
  EXPECT_LT(chords.iterations - chords.chord_iterations, plain.iterations);
  EXPECT_LE(chords.relative_residual(), 1e-10);
  EXPECT_LT((chords.x - plain.x).cwiseAbs().maxCoeff(), 1e-8 * model.size());
}

TEST(EquilibriumSolver, LargePlasticStrainFromTheTemplateConverges) {
  const Mesh mesh = test_mesh();
  const ElasticModel model(mesh.vertices, mesh.tets, kMaterial);
  EquilibriumSolver solver(model, {}, three_two_one_pinned_coordinates(mesh.vertices));
  const Eigen::VectorXd s = test::smooth_plastic_strains(mesh, 1.5);
  const EquilibriumResult result = solver.solve(s, model.rest_positions());
  ASSERT_TRUE(result.converged) << result.reason;
  EXPECT_GT(result.projected_iterations, 0);
  EXPECT_FALSE(model.has_inverted_tet(result.x));
}

TEST(EquilibriumSolver, ReportsAnInvertedStartAndRejectsBadStrains) {
  const Mesh mesh = test_mesh();
  const ElasticModel model(mesh.vertices, mesh.tets, kMaterial);
  EquilibriumSolver solver(model, {}, three_two_one_pinned_coordinates(mesh.vertices));
  Eigen::VectorXd s = identity_plastic_strains(model.tet_count());
  Eigen::VectorXd x = model.rest_positions();
  x.segment<3>(3 * mesh.tets(9, 0)) = x.segment<3>(3 * mesh.tets(9, 1));
  const EquilibriumResult result = solver.solve(s, x);
  EXPECT_FALSE(result.converged);
  EXPECT_NE(result.reason.find("inverted"), std::string::npos) << result.reason;
  EXPECT_NE(result.reason.find("9"), std::string::npos) << result.reason;
  s.segment<6>(6 * 4) << 1, 2, 0, 1, 0, 1;  // det Fp < 0
  try {
    solver.solve(s, model.rest_positions());
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("tets 4"), std::string::npos) << error.what();
  }
}

TEST(EquilibriumSolver, HitsTheIterationCapWithAClearReason) {
  const Mesh mesh = test_mesh();
  const ElasticModel model(mesh.vertices, mesh.tets, kMaterial);
  EquilibriumSettings settings;
  settings.max_iterations = 1;
  EquilibriumSolver solver(model, {}, three_two_one_pinned_coordinates(mesh.vertices), settings);
  const EquilibriumResult result =
      solver.solve(test::smooth_plastic_strains(mesh, 1.0), model.rest_positions());
  EXPECT_FALSE(result.converged);
  EXPECT_EQ(result.iterations, 1);
  EXPECT_NE(result.reason.find("iteration cap"), std::string::npos) << result.reason;
}

}  // namespace
}  // namespace pf
