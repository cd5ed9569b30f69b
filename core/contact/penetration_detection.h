#pragma once
// Where two closed surfaces overlap (paper §4.1.4): the triangles of one surface that lie inside
// the other or cross its surface, and how deep its vertices reach into it. The queries are
// CGAL's (exact predicates for inside/outside and triangle intersection), kept in the .cpp.
#include "core/types/mesh.h"

#include <Eigen/Geometry>

#include <memory>
#include <vector>

namespace pf {

struct SurfaceProjection {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // closest point of the surface
  int face = -1;                                    // its triangle (row)
  double distance = 0.0;
};

// A closed, oriented triangle surface at fixed vertex positions, ready for point-in-volume,
// closest-point and triangle-intersection queries. Queries are thread-safe.
class ClosedSurface {
 public:
  // Throws std::invalid_argument when the triangles are not a closed oriented manifold surface
  // (a point of such a surface has no inside).
  ClosedSurface(const Vertices& vertices, const Triangles& triangles);
  ~ClosedSurface();
  ClosedSurface(ClosedSurface&&) noexcept;
  ClosedSurface& operator=(ClosedSurface&&) noexcept;

  // True for a point inside the enclosed volume or on the surface.
  bool contains(const Eigen::Vector3d& p) const;
  SurfaceProjection closest(const Eigen::Vector3d& p) const;
  // True when triangle abc meets the surface (touching counts).
  bool intersects(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                  const Eigen::Vector3d& c) const;
  // Unit outward normal of a triangle.
  Eigen::Vector3d face_normal(int face) const;
  const Eigen::AlignedBox3d& bounds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// How a surface A reaches into the volume of a closed surface B.
struct Penetration {
  std::vector<int> triangles;  // rows of A's triangles with a corner inside B or crossing B
  std::vector<int> vertices;   // A's vertices inside B (or on its surface)
  double max_depth = 0.0;      // largest distance from one of those vertices to B's surface, mm
};

// Triangles of A (vertices, triangles) inside or crossing `b`. Only triangles whose bounds meet
// b's bounds are tested, so a far-apart pair costs almost nothing.
Penetration penetration_into(const Vertices& vertices, const Triangles& triangles,
                             const ClosedSurface& b);

}  // namespace pf
