#pragma once
// Shared fixtures of the FEM tests: small jittered box tet meshes, random well-shaped tets and
// plastic strains, and central finite differences.
#include "core/types/mesh.h"

#include <Eigen/Core>

#include <functional>
#include <random>

namespace pf::test {

// A box of cells.x * cells.y * cells.z cells (6 tets each) of size `extent` mm, with interior
// vertices moved randomly by up to `jitter` times the cell size.
Mesh jittered_box_mesh(const Eigen::Vector3i& cells, const Eigen::Vector3d& extent, double jitter,
                       unsigned seed);

Eigen::Matrix3d random_rotation(std::mt19937& rng);
// Q diag(exp(u_i)) Q^T with u_i uniform in [-spread, spread].
Eigen::Matrix3d random_spd(std::mt19937& rng, double spread);

// A smooth, non-uniform, anisotropic plastic strain over the mesh (tet-major s).
Eigen::VectorXd smooth_plastic_strains(const Mesh& mesh, double amplitude);

// Central differences of a vector function along each coordinate: column j is df/dx_j.
Eigen::MatrixXd central_difference_jacobian(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& x,
    double step);

// |a - b| / max(|b|, floor).
double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double floor = 1e-300);

}  // namespace pf::test
