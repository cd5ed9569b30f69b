#include "core/geometry/embedded_surface.h"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <map>
#include <stdexcept>

namespace pf {

namespace {

using Position = std::array<double, 3>;

Position position_of(const Vertices& vertices, Eigen::Index v) {
  return {vertices(v, 0), vertices(v, 1), vertices(v, 2)};
}

// [x1 - x0, x2 - x0, x3 - x0] of tet t.
Eigen::Matrix3d edge_matrix(const Vertices& x, const Tetrahedra& tets, int t) {
  Eigen::Matrix3d edges;
  for (int k = 0; k < 3; ++k)
    edges.col(k) = (x.row(tets(t, k + 1)) - x.row(tets(t, 0))).transpose();
  return edges;
}

bool tet_moved(const Vertices& rest, const Vertices& x, const Tetrahedra& tets, int t) {
  for (int k = 0; k < 4; ++k) {
    if (x.row(tets(t, k)) != rest.row(tets(t, k))) return true;
  }
  return false;
}

}  // namespace

EmbeddedSurface embed_surface(const Mesh& surface, const Mesh& tet_mesh) {
  if (surface.vertices.rows() == 0) {
    throw std::invalid_argument("the surface to embed has no vertices");
  }
  const MaterialPointEmbedder embedder(tet_mesh);
  std::map<Position, int> tet_vertex_at;
  for (Eigen::Index v = 0; v < tet_mesh.vertices.rows(); ++v) {
    tet_vertex_at.emplace(position_of(tet_mesh.vertices, v), static_cast<int>(v));
  }
  const Eigen::Index n = surface.vertices.rows();
  EmbeddedSurface embedded;
  embedded.surface = surface;
  embedded.tet_vertices.assign(static_cast<std::size_t>(n), -1);
  embedded.points.resize(static_cast<std::size_t>(n));
  embedded.offsets = Vertices::Zero(n, 3);
  for (Eigen::Index v = 0; v < n; ++v) {
    const auto same = tet_vertex_at.find(position_of(surface.vertices, v));
    if (same != tet_vertex_at.end()) {
      embedded.tet_vertices[v] = same->second;
      continue;
    }
    const Eigen::Vector3d p = surface.vertices.row(v).transpose();
    const Embedding e = embedder.embed(p);
    embedded.points[v] = e.point;
    if (e.distance > 0.0) {
      embedded.offsets.row(v) = (p - material_point_position(e.point, tet_mesh.tets,
                                                             as_position_vector(tet_mesh.vertices)))
                                    .transpose();
    }
    embedded.max_snap_distance = std::max(embedded.max_snap_distance, e.distance);
  }
  return embedded;
}

Mesh deformed_surface(const EmbeddedSurface& embedded, const Mesh& rest, const Vertices& x) {
  Mesh result = embedded.surface;
  for (Eigen::Index v = 0; v < result.vertices.rows(); ++v) {
    const int same = embedded.tet_vertices[v];
    if (same >= 0) {
      result.vertices.row(v) = x.row(same);
      continue;
    }
    const MaterialPoint& point = embedded.points[v];
    if (!tet_moved(rest.vertices, x, rest.tets, point.tet)) continue;
    Eigen::Vector3d p = material_point_position(point, rest.tets, as_position_vector(x));
    const Eigen::Vector3d offset = embedded.offsets.row(v).transpose();
    if (!offset.isZero()) {
      const Eigen::Matrix3d F = edge_matrix(x, rest.tets, point.tet) *
                                edge_matrix(rest.vertices, rest.tets, point.tet).inverse();
      p += F * offset;
    }
    result.vertices.row(v) = p.transpose();
  }
  return result;
}

}  // namespace pf
