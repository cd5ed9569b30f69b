#include "core/geometry/embedded_surface.h"

#include <algorithm>
#include <stdexcept>

namespace pf {

EmbeddedSurface embed_surface(const Mesh& surface, const Mesh& tet_mesh) {
  if (surface.vertices.rows() == 0) {
    throw std::invalid_argument("the surface to embed has no vertices");
  }
  const MaterialPointEmbedder embedder(tet_mesh);
  EmbeddedSurface embedded;
  embedded.surface = surface;
  embedded.points.reserve(static_cast<std::size_t>(surface.vertices.rows()));
  for (Eigen::Index v = 0; v < surface.vertices.rows(); ++v) {
    const Embedding e = embedder.embed(surface.vertices.row(v).transpose());
    embedded.points.push_back(e.point);
    embedded.max_snap_distance = std::max(embedded.max_snap_distance, e.distance);
  }
  return embedded;
}

Mesh deformed_surface(const EmbeddedSurface& embedded, const Tetrahedra& tets, const Vertices& x) {
  Mesh result = embedded.surface;
  for (std::size_t v = 0; v < embedded.points.size(); ++v) {
    result.vertices.row(static_cast<Eigen::Index>(v)) =
        material_point_position(embedded.points[v], tets, as_position_vector(x)).transpose();
  }
  return result;
}

}  // namespace pf
