#include "core/geometry/tet_quality.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pf {

namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d corner(const Vertices& vertices, const Tetrahedra& tets, Eigen::Index t, int k) {
  return vertices.row(tets(t, k)).transpose();
}

}  // namespace

double signed_volume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                     const Eigen::Vector3d& d) {
  return (b - a).cross(c - a).dot(d - a) / 6.0;
}

Eigen::VectorXd signed_volumes(const Vertices& vertices, const Tetrahedra& tets) {
  Eigen::VectorXd volumes(tets.rows());
  for (Eigen::Index t = 0; t < tets.rows(); ++t) {
    volumes[t] = signed_volume(corner(vertices, tets, t, 0), corner(vertices, tets, t, 1),
                               corner(vertices, tets, t, 2), corner(vertices, tets, t, 3));
  }
  return volumes;
}

double min_dihedral_angle_degrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  const Eigen::Vector3d p[4] = {a, b, c, d};
  // The dihedral angle at the edge (i, j) is the angle between the two faces through it,
  // measured by projecting the other two corners k, l onto the plane normal to the edge.
  double smallest = kPi;
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      int k = 0;
      while (k == i || k == j) ++k;
      const int l = 6 - i - j - k;
      const Eigen::Vector3d edge = p[j] - p[i];
      const double length_sq = edge.squaredNorm();
      if (length_sq == 0.0) return 0.0;
      const Eigen::Vector3d u = (p[k] - p[i]) - edge * (edge.dot(p[k] - p[i]) / length_sq);
      const Eigen::Vector3d v = (p[l] - p[i]) - edge * (edge.dot(p[l] - p[i]) / length_sq);
      // atan2 of |u x v| and u.v stays accurate for angles near 0 and pi, where acos does not.
      smallest = std::min(smallest, std::atan2(u.cross(v).norm(), u.dot(v)));
    }
  }
  return smallest * 180.0 / kPi;
}

Eigen::VectorXd min_dihedral_angles_degrees(const Vertices& vertices, const Tetrahedra& tets) {
  Eigen::VectorXd angles(tets.rows());
  for (Eigen::Index t = 0; t < tets.rows(); ++t) {
    angles[t] =
        min_dihedral_angle_degrees(corner(vertices, tets, t, 0), corner(vertices, tets, t, 1),
                                   corner(vertices, tets, t, 2), corner(vertices, tets, t, 3));
  }
  return angles;
}

TetQuality tet_quality(const Vertices& vertices, const Tetrahedra& tets) {
  if (tets.rows() == 0) throw std::invalid_argument("tet quality: the mesh has no tetrahedra");
  const Eigen::VectorXd volumes = signed_volumes(vertices, tets);
  TetQuality quality;
  quality.min_dihedral_degrees = min_dihedral_angles_degrees(vertices, tets).minCoeff();
  quality.min_volume = volumes.minCoeff();
  quality.max_volume = volumes.maxCoeff();
  quality.total_volume = volumes.sum();
  quality.inverted = (volumes.array() <= 0.0).count();
  return quality;
}

}  // namespace pf
