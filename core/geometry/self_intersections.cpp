#include "core/geometry/self_intersections.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <string>

namespace pf {

std::vector<std::pair<int, int>> self_intersecting_triangle_pairs(const Vertices& vertices,
                                                                  const Triangles& triangles) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
  using Face = SurfaceMesh::Face_index;

  SurfaceMesh surface;
  std::vector<SurfaceMesh::Vertex_index> vertex_handles;
  vertex_handles.reserve(vertices.rows());
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    vertex_handles.push_back(
        surface.add_vertex(Kernel::Point_3(vertices(v, 0), vertices(v, 1), vertices(v, 2))));
  }
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    const Face face =
        surface.add_face(vertex_handles[triangles(t, 0)], vertex_handles[triangles(t, 1)],
                         vertex_handles[triangles(t, 2)]);
    if (face == SurfaceMesh::null_face()) {
      throw std::invalid_argument(
          "self-intersection test: the surface is not an oriented "
          "manifold (triangle " +
          std::to_string(t) + ")");
    }
  }

  // Faces are numbered in insertion order, so a face index is the triangle's row.
  std::vector<std::pair<Face, Face>> face_pairs;
  CGAL::Polygon_mesh_processing::self_intersections(surface, std::back_inserter(face_pairs));
  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(face_pairs.size());
  for (const auto& [f, g] : face_pairs) {
    pairs.emplace_back(std::minmax(static_cast<int>(f.idx()), static_cast<int>(g.idx())));
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace pf
