#pragma once
// Closest points on the deformed boundary surface of a tet mesh, for ICP markers (paper §3.4):
// each target z_i gets the boundary point nearest to it as a material point (the boundary tet,
// barycentric weights of the face's corners, 0 on the opposite corner). The weights are frozen
// during one Gauss-Newton iteration and recomputed after it, so the search structure is
// rebuilt for every new shape x. (CGAL's AABB tree, kept inside the .cpp.)
#include "core/geometry/material_point.h"
#include "core/types/mesh.h"

#include <Eigen/Core>

#include <memory>

namespace pf {

struct SurfacePoint {
  MaterialPoint point;  // material_point_position(point, tets, x) == closest
  Eigen::Vector3d closest = Eigen::Vector3d::Zero();
  double distance = 0.0;  // |closest - target|
  int face = -1;  // the boundary face: row of mesh.triangles, else of tet_boundary_faces(tets)
};

class SurfaceClosestPoints {
 public:
  // The surface is tet_mesh.triangles when present (each must be a boundary face of the tets,
  // see boundary_face_tets), else every tet face that belongs to one tet only. Throws
  // std::invalid_argument for a mesh without tets or a triangle that is not a boundary face.
  explicit SurfaceClosestPoints(const Mesh& tet_mesh);
  ~SurfaceClosestPoints();
  SurfaceClosestPoints(SurfaceClosestPoints&&) noexcept;
  SurfaceClosestPoints& operator=(SurfaceClosestPoints&&) noexcept;

  // Rebuilds the tree for vertex positions x (3n, vertex-major, like the equilibrium solver's
  // x). Throws std::invalid_argument for the wrong size or non-finite x.
  void update(const Eigen::VectorXd& x);

  // The closest surface point of the last update() to target (inside or outside the mesh).
  SurfacePoint closest(const Eigen::Vector3d& target) const;

  int face_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf
