#pragma once
// A muscle-like test case shared by the benchmarks: a spindle attached at both tendons.
#include "core/fem/attachment_springs.h"
#include "core/fem/plastic_strain.h"
#include "core/meshing/box_tet_mesh.h"

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace pf::bench {

constexpr double kLength = 120.0;  // mm
constexpr double kBellyRadius = 15.0;
constexpr double kTendonRadius = 4.0;

// A box [0, L] x [-1, 1]^2 bent into a spindle: the square cross-section mapped to a disc,
// its radius growing from the tendons to the belly.
inline Mesh spindle_mesh(int length_cells, int cross_cells) {
  Mesh mesh = box_tet_mesh({length_cells, cross_cells, cross_cells}, Eigen::Vector3d(0, -1, -1),
                           Eigen::Vector3d(kLength, 1, 1));
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
    const double x = mesh.vertices(v, 0);
    const double u = mesh.vertices(v, 1);
    const double w = mesh.vertices(v, 2);
    const double radius =
        kTendonRadius + (kBellyRadius - kTendonRadius) * std::sin(M_PI * x / kLength);
    mesh.vertices(v, 1) = radius * u * std::sqrt(1.0 - 0.5 * w * w);
    mesh.vertices(v, 2) = radius * w * std::sqrt(1.0 - 0.5 * u * u);
  }
  return mesh;
}

// A smooth anisotropic plastic strain: the belly shortens and thickens unevenly (the attached
// muscle is under tension, like a contracted one).
inline Eigen::VectorXd muscle_strain(const Mesh& mesh, double amplitude) {
  Eigen::VectorXd s(6 * mesh.tets.rows());
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int a = 0; a < 4; ++a) c += 0.25 * mesh.vertices.row(mesh.tets(t, a)).transpose();
    const double along = c.x() / kLength;
    const double bump = std::sin(M_PI * along);
    Vector6d st;
    st << 1.0 - 0.5 * amplitude * bump, 0.2 * amplitude * bump * c.y() / kBellyRadius, 0.0,
        1.0 + 0.5 * amplitude * bump * (1.0 + c.z() / kBellyRadius),
        0.1 * amplitude * std::sin(2.0 * M_PI * along), 1.0 - 0.2 * amplitude * bump;
    s.segment<6>(6 * t) = st;
  }
  return s;
}

// Springs at the centroids of the tets within 3 % of the length from either end.
inline std::vector<AttachmentSpring> tendon_attachments(const Mesh& mesh,
                                                        const Eigen::VectorXd& rest) {
  std::vector<AttachmentSpring> springs;
  const double tendon = 0.03 * kLength;
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t) {
    double x = 0.0;
    for (int a = 0; a < 4; ++a) x += 0.25 * mesh.vertices(mesh.tets(t, a), 0);
    if (x > tendon && x < kLength - tendon) continue;
    AttachmentSpring spring;
    spring.point.tet = static_cast<int>(t);
    spring.point.weights = Eigen::Vector4d::Constant(0.25);
    spring.target = material_point_position(spring.point, mesh.tets, rest);
    spring.stiffness = 10.0;
    springs.push_back(spring);
  }
  return springs;
}

}  // namespace pf::bench
