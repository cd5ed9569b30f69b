#pragma once
// The gauge of an un-attached fit (paper §3.6, Eq. 17–20). Without attachments the elastic
// forces do not change under rigid motions, so K = ∂f/∂x has the 6-dimensional nullspace N of
// translations and infinitesimal rotations (Nullspace Lemma) and the equilibrium is unique only
// up to a rigid motion. The fit fixes it with 6 equations on a set D of material points
// (where the markers are), equal weights w = 1/|D|, template positions X_j and X̄ = Σ w X_j:
//   Eq. 19:  Σ w x_j − X̄ = t                                          (3 equations)
//   Eq. 20:  Polar(F) = R̄,  F = Σ w x_j (X_j − X̄)ᵀ  (F is linear in x; subtracting t in Eq. 20
//            changes nothing since Σ w (X_j − X̄) = 0), of rank 3: kept as the 3 equations
//            c(F) = axial(skew(R̄ᵀ Polar(F))) = 0 of core/numerics/polar_decomposition.
// Because the energy is invariant, the constrained equilibrium is any free equilibrium moved
// rigidly onto these equations (their multipliers vanish), and a linearized equilibrium
// K dx = b (b in the range of K) has exactly one solution with G dx = 0 (G = the constraints'
// 6 x 3n Jacobian): the bordered system [K Gᵀ; G 0][dx; λ] = [b; 0] of the Singular Lemma (ii),
// with G in place of Ψᵀ, whose λ is 0. From any solution y (e.g. one with 6 coordinates pinned
// to zero), dx = P y with the gauge projection P = I − N (G N)⁻¹ G.
#include "core/fem/plastic_strain.h"
#include "core/fem/tet_block_pattern.h"
#include "core/geometry/material_point.h"
#include "core/geometry/rigid_motion.h"
#include "core/types/mesh.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pf {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

// (R̄, t) of Eq. 19–20.
struct RigidFrame {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

class RigidGauge {
 public:
  // `points` is D, `rest` the template positions (3n) that give X_j. Throws
  // std::invalid_argument when D has fewer than 4 points or lies on one plane (to a thickness
  // of 1e-3 of its spread): such a set defines no rotation.
  RigidGauge(std::vector<MaterialPoint> points, const Tetrahedra& tets,
             const Eigen::VectorXd& rest);

  int point_count() const { return static_cast<int>(points_.size()); }
  Eigen::Vector3d centroid(const Eigen::VectorXd& x) const;    // Σ w x_j
  Eigen::Matrix3d covariance(const Eigen::VectorXd& x) const;  // F of Eq. 20
  // The frame that x satisfies: R̄ = Polar(F), t = Σ w x_j − X̄. Throws std::invalid_argument
  // (from polar_decomposition) when F is singular or a reflection.
  RigidFrame frame_of(const Eigen::VectorXd& x) const;

  // [Σ w x_j − X̄ − t; c(F)]: zero exactly when x is in the gauge of `frame`.
  Vector6d constraints(const Eigen::VectorXd& x, const RigidFrame& frame) const;
  // G = ∂constraints/∂x (6 x 3n): rows 0–2 W1, rows 3–5 ∂c/∂F : W2.
  SparseMatrixd constraint_jacobian(const Eigen::VectorXd& x, const RigidFrame& frame) const;

  // The rigid motion that takes x into the gauge of `frame` (constraints exactly zero):
  // rotation R̄ Polar(F)ᵀ, then the centroid onto X̄ + t.
  RigidMotion motion_into(const Eigen::VectorXd& x, const RigidFrame& frame) const;

  // The nullspace of K at an equilibrium x (3n x 6): translations and the infinitesimal
  // rotations about the centroid of D.
  Eigen::MatrixXd nullspace(const Eigen::VectorXd& x) const;

 private:
  std::vector<MaterialPoint> points_;
  Tetrahedra tets_;
  int dofs_ = 0;
  std::vector<Eigen::Vector3d> centered_rest_;  // X_j − X̄
  Eigen::Vector3d rest_centroid_ = Eigen::Vector3d::Zero();
};

// Throws std::invalid_argument (saying what `what` is) when the points are fewer than 4 or lie
// on one plane, to a thickness of 1e-3 of their spread.
void check_points_fix_rotation(const std::vector<Eigen::Vector3d>& points, const std::string& what);

// The gauge projection P = I − N (G N)⁻¹ G at one linearization: maps any solution of a
// linearized equilibrium to the one in the gauge (the bordered system's solution).
class GaugeProjection {
 public:
  // Throws std::invalid_argument when G N is singular (the constraints do not fix the
  // nullspace).
  GaugeProjection(SparseMatrixd constraint_jacobian, Eigen::MatrixXd nullspace);

  const SparseMatrixd& constraint_jacobian() const { return g_; }
  // P y.
  Eigen::VectorXd apply(const Eigen::VectorXd& y) const;
  // rows Y -> rows P Y = rows Y − (rows N) (G N)⁻¹ (G Y) in place, from G Y computed with the
  // same solutions Y (e.g. Z = R J).
  void correct_rows(const SparseMatrixd& rows, const Eigen::MatrixXd& g_y,
                    Eigen::MatrixXd& rows_y) const;

 private:
  SparseMatrixd g_;
  Eigen::MatrixXd n_;
  Matrix6d gn_inverse_;
};

}  // namespace pf
