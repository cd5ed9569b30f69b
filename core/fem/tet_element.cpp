#include "core/fem/tet_element.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace pf {

namespace {
Eigen::Matrix3d edge_matrix(const TetPositions& x) {
  Eigen::Matrix3d D;
  D << x.col(1) - x.col(0), x.col(2) - x.col(0), x.col(3) - x.col(0);
  return D;
}

// Maps the three edge directions to the four vertices: row 0 is minus the sum of the rows of
// `edge_weights`, rows 1..3 are its rows (d(edge j)/d(vertex a) = [a == j+1] - [a == 0]).
Eigen::Matrix<double, 4, 3> vertex_weights(const Eigen::Matrix3d& edge_weights) {
  Eigen::Matrix<double, 4, 3> w;
  w.row(0) = -edge_weights.colwise().sum();
  w.bottomRows<3>() = edge_weights;
  return w;
}

struct Kinematics {
  Eigen::Matrix3d plastic_inverse;  // G = Fp^{-1}
  Eigen::Matrix3d B;                // Dm^{-1} G, so that Fe = Ds B
  Eigen::Matrix3d deformed_edges;   // Ds
  Eigen::Matrix3d Fe;
  double volume = 0.0;  // V = det(Fp) V0
};

Kinematics kinematics(const TetRestShape& rest, const TetPositions& x, const Vector6d& s) {
  const Eigen::Matrix3d Fp = plastic_strain_matrix(s);
  Kinematics k;
  k.plastic_inverse = Fp.inverse();
  k.B = rest.edges_inverse * k.plastic_inverse;
  k.deformed_edges = edge_matrix(x);
  k.Fe = k.deformed_edges * k.B;
  k.volume = Fp.determinant() * rest.volume;
  return k;
}

Vector12d as_vertex_vector(const Eigen::Matrix<double, 3, 4>& per_vertex) {
  return Eigen::Map<const Vector12d>(per_vertex.data());
}

// d vec(Fe) / d x for Fe = Ds B: entry (i + 3k, 3a + i) is vertex_weights(B)(a, k).
Eigen::Matrix<double, 9, 12> deformation_jacobian(const Eigen::Matrix3d& B) {
  const Eigen::Matrix<double, 4, 3> w = vertex_weights(B);
  Eigen::Matrix<double, 9, 12> M = Eigen::Matrix<double, 9, 12>::Zero();
  for (int a = 0; a < 4; ++a)
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) M(i + 3 * k, 3 * a + i) = w(a, k);
  return M;
}
}  // namespace

TetRestShape tet_rest_shape(const TetPositions& rest) {
  const Eigen::Matrix3d Dm = edge_matrix(rest);
  TetRestShape shape;
  shape.edges_inverse = Dm.inverse();
  shape.volume = Dm.determinant() / 6.0;
  return shape;
}

double tet_signed_volume(const TetPositions& x) { return edge_matrix(x).determinant() / 6.0; }

double tet_energy(const StableNeoHookean& material, const TetRestShape& rest, const TetPositions& x,
                  const Vector6d& s) {
  const Kinematics k = kinematics(rest, x, s);
  return k.volume * material.energy_density(k.Fe);
}

Vector12d tet_energy_gradient(const StableNeoHookean& material, const TetRestShape& rest,
                              const TetPositions& x, const Vector6d& s) {
  const Kinematics k = kinematics(rest, x, s);
  const Eigen::Matrix3d P = material.first_piola(k.Fe);
  return as_vertex_vector(k.volume * P * vertex_weights(k.B).transpose());
}

Matrix9d positive_semidefinite_part(const Matrix9d& symmetric) {
  const Eigen::SelfAdjointEigenSolver<Matrix9d> eigen(symmetric);
  const Vector9d clamped = eigen.eigenvalues().cwiseMax(0.0);
  return eigen.eigenvectors() * clamped.asDiagonal() * eigen.eigenvectors().transpose();
}

Matrix12d tet_energy_hessian(const StableNeoHookean& material, const TetRestShape& rest,
                             const TetPositions& x, const Vector6d& s, HessianKind kind) {
  const Kinematics k = kinematics(rest, x, s);
  Matrix9d dP = material.first_piola_derivative(k.Fe);
  if (kind == HessianKind::projected) dP = positive_semidefinite_part(dP);
  const Eigen::Matrix<double, 9, 12> M = deformation_jacobian(k.B);
  const Eigen::Matrix<double, 9, 12> dPM = dP * M;
  return k.volume * (M.transpose() * dPM);
}

Matrix12x6d tet_gradient_plastic_derivative(const StableNeoHookean& material,
                                            const TetRestShape& rest, const TetPositions& x,
                                            const Vector6d& s) {
  const Kinematics k = kinematics(rest, x, s);
  const Eigen::Matrix3d P = material.first_piola(k.Fe);
  const Matrix9d dP = material.first_piola_derivative(k.Fe);
  const Eigen::Matrix<double, 4, 3> w = vertex_weights(k.B);
  const Eigen::Matrix3d& G = k.plastic_inverse;
  Matrix12x6d result;
  for (int c = 0; c < 6; ++c) {
    const Eigen::Matrix3d E = plastic_strain_basis(c);
    const Eigen::Matrix3d dG = -G * E * G;
    const double dV = k.volume * (G * E).trace();
    const Eigen::Matrix3d dB = rest.edges_inverse * dG;
    const Eigen::Matrix3d dFe = k.deformed_edges * dB;
    const Vector9d dPvec = dP * Eigen::Map<const Vector9d>(dFe.data());
    const Eigen::Map<const Eigen::Matrix3d> dPmat(dPvec.data());
    const Eigen::Matrix<double, 3, 4> d_gradient =
        (dV * P + k.volume * dPmat) * w.transpose() + k.volume * P * vertex_weights(dB).transpose();
    result.col(c) = as_vertex_vector(d_gradient);
  }
  return result;
}

}  // namespace pf
