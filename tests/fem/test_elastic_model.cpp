// The assembled elastic model of a small jittered box mesh: energy, gradient, Hessian and
// plastic derivative against central differences, with a non-uniform plastic strain and a
// deformed shape far from rest; the fixed patterns reproduce a plain triplet assembly.
#include "core/fem/elastic_model.h"
#include "core/fem/plastic_strain.h"
#include "fem_test_support.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace pf {
namespace {

struct AssembledCase {
  Mesh mesh = test::jittered_box_mesh({3, 2, 2}, {30.0, 20.0, 24.0}, 0.2, 3);
  ElasticModel model{mesh.vertices, mesh.tets, StableNeoHookean::from_youngs_modulus(1.0, 0.45)};
  Eigen::VectorXd s = test::smooth_plastic_strains(mesh, 0.4);
  Eigen::VectorXd x;

  AssembledCase() {
    // A smooth bend and twist of the template: large deformation, no inverted tet.
    x = model.rest_positions();
    for (int v = 0; v < model.vertex_count(); ++v) {
      const Eigen::Vector3d p = x.segment<3>(3 * v);
      const double angle = 0.02 * p.x();
      x.segment<3>(3 * v) =
          Eigen::Vector3d(p.x() * 1.1, p.y() * std::cos(angle) - p.z() * std::sin(angle),
                          p.y() * std::sin(angle) + p.z() * std::cos(angle) + 0.01 * p.x() * p.x());
    }
  }
};

TEST(ElasticModel, MeshIsSmallButNotTrivial) {
  const AssembledCase c;
  EXPECT_EQ(c.model.tet_count(), 72);
  EXPECT_FALSE(c.model.has_inverted_tet(c.x));
}

TEST(ElasticModel, GradientIsTheEnergyDerivative) {
  const AssembledCase c;
  const auto energy = [&](const Eigen::VectorXd& x) {
    return Eigen::VectorXd::Constant(1, c.model.energy(x, c.s));
  };
  const Eigen::MatrixXd fd = test::central_difference_jacobian(energy, c.x, 1e-5);
  EXPECT_LT(test::relative_error(c.model.gradient(c.x, c.s), fd.transpose()), 1e-6);
}

TEST(ElasticModel, HessianIsTheGradientDerivative) {
  const AssembledCase c;
  const auto gradient = [&](const Eigen::VectorXd& x) { return c.model.gradient(x, c.s); };
  const Eigen::MatrixXd fd = test::central_difference_jacobian(gradient, c.x, 1e-5);
  const Eigen::MatrixXd K = Eigen::MatrixXd(c.model.hessian(c.x, c.s, HessianKind::exact));
  EXPECT_LT(test::relative_error(K, fd), 1e-6);
}

TEST(ElasticModel, PlasticDerivativeIsTheGradientDerivativeInS) {
  const AssembledCase c;
  const auto gradient = [&](const Eigen::VectorXd& s) { return c.model.gradient(c.x, s); };
  const Eigen::MatrixXd fd = test::central_difference_jacobian(gradient, c.s, 1e-6);
  const Eigen::MatrixXd D = Eigen::MatrixXd(c.model.gradient_plastic_derivative(c.x, c.s));
  EXPECT_EQ(D.rows(), 3 * c.model.vertex_count());
  EXPECT_EQ(D.cols(), 6 * c.model.tet_count());
  EXPECT_LT(test::relative_error(D, fd), 1e-6);
}

TEST(ElasticModel, ReassemblyKeepsThePatternAndMatchesTripletAssembly) {
  const AssembledCase c;
  SparseMatrixd K = c.model.hessian_pattern();
  c.model.assemble_hessian(c.x, c.s, HessianKind::projected, K);
  const Eigen::Index nonzeros = K.nonZeros();
  c.model.assemble_hessian(c.model.rest_positions(), c.s, HessianKind::projected, K);
  c.model.assemble_hessian(c.x, c.s, HessianKind::projected, K);
  EXPECT_EQ(K.nonZeros(), nonzeros);
  std::vector<Eigen::Triplet<double>> triplets;
  const Eigen::VectorXd& x = c.x;
  for (int t = 0; t < c.model.tet_count(); ++t) {
    TetPositions p;
    for (int a = 0; a < 4; ++a) p.col(a) = x.segment<3>(3 * c.mesh.tets(t, a));
    const TetRestShape rest = tet_rest_shape([&] {
      TetPositions X;
      for (int a = 0; a < 4; ++a) X.col(a) = c.mesh.vertices.row(c.mesh.tets(t, a)).transpose();
      return X;
    }());
    const Matrix12d Ke = tet_energy_hessian(c.model.material(), rest, p, c.s.segment<6>(6 * t),
                                            HessianKind::projected);
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            triplets.emplace_back(3 * c.mesh.tets(t, a) + i, 3 * c.mesh.tets(t, b) + j,
                                  Ke(3 * a + i, 3 * b + j));
  }
  SparseMatrixd reference(K.rows(), K.cols());
  reference.setFromTriplets(triplets.begin(), triplets.end());
  EXPECT_LT((Eigen::MatrixXd(K) - Eigen::MatrixXd(reference)).norm(),
            1e-13 * Eigen::MatrixXd(reference).norm());
}

TEST(ElasticModel, TemplateUnderIdentityStrainIsForceFree) {
  const AssembledCase c;
  const Eigen::VectorXd s = identity_plastic_strains(c.model.tet_count());
  const Eigen::VectorXd g = c.model.gradient(c.model.rest_positions(), s);
  // Forces scale as E * (edge length)^2 ~ 100 here: round-off only.
  EXPECT_LT(g.cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ElasticModel, ReportsInvertedShapesAndBadStrains) {
  const AssembledCase c;
  Eigen::VectorXd x = c.model.rest_positions();
  const int t = 5;
  x.segment<3>(3 * c.mesh.tets(t, 0)) = x.segment<3>(3 * c.mesh.tets(t, 1));  // collapse tet 5
  EXPECT_TRUE(c.model.has_inverted_tet(x));
  const std::vector<int> inverted = c.model.inverted_tets(x);
  EXPECT_NE(std::find(inverted.begin(), inverted.end(), t), inverted.end());
  Eigen::VectorXd s = identity_plastic_strains(c.model.tet_count());
  s(6 * 7) = -1.0;
  EXPECT_EQ(c.model.non_positive_plastic_strains(s), std::vector<int>{7});
  EXPECT_THROW(c.model.energy(x.head(9), s), std::invalid_argument);
}

}  // namespace
}  // namespace pf
