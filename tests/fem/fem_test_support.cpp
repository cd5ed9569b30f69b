#include "fem_test_support.h"

#include <Eigen/Dense>

#include "core/fem/plastic_strain.h"
#include "core/meshing/box_tet_mesh.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>

namespace pf::test {

Mesh jittered_box_mesh(const Eigen::Vector3i& cells, const Eigen::Vector3d& extent, double jitter,
                       unsigned seed) {
  Mesh mesh = box_tet_mesh(cells, Eigen::Vector3d::Zero(), extent);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const Eigen::Vector3d cell = extent.cwiseQuotient(cells.cast<double>());
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
    const Eigen::Vector3d p = mesh.vertices.row(v).transpose();
    for (int i = 0; i < 3; ++i) {
      const bool interior = p(i) > 1e-9 && p(i) < extent(i) - 1e-9;
      if (interior) mesh.vertices(v, i) += jitter * cell(i) * uniform(rng);
    }
  }
  return mesh;
}

Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::Matrix3d A;
  for (int i = 0; i < 9; ++i) A(i) = normal(rng);
  Eigen::Matrix3d Q = Eigen::HouseholderQR<Eigen::Matrix3d>(A).householderQ();
  if (Q.determinant() < 0.0) Q.col(0) = -Q.col(0);
  return Q;
}

Eigen::Matrix3d random_spd(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> uniform(-spread, spread);
  const Eigen::Matrix3d Q = random_rotation(rng);
  const Eigen::Vector3d stretches(std::exp(uniform(rng)), std::exp(uniform(rng)),
                                  std::exp(uniform(rng)));
  return Q * stretches.asDiagonal() * Q.transpose();
}

Eigen::VectorXd smooth_plastic_strains(const Mesh& mesh, double amplitude) {
  const Eigen::Vector3d lower = mesh.vertices.colwise().minCoeff().transpose();
  const Eigen::Vector3d extent = mesh.vertices.colwise().maxCoeff().transpose() - lower;
  Eigen::VectorXd s(6 * mesh.tets.rows());
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int a = 0; a < 4; ++a) c += 0.25 * mesh.vertices.row(mesh.tets(t, a)).transpose();
    const Eigen::Vector3d u = (c - lower).cwiseQuotient(extent);
    Vector6d st;
    st << 1.0 + amplitude * u.x(), 0.3 * amplitude * std::sin(3.0 * u.y()), 0.2 * amplitude * u.z(),
        1.0 - 0.5 * amplitude * u.y() * u.x(), 0.25 * amplitude * std::cos(2.0 * u.x()),
        1.0 + 0.7 * amplitude * u.z() * u.z();
    s.segment<6>(6 * t) = st;
  }
  return s;
}

Eigen::MatrixXd central_difference_jacobian(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& x,
    double step) {
  const Eigen::Index rows = f(x).size();
  Eigen::MatrixXd J(rows, x.size());
  Eigen::VectorXd probe = x;
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    probe(j) = x(j) + step;
    const Eigen::VectorXd plus = f(probe);
    probe(j) = x(j) - step;
    const Eigen::VectorXd minus = f(probe);
    probe(j) = x(j);
    J.col(j) = (plus - minus) / (2.0 * step);
  }
  return J;
}

double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double floor) {
  return (a - b).norm() / std::max(b.norm(), floor);
}

}  // namespace pf::test
