#include "core/geometry/local_thickness.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace pf {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Kernel::Point_3 point_of(const Vertices& vertices, int v) {
  return {vertices(v, 0), vertices(v, 1), vertices(v, 2)};
}
}  // namespace

Eigen::VectorXd inward_local_thickness(const Vertices& vertices, const Triangles& triangles) {
  if (triangles.rows() == 0) {
    throw std::invalid_argument("local thickness: the surface has no triangles");
  }
  std::vector<Triangle> faces;
  faces.reserve(static_cast<std::size_t>(triangles.rows()));
  Vertices normals = Vertices::Zero(vertices.rows(), 3);
  std::vector<std::vector<int>> incident(static_cast<std::size_t>(vertices.rows()));
  for (int t = 0; t < static_cast<int>(triangles.rows()); ++t) {
    const Eigen::Vector3d a = vertices.row(triangles(t, 0)), b = vertices.row(triangles(t, 1)),
                          c = vertices.row(triangles(t, 2));
    const Eigen::RowVector3d area_normal = (b - a).cross(c - a).transpose();
    for (int k = 0; k < 3; ++k) {
      normals.row(triangles(t, k)) += area_normal;
      incident[triangles(t, k)].push_back(t);
    }
    faces.emplace_back(point_of(vertices, triangles(t, 0)), point_of(vertices, triangles(t, 1)),
                       point_of(vertices, triangles(t, 2)));
  }
  const Tree tree(faces.cbegin(), faces.cend());
  Eigen::VectorXd thickness =
      Eigen::VectorXd::Constant(vertices.rows(), std::numeric_limits<double>::infinity());
  for (int v = 0; v < static_cast<int>(vertices.rows()); ++v) {
    const std::vector<int>& own = incident[v];
    const double length = normals.row(v).norm();
    if (own.empty() || !(length > 0.0)) continue;
    const Eigen::Vector3d inward = -normals.row(v).transpose() / length;
    const Kernel::Ray_3 ray(point_of(vertices, v),
                            Kernel::Vector_3(inward.x(), inward.y(), inward.z()));
    // The ray starts on the vertex's own triangles; they are not the far side.
    const auto skip = [&](const TriangleIterator& face) {
      return std::find(own.begin(), own.end(), static_cast<int>(face - faces.cbegin())) !=
             own.end();
    };
    const auto hit = tree.first_intersection(ray, skip);
    if (!hit) continue;
    const Kernel::Point_3* p = boost::get<Kernel::Point_3>(&hit->first);
    // A ray grazing a triangle in its plane hits a segment: its near end is where it enters.
    const Kernel::Segment_3* s = p ? nullptr : boost::get<Kernel::Segment_3>(&hit->first);
    const Kernel::Point_3 q = p ? *p
                                : (CGAL::squared_distance(s->source(), ray.source()) <
                                           CGAL::squared_distance(s->target(), ray.source())
                                       ? s->source()
                                       : s->target());
    thickness[v] = std::sqrt(CGAL::squared_distance(q, ray.source()));
  }
  return thickness;
}

double finite_quantile(const Eigen::VectorXd& values, double q) {
  std::vector<double> finite;
  for (const double v : values) {
    if (std::isfinite(v)) finite.push_back(v);
  }
  if (finite.empty()) return std::numeric_limits<double>::infinity();
  const auto rank =
      static_cast<std::size_t>(std::clamp(std::ceil(q * static_cast<double>(finite.size())) - 1.0,
                                          0.0, static_cast<double>(finite.size() - 1)));
  std::nth_element(finite.begin(), finite.begin() + static_cast<std::ptrdiff_t>(rank),
                   finite.end());
  return finite[rank];
}

}  // namespace pf
