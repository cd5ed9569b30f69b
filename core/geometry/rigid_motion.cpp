#include "core/geometry/rigid_motion.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>
#include <stdexcept>

namespace pf {

Eigen::Vector3d RigidMotion::apply(const Eigen::Vector3d& p) const {
  return rotation * p + translation;
}

Eigen::VectorXd RigidMotion::apply(const Eigen::VectorXd& x) const {
  Eigen::VectorXd moved(x.size());
  for (Eigen::Index v = 0; v < x.size() / 3; ++v)
    moved.segment<3>(3 * v) = rotation * x.segment<3>(3 * v) + translation;
  return moved;
}

double RigidMotion::angle() const { return Eigen::AngleAxisd(rotation).angle(); }

RigidMotion RigidMotion::inverse() const {
  return {rotation.transpose(), -(rotation.transpose() * translation)};
}

RigidMotion RigidMotion::after(const RigidMotion& first) const {
  return {rotation * first.rotation, rotation * first.translation + translation};
}

RigidMotion best_rigid_motion(const std::vector<Eigen::Vector3d>& from,
                              const std::vector<Eigen::Vector3d>& to,
                              const std::vector<double>& weights) {
  if (from.size() != to.size() || from.size() != weights.size())
    throw std::invalid_argument("best_rigid_motion: " + std::to_string(from.size()) + " points, " +
                                std::to_string(to.size()) + " targets and " +
                                std::to_string(weights.size()) + " weights");
  double total = 0.0;
  Eigen::Vector3d from_mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d to_mean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    if (!from[i].allFinite() || !to[i].allFinite() || !std::isfinite(weights[i]) ||
        weights[i] < 0.0)
      throw std::invalid_argument("best_rigid_motion: a point or weight is not finite or < 0");
    total += weights[i];
    from_mean += weights[i] * from[i];
    to_mean += weights[i] * to[i];
  }
  if (!(total > 0.0)) throw std::invalid_argument("best_rigid_motion: no weight");
  from_mean /= total;
  to_mean /= total;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i)
    covariance += weights[i] * (to[i] - to_mean) * (from[i] - from_mean).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Vector3d signs(1.0, 1.0, 1.0);
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0) signs(2) = -1.0;
  RigidMotion motion;
  motion.rotation = svd.matrixU() * signs.asDiagonal() * svd.matrixV().transpose();
  motion.translation = to_mean - motion.rotation * from_mean;
  return motion;
}

}  // namespace pf
