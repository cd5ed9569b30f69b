#include "core/meshing/isotropic_remesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace pf {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
}  // namespace

double surface_area(const Vertices& vertices, const Triangles& triangles) {
  double twice_area = 0.0;
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    const Eigen::Vector3d a = vertices.row(triangles(t, 0));
    const Eigen::Vector3d b = vertices.row(triangles(t, 1));
    const Eigen::Vector3d c = vertices.row(triangles(t, 2));
    twice_area += (b - a).cross(c - a).norm();
  }
  return twice_area / 2.0;
}

double edge_length_for_vertex_count(double area, int vertex_count) {
  return std::sqrt(2.0 * area / (std::sqrt(3.0) * vertex_count));
}

Mesh remesh_isotropic(const Vertices& vertices, const Triangles& triangles, double edge_length,
                      int iterations) {
  if (!(edge_length > 0))
    throw std::invalid_argument("remeshing: the edge length must be positive");
  SurfaceMesh surface;
  std::vector<SurfaceMesh::Vertex_index> handles;
  handles.reserve(vertices.rows());
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    handles.push_back(
        surface.add_vertex(Kernel::Point_3(vertices(v, 0), vertices(v, 1), vertices(v, 2))));
  }
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    if (surface.add_face(handles[triangles(t, 0)], handles[triangles(t, 1)],
                         handles[triangles(t, 2)]) == SurfaceMesh::null_face()) {
      throw std::invalid_argument(
          "remeshing: the surface is not an oriented manifold at triangle " + std::to_string(t));
    }
  }
  CGAL::Polygon_mesh_processing::isotropic_remeshing(
      faces(surface), edge_length, surface,
      CGAL::parameters::number_of_iterations(iterations).protect_constraints(false));
  surface.collect_garbage();

  Mesh result;
  result.vertices.resize(surface.number_of_vertices(), 3);
  std::unordered_map<SurfaceMesh::Vertex_index, int> index;
  int next = 0;
  for (const auto v : surface.vertices()) {
    const auto& p = surface.point(v);
    result.vertices.row(next) << p.x(), p.y(), p.z();
    index.emplace(v, next++);
  }
  result.triangles.resize(surface.number_of_faces(), 3);
  int t = 0;
  for (const auto f : surface.faces()) {
    int corner = 0;
    for (const auto v : CGAL::vertices_around_face(surface.halfedge(f), surface)) {
      result.triangles(t, corner++) = index.at(v);
    }
    ++t;
  }
  return result;
}

}  // namespace pf
