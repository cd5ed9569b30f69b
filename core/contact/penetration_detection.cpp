#include "core/contact/penetration_detection.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pf {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
using SideOf = CGAL::Side_of_triangle_mesh<SurfaceMesh, Kernel, CGAL::Default, Tree>;

Point to_point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

struct ClosedSurface::Impl {
  SurfaceMesh mesh;
  Tree tree;
  std::unique_ptr<SideOf> side_of;
  std::vector<Eigen::Vector3d> normals;
  Eigen::AlignedBox3d bounds;
};

ClosedSurface::ClosedSurface(const Vertices& vertices, const Triangles& triangles)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  if (triangles.rows() == 0) throw std::invalid_argument("closed surface: no triangles");
  std::vector<SurfaceMesh::Vertex_index> handles;
  handles.reserve(vertices.rows());
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    handles.push_back(d.mesh.add_vertex(to_point(vertices.row(v).transpose())));
    d.bounds.extend(vertices.row(v).transpose());
  }
  d.normals.reserve(triangles.rows());
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    const Eigen::Vector3i f = triangles.row(t).transpose();
    if (f.minCoeff() < 0 || f.maxCoeff() >= vertices.rows() ||
        d.mesh.add_face(handles[f[0]], handles[f[1]], handles[f[2]]) == SurfaceMesh::null_face()) {
      throw std::invalid_argument("closed surface: triangle " + std::to_string(t) +
                                  " breaks the oriented manifold surface");
    }
    const Eigen::Vector3d a = vertices.row(f[0]), b = vertices.row(f[1]), c = vertices.row(f[2]);
    d.normals.push_back((b - a).cross(c - a).normalized());
  }
  if (!CGAL::is_closed(d.mesh)) {
    throw std::invalid_argument("closed surface: the surface has holes (boundary edges)");
  }
  // Faces are numbered in insertion order, so a face index is the triangle's row.
  d.tree.insert(faces(d.mesh).first, faces(d.mesh).second, d.mesh);
  d.tree.build();
  d.tree.accelerate_distance_queries();
  d.side_of = std::make_unique<SideOf>(d.tree);
}

ClosedSurface::~ClosedSurface() = default;
ClosedSurface::ClosedSurface(ClosedSurface&&) noexcept = default;
ClosedSurface& ClosedSurface::operator=(ClosedSurface&&) noexcept = default;

bool ClosedSurface::contains(const Eigen::Vector3d& p) const {
  if (!impl_->bounds.contains(p)) return false;
  return (*impl_->side_of)(to_point(p)) != CGAL::ON_UNBOUNDED_SIDE;
}

SurfaceProjection ClosedSurface::closest(const Eigen::Vector3d& p) const {
  const auto [point, face] = impl_->tree.closest_point_and_primitive(to_point(p));
  SurfaceProjection out;
  out.point = {point.x(), point.y(), point.z()};
  out.face = static_cast<int>(face.idx());
  out.distance = (out.point - p).norm();
  return out;
}

bool ClosedSurface::intersects(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c) const {
  return impl_->tree.do_intersect(Kernel::Triangle_3(to_point(a), to_point(b), to_point(c)));
}

Eigen::Vector3d ClosedSurface::face_normal(int face) const { return impl_->normals.at(face); }

const Eigen::AlignedBox3d& ClosedSurface::bounds() const { return impl_->bounds; }

Penetration penetration_into(const Vertices& vertices, const Triangles& triangles,
                             const ClosedSurface& b) {
  const Eigen::Index n = vertices.rows();
  // Per vertex: -1 not tested, 0 outside, 1 inside; the depth of those inside.
  std::vector<signed char> inside(n, -1);
  std::vector<double> depth(n, 0.0);
  std::vector<char> candidate(n, 0);
  std::vector<int> candidate_triangles;
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    Eigen::AlignedBox3d box;
    for (int k = 0; k < 3; ++k) box.extend(vertices.row(triangles(t, k)).transpose());
    if (!box.intersects(b.bounds())) continue;
    candidate_triangles.push_back(static_cast<int>(t));
    for (int k = 0; k < 3; ++k) candidate[triangles(t, k)] = 1;
  }
  std::vector<int> candidate_vertices;
  for (Eigen::Index v = 0; v < n; ++v)
    if (candidate[v]) candidate_vertices.push_back(static_cast<int>(v));

  tbb::parallel_for(std::size_t{0}, candidate_vertices.size(), [&](std::size_t i) {
    const int v = candidate_vertices[i];
    const Eigen::Vector3d p = vertices.row(v).transpose();
    inside[v] = b.contains(p) ? 1 : 0;
    if (inside[v]) depth[v] = b.closest(p).distance;
  });
  std::vector<char> penetrating(candidate_triangles.size(), 0);
  tbb::parallel_for(std::size_t{0}, candidate_triangles.size(), [&](std::size_t i) {
    const int t = candidate_triangles[i];
    const Eigen::Vector3i f = triangles.row(t).transpose();
    penetrating[i] = inside[f[0]] == 1 || inside[f[1]] == 1 || inside[f[2]] == 1 ||
                     b.intersects(vertices.row(f[0]).transpose(), vertices.row(f[1]).transpose(),
                                  vertices.row(f[2]).transpose());
  });

  Penetration out;
  for (std::size_t i = 0; i < candidate_triangles.size(); ++i)
    if (penetrating[i]) out.triangles.push_back(candidate_triangles[i]);
  for (const int v : candidate_vertices) {
    if (inside[v] != 1) continue;
    out.vertices.push_back(v);
    out.max_depth = std::max(out.max_depth, depth[v]);
  }
  return out;
}

}  // namespace pf
