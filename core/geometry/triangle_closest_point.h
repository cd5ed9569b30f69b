#pragma once
// The point of a triangle nearest to a given point, with its barycentric coordinates: surface
// distances (core/imaging/overlap_metrics) and closest points on a deformed triangle surface.
#include <Eigen/Core>

namespace pf {

struct TriangleClosestPoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  // Weights of the corners a, b, c (non-negative, sum 1): point = a w0 + b w1 + c w2.
  Eigen::Vector3d barycentric = Eigen::Vector3d(1, 0, 0);
};

// Ericson, Real-Time Collision Detection 5.1.5 (Voronoi regions of the corners and edges).
TriangleClosestPoint closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                               const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace pf
