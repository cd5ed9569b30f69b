#pragma once
// The paper's symmetric plastic deformation gradient of one tet (Eq. 2):
//   Fp = [s1 s2 s3; s2 s4 s5; s3 s5 s6],
// stored 0-based as s(0..5). A whole mesh keeps s tet-major: s[6 t + k] is component k of tet t
// (one row of 6 per tet, like the "s" cell array of pf::Mesh).
#include <Eigen/Core>

namespace pf {

using Vector6d = Eigen::Matrix<double, 6, 1>;

Eigen::Matrix3d plastic_strain_matrix(const Vector6d& s);

// dFp/ds_k: the constant symmetric basis matrix of component k (0-based).
Eigen::Matrix3d plastic_strain_basis(int k);

// s of the identity Fp = I for every one of `tet_count` tets (the template itself).
Eigen::VectorXd identity_plastic_strains(int tet_count);

// The same Fp for every tet.
Eigen::VectorXd uniform_plastic_strains(int tet_count, const Eigen::Matrix3d& Fp);

}  // namespace pf
