#pragma once
// Shape measures of tetrahedra: signed volumes (inversion checks, volume totals) and dihedral
// angles (the quality figure reported for meshes before and after a fit).
#include "core/types/mesh.h"

#include <Eigen/Core>

namespace pf {

// det[b - a, c - a, d - a] / 6: positive when d lies on the side of (a, b, c) that the
// right-hand rule points to, the orientation every tet of a pf::Mesh has.
double signed_volume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                     const Eigen::Vector3d& d);

// One value per tet.
Eigen::VectorXd signed_volumes(const Vertices& vertices, const Tetrahedra& tets);

// Smallest of the six dihedral angles of a tet, in degrees (0 for a flat tet).
double min_dihedral_angle_degrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c, const Eigen::Vector3d& d);

// One value per tet, in degrees.
Eigen::VectorXd min_dihedral_angles_degrees(const Vertices& vertices, const Tetrahedra& tets);

struct TetQuality {
  double min_dihedral_degrees = 0.0;  // over all tets
  double min_volume = 0.0;
  double max_volume = 0.0;
  double total_volume = 0.0;
  long inverted = 0;  // tets with signed volume <= 0
};

// Throws std::invalid_argument when there are no tets.
TetQuality tet_quality(const Vertices& vertices, const Tetrahedra& tets);

}  // namespace pf
