#pragma once
// A rigid motion p -> rotation p + translation of a whole shape, and its weighted least-squares
// fit to point correspondences (Kabsch): the closed-form (R, t) step of the block-coordinate
// descent of un-attached fits (paper §3.6).
#include <Eigen/Core>

#include <vector>

namespace pf {

struct RigidMotion {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d apply(const Eigen::Vector3d& p) const;
  // Every vertex of a 3n vertex-major position vector.
  Eigen::VectorXd apply(const Eigen::VectorXd& x) const;
  // The rotation angle in radians.
  double angle() const;
  // p -> rotationᵀ (p − translation).
  RigidMotion inverse() const;
  // This motion after `first`: p -> apply(first.apply(p)).
  RigidMotion after(const RigidMotion& first) const;
};

// The proper rigid motion minimising sum_i w_i |M(from_i) - to_i|^2. Throws
// std::invalid_argument for different counts, non-finite or negative input, or zero total
// weight. Points that do not fix a rotation (fewer than 3, collinear) give one of the
// minimising rotations.
RigidMotion best_rigid_motion(const std::vector<Eigen::Vector3d>& from,
                              const std::vector<Eigen::Vector3d>& to,
                              const std::vector<double>& weights);

}  // namespace pf
