#include "core/fit/marker_frame.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

namespace pf {

RigidMotion principal_frame(const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) throw std::invalid_argument("principal_frame: no points");
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite()) throw std::invalid_argument("principal_frame: a point is not finite");
    centroid += p;
  }
  centroid /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) covariance += (p - centroid) * (p - centroid).transpose();
  // Eigenvalues ascending: columns 2 and 1 are the best-defined axes; column 0 completes a
  // proper rotation.
  Eigen::Matrix3d axes = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors();
  for (const int a : {2, 1}) {
    double third_moment = 0.0;
    for (const Eigen::Vector3d& p : points)
      third_moment += std::pow(axes.col(a).dot(p - centroid), 3);
    if (third_moment < 0.0) axes.col(a) = -axes.col(a);
  }
  axes.col(0) = axes.col(1).cross(axes.col(2));
  return {axes, centroid};
}

Eigen::Vector3d snapped_to_marker_grid(const Eigen::Vector3d& p) {
  return (p / kMarkerFrameGrid).array().round().matrix() * kMarkerFrameGrid;
}

}  // namespace pf
