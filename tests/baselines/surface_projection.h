#pragma once
// Points of a triangle surface by face and barycentric weights (so they follow the surface when
// its vertices move), and the nearest such point to a marker: the correspondences of the
// classical deformations, re-found on the deformed surface every iteration.
#include "core/geometry/aabb_tree.h"
#include "core/types/mesh.h"

#include <Eigen/Core>

namespace pf::baselines {

struct SurfacePointRef {
  int face = -1;
  Eigen::Vector3d barycentric = Eigen::Vector3d(1, 0, 0);  // of the face's three corners
};

Eigen::Vector3d position_of(const SurfacePointRef& point, const Vertices& vertices,
                            const Triangles& triangles);

struct Projection {
  SurfacePointRef at;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double distance = 0.0;
};

// Nearest points on one shape of a surface (rebuild it for a new shape). The vertices and
// triangles must outlive it.
class SurfaceProjection {
 public:
  SurfaceProjection(const Vertices& vertices, const Triangles& triangles);
  Projection nearest(const Eigen::Vector3d& p) const;

 private:
  const Vertices& vertices_;
  const Triangles& triangles_;
  AabbTree tree_;
};

}  // namespace pf::baselines
