#include "tests/baselines/surface_projection.h"

#include "core/geometry/triangle_closest_point.h"

#include <cmath>
#include <vector>

namespace pf::baselines {

namespace {

Eigen::Vector3d corner(const Vertices& vertices, const Triangles& triangles, int face, int c) {
  return vertices.row(triangles(face, c)).transpose();
}

std::vector<Eigen::AlignedBox3d> triangle_boxes(const Vertices& vertices,
                                                const Triangles& triangles) {
  std::vector<Eigen::AlignedBox3d> boxes(static_cast<std::size_t>(triangles.rows()));
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    for (int c = 0; c < 3; ++c) boxes[t].extend(corner(vertices, triangles, t, c));
  }
  return boxes;
}

}  // namespace

Eigen::Vector3d position_of(const SurfacePointRef& point, const Vertices& vertices,
                            const Triangles& triangles) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int c = 0; c < 3; ++c)
    p += point.barycentric[c] * corner(vertices, triangles, point.face, c);
  return p;
}

SurfaceProjection::SurfaceProjection(const Vertices& vertices, const Triangles& triangles)
    : vertices_(vertices), triangles_(triangles), tree_(triangle_boxes(vertices, triangles)) {}

Projection SurfaceProjection::nearest(const Eigen::Vector3d& p) const {
  const auto on_face = [&](int t) {
    return closest_point_on_triangle(p, corner(vertices_, triangles_, t, 0),
                                     corner(vertices_, triangles_, t, 1),
                                     corner(vertices_, triangles_, t, 2));
  };
  const auto [face, squared] =
      tree_.nearest(p, [&](int t) { return (on_face(t).point - p).squaredNorm(); });
  const TriangleClosestPoint closest = on_face(face);
  return {{face, closest.barycentric}, closest.point, std::sqrt(squared)};
}

}  // namespace pf::baselines
