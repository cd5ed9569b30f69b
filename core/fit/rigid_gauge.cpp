#include "core/fit/rigid_gauge.h"

#include "core/numerics/polar_decomposition.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <stdexcept>
#include <string>

namespace pf {
namespace {

// Below this ratio of thickness to spread a marker set counts as lying on one plane.
constexpr double kMinRelativeThickness = 1e-3;

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

}  // namespace

void check_points_fix_rotation(const std::vector<Eigen::Vector3d>& points,
                               const std::string& what) {
  if (points.size() < 4)
    throw std::invalid_argument(
        "un-attached fit: " + what + " are " + std::to_string(points.size()) +
        " points: too few to fix the rotation of a template without attachments; give at least "
        "4 landmarks or ICP markers that are not on one plane, or attachments");
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) spread += (p - mean) * (p - mean).transpose();
  spread /= static_cast<double>(points.size());
  const Eigen::Vector3d extent = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(spread)
                                     .eigenvalues()
                                     .cwiseMax(0.0)
                                     .cwiseSqrt();
  if (!(extent(0) > kMinRelativeThickness * extent(2)))
    throw std::invalid_argument(
        "un-attached fit: " + what + " (" + std::to_string(points.size()) +
        ") lie on one plane (RMS thickness " + std::to_string(extent(0)) +
        " mm across a spread of " + std::to_string(extent(2)) +
        " mm): they cannot fix the rotation of a template without attachments; add markers off "
        "that plane, or attachments");
}

RigidGauge::RigidGauge(std::vector<MaterialPoint> points, const Tetrahedra& tets,
                       const Eigen::VectorXd& rest)
    : points_(std::move(points)), tets_(tets), dofs_(static_cast<int>(rest.size())) {
  std::vector<Eigen::Vector3d> rest_points;
  for (const MaterialPoint& p : points_)
    rest_points.push_back(material_point_position(p, tets_, rest));
  check_points_fix_rotation(rest_points,
                            "the template's points under the landmarks and ICP markers");
  for (const Eigen::Vector3d& p : rest_points) rest_centroid_ += p;
  rest_centroid_ /= static_cast<double>(rest_points.size());
  for (const Eigen::Vector3d& p : rest_points) centered_rest_.push_back(p - rest_centroid_);
}

Eigen::Vector3d RigidGauge::centroid(const Eigen::VectorXd& x) const {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const MaterialPoint& p : points_) c += material_point_position(p, tets_, x);
  return c / static_cast<double>(points_.size());
}

Eigen::Matrix3d RigidGauge::covariance(const Eigen::VectorXd& x) const {
  Eigen::Matrix3d F = Eigen::Matrix3d::Zero();
  for (std::size_t j = 0; j < points_.size(); ++j)
    F += material_point_position(points_[j], tets_, x) * centered_rest_[j].transpose();
  return F / static_cast<double>(points_.size());
}

RigidFrame RigidGauge::frame_of(const Eigen::VectorXd& x) const {
  return {polar_decomposition(covariance(x)).R, centroid(x) - rest_centroid_};
}

Vector6d RigidGauge::constraints(const Eigen::VectorXd& x, const RigidFrame& frame) const {
  Vector6d g;
  g.head<3>() = centroid(x) - rest_centroid_ - frame.translation;
  g.tail<3>() = polar_rotation_constraint(covariance(x), frame.rotation).value;
  return g;
}

SparseMatrixd RigidGauge::constraint_jacobian(const Eigen::VectorXd& x,
                                              const RigidFrame& frame) const {
  const PolarRotationConstraint c = polar_rotation_constraint(covariance(x), frame.rotation);
  const double w = 1.0 / static_cast<double>(points_.size());
  std::vector<Eigen::Triplet<double>> triplets;
  for (std::size_t j = 0; j < points_.size(); ++j) {
    const MaterialPoint& p = points_[j];
    // ∂F(r, col)/∂x_j(r) = w X̃_j(col), so ∂c/∂x_j(r) = w Σ_col ∂c/∂F(r, col) X̃_j(col).
    Eigen::Matrix3d dc_dxj;  // (k, r)
    for (int r = 0; r < 3; ++r)
      dc_dxj.col(r) = w * c.jacobian.middleCols<3>(polar_entry_index(r, 0)) * centered_rest_[j];
    for (int a = 0; a < 4; ++a) {
      const int v = tets_(p.tet, a);
      const double b = p.weights(a);
      for (int r = 0; r < 3; ++r) {
        triplets.emplace_back(r, 3 * v + r, w * b);
        for (int k = 0; k < 3; ++k) triplets.emplace_back(3 + k, 3 * v + r, b * dc_dxj(k, r));
      }
    }
  }
  SparseMatrixd G(6, dofs_);
  G.setFromTriplets(triplets.begin(), triplets.end());
  return G;
}

RigidMotion RigidGauge::motion_into(const Eigen::VectorXd& x, const RigidFrame& frame) const {
  RigidMotion m;
  m.rotation = frame.rotation * polar_decomposition(covariance(x)).R.transpose();
  m.translation = rest_centroid_ + frame.translation - m.rotation * centroid(x);
  return m;
}

Eigen::MatrixXd RigidGauge::nullspace(const Eigen::VectorXd& x) const {
  const Eigen::Vector3d c = centroid(x);
  Eigen::MatrixXd n(x.size(), 6);
  for (Eigen::Index v = 0; v < x.size() / 3; ++v) {
    n.block<3, 3>(3 * v, 0).setIdentity();
    // Column 3 + i: e_i × (x_v − c) = −[x_v − c]× e_i.
    n.block<3, 3>(3 * v, 3) = -cross_matrix(x.segment<3>(3 * v) - c);
  }
  return n;
}

GaugeProjection::GaugeProjection(SparseMatrixd constraint_jacobian, Eigen::MatrixXd nullspace)
    : g_(std::move(constraint_jacobian)), n_(std::move(nullspace)) {
  const Matrix6d gn = g_ * n_;
  const Eigen::FullPivLU<Matrix6d> lu(gn);
  if (!lu.isInvertible() || !(std::abs(lu.rcond()) > 1e-12))
    throw std::invalid_argument(
        "un-attached fit: the centroid and rotation constraints do not fix the rigid motions");
  gn_inverse_ = lu.inverse();
}

Eigen::VectorXd GaugeProjection::apply(const Eigen::VectorXd& y) const {
  return y - n_ * (gn_inverse_ * (g_ * y));
}

void GaugeProjection::correct_rows(const SparseMatrixd& rows, const Eigen::MatrixXd& g_y,
                                   Eigen::MatrixXd& rows_y) const {
  const Eigen::MatrixXd rows_n = rows * n_;
  rows_y.noalias() -= (rows_n * gn_inverse_) * g_y;
}

}  // namespace pf
