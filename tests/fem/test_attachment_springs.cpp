// Attachment springs on material points: position, gradient and Hessian against central
// differences, and clear errors for springs that point outside the mesh.
#include "core/fem/attachment_springs.h"
#include "core/fem/elastic_model.h"
#include "fem_test_support.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace pf {
namespace {

struct SpringCase {
  Mesh mesh = test::jittered_box_mesh({2, 2, 2}, {10.0, 12.0, 8.0}, 0.2, 5);
  std::vector<AttachmentSpring> springs;
  Eigen::VectorXd x;

  SpringCase() {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (int k = 0; k < 7; ++k) {
      AttachmentSpring spring;
      spring.point.tet = (5 * k + 3) % static_cast<int>(mesh.tets.rows());
      Eigen::Vector4d w(uniform(rng), uniform(rng), uniform(rng), uniform(rng));
      spring.point.weights = w / w.sum();
      spring.target = Eigen::Vector3d(10 * uniform(rng), 12 * uniform(rng), 8 * uniform(rng));
      spring.stiffness = 0.5 + 10.0 * uniform(rng);
      springs.push_back(spring);
    }
    x = Eigen::Map<const Eigen::VectorXd>(mesh.vertices.data(), mesh.vertices.size());
    for (Eigen::Index i = 0; i < x.size(); ++i) x(i) += 0.7 * std::sin(1.3 * i);
  }
};

TEST(AttachmentSprings, MaterialPointFollowsItsTet) {
  const SpringCase c;
  const AttachmentSpring& spring = c.springs.front();
  Eigen::Vector3d expected = Eigen::Vector3d::Zero();
  for (int a = 0; a < 4; ++a)
    expected += spring.point.weights(a) * c.x.segment<3>(3 * c.mesh.tets(spring.point.tet, a));
  EXPECT_LT((material_point_position(spring.point, c.mesh.tets, c.x) - expected).norm(), 1e-12);
}

TEST(AttachmentSprings, GradientIsTheEnergyDerivative) {
  const SpringCase c;
  const auto energy = [&](const Eigen::VectorXd& x) {
    return Eigen::VectorXd::Constant(1, spring_energy(c.springs, c.mesh.tets, x));
  };
  Eigen::VectorXd g = Eigen::VectorXd::Zero(c.x.size());
  add_spring_gradient(c.springs, c.mesh.tets, c.x, g);
  const Eigen::MatrixXd fd = test::central_difference_jacobian(energy, c.x, 1e-5);
  EXPECT_LT(test::relative_error(g, fd.transpose()), 1e-8);
}

TEST(AttachmentSprings, HessianIsTheGradientDerivativeAndFitsTheStiffnessPattern) {
  const SpringCase c;
  const ElasticModel model(c.mesh.vertices, c.mesh.tets,
                           StableNeoHookean::from_youngs_modulus(1.0, 0.3));
  SparseMatrixd H = model.hessian_pattern();
  add_spring_hessian(c.springs, c.mesh.tets, H);
  EXPECT_EQ(H.nonZeros(), model.hessian_pattern().nonZeros());
  const auto gradient = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(x.size());
    add_spring_gradient(c.springs, c.mesh.tets, x, g);
    return g;
  };
  const Eigen::MatrixXd fd = test::central_difference_jacobian(gradient, c.x, 1e-5);
  EXPECT_LT(test::relative_error(Eigen::MatrixXd(H), fd), 1e-8);
}

TEST(AttachmentSprings, RejectsSpringsOutsideTheMesh) {
  SpringCase c;
  c.springs[2].point.tet = 1000;
  try {
    validate_springs(c.springs, c.mesh.tets);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("spring 2"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("1000"), std::string::npos) << error.what();
  }
  c.springs[2].point.tet = 0;
  c.springs[3].stiffness = -1.0;
  EXPECT_THROW(validate_springs(c.springs, c.mesh.tets), std::invalid_argument);
}

}  // namespace
}  // namespace pf
