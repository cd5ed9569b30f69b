#pragma once
// The discrete Laplace-Beltrami operator of a triangle surface (cotangent weights, Pinkall &
// Polthier 1993) and its lumped mass: the smoothness energies of the classical deformations.
#include "core/types/mesh.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace pf::baselines {

// L with L_ij = -(cot a_ij + cot b_ij) / 2 for an edge ij (a, b: the angles opposite it) and
// L_ii = -sum_j L_ij: symmetric positive semi-definite, u^T L u = the Dirichlet energy
// integral |grad u|^2 of the piecewise-linear u, constants in its null space.
Eigen::SparseMatrix<double> cotangent_laplacian(const Vertices& vertices,
                                                const Triangles& triangles);

// A third of the area of the triangles around each vertex (the barycentric lumped mass M).
Eigen::VectorXd vertex_areas(const Vertices& vertices, const Triangles& triangles);

}  // namespace pf::baselines
