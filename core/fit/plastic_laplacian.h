#pragma once
// The plastic-strain Laplacian of the paper's Appendix A. Tets are adjacent when they share a
// face. Lsc (m x m) is the scalar tet-adjacency Laplacian (Eq. 29): diagonal = number of
// adjacent tets, -1 per adjacent pair. L (6m x 6m) applies Lsc to each of the 6 components of s
// with weight sqrt(2) on the off-diagonal entries s2, s3, s5 of Fp (0-based 1, 2, 4; Eq. 30).
// s is tet-major (s[6 t + k]), so L(6 i + k, 6 j + k) = w_k Lsc(i, j).
#include "core/types/mesh.h"

#include <Eigen/SparseCore>

#include <array>

namespace pf {

// w_k of Eq. 30.
std::array<double, 6> plastic_laplacian_weights();

Eigen::SparseMatrix<double> tet_adjacency_laplacian(const Tetrahedra& tets);

Eigen::SparseMatrix<double> plastic_strain_laplacian(const Eigen::SparseMatrix<double>& scalar);
Eigen::SparseMatrix<double> plastic_strain_laplacian(const Tetrahedra& tets);

// The orthonormal nullspace of L on a connected mesh (6m x 6): column k is 1/sqrt(m) in
// component k of every tet (the constant fields psi_k).
Eigen::MatrixXd plastic_laplacian_nullspace(int tet_count);

// Number of face-connected components of the tet mesh (L's nullspace has 6 per component).
int tet_connected_components(const Tetrahedra& tets);

}  // namespace pf
