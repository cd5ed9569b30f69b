#pragma once
// Zero-rest-length springs that pull material points to fixed targets (paper Appendix F):
//   E_a(x) = 1/2 sum_k c_k |A_k x + b_k|^2,  A_k x = sum_a w_ka x_(tet_k, a),  b_k = -y_k.
// The same form serves attachments, landmarks and (with frozen weights) ICP markers. The
// Hessian sum_k c_k A_k^T A_k is constant and couples only vertices of one tet, so it fits the
// elastic stiffness pattern.
#include "core/fem/tet_block_pattern.h"
#include "core/geometry/material_point.h"
#include "core/types/mesh.h"

#include <Eigen/Core>

#include <vector>

namespace pf {

struct AttachmentSpring {
  MaterialPoint point;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // y_k, mm
  double stiffness = 0.0;                            // c_k, energy per mm^2
};

// Throws std::invalid_argument when a spring's tet is out of range, its stiffness is negative
// or its weights or target are not finite.
void validate_springs(const std::vector<AttachmentSpring>& springs, const Tetrahedra& tets);

double spring_energy(const std::vector<AttachmentSpring>& springs, const Tetrahedra& tets,
                     const Eigen::VectorXd& x);

// Adds dE_a/dx (the paper's f_a) to `gradient`.
void add_spring_gradient(const std::vector<AttachmentSpring>& springs, const Tetrahedra& tets,
                         const Eigen::VectorXd& x, Eigen::VectorXd& gradient);

// Adds the constant Hessian sum_k c_k A_k^T A_k to `hessian`, whose pattern must contain the
// 12 x 12 blocks of the springs' tets (e.g. the elastic model's stiffness pattern).
void add_spring_hessian(const std::vector<AttachmentSpring>& springs, const Tetrahedra& tets,
                        SparseMatrixd& hessian);

}  // namespace pf
