#include "app/fit_job/template_loading.h"

#include "core/fem/tet_mesh_check.h"
#include "core/geometry/mesh_topology.h"
#include "core/geometry/surface_check.h"
#include "core/geometry/tet_boundary.h"
#include "io/file_error.h"
#include "io/mesh/mesh_io.h"

#include <stdexcept>
#include <vector>

namespace pf {

namespace {

// Tet files written by PlasticFit carry their boundary triangles; others (.node, .veg) do not.
// Markers and the written surface need the whole boundary, so a partial one is refused.
void complete_boundary(Mesh& mesh, const std::string& path) {
  const long faces = static_cast<long>(tet_boundary_faces(mesh.tets).size());
  if (mesh.triangles.rows() == 0) {
    mesh.triangles = boundary_triangles(mesh.tets);
    return;
  }
  try {
    boundary_face_tets(mesh);
  } catch (const std::invalid_argument& e) {
    throw FileError(path, e.what());
  }
  if (mesh.triangles.rows() != faces) {
    throw FileError(path, "its " + std::to_string(mesh.triangles.rows()) +
                              " boundary triangles do not cover the " + std::to_string(faces) +
                              " boundary faces of its tets");
  }
}

}  // namespace

Mesh tetrahedralize_surface_file(Mesh surface, const std::string& path,
                                 const TetMeshOptions& options, std::ostream& notes) {
  Mesh mesh;
  try {
    // Surfaces exported with inward normals are common and harmless to fix: the boundary faces
    // of the tet mesh must face outwards, so flip them and say so.
    if (surface.triangles.rows() > 0 &&
        analyze_surface(surface.vertices, surface.triangles).closed_manifold() &&
        enclosed_volume(surface.vertices, surface.triangles) < 0.0) {
      surface.triangles = flipped_orientation(surface.triangles);
      if (surface.has_uvs()) surface.uv_triangles = flipped_orientation(surface.uv_triangles);
      notes << path << ": triangles faced inwards; flipped them\n";
    }
    mesh = tetrahedralize_surface(surface.vertices, surface.triangles, options);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  mesh.uvs = surface.uvs;
  mesh.uv_triangles = surface.uv_triangles;
  return mesh;
}

Mesh load_template_tet_mesh(const std::string& path, const TetMeshOptions& options,
                            std::ostream& notes) {
  Mesh mesh = read_mesh(path);
  if (!mesh.has_tets()) {
    if (mesh.triangles.rows() == 0) {
      throw FileError(path, "the template has neither triangles nor tetrahedra");
    }
    return tetrahedralize_surface_file(std::move(mesh), path, options, notes);
  }
  try {
    require_valid_tets(mesh.vertices, mesh.tets, "the template's tet mesh");
  } catch (const std::invalid_argument& e) {
    throw FileError(path, e.what());
  }
  complete_boundary(mesh, path);
  return mesh;
}

Mesh template_surface(const Mesh& tet_mesh, const Vertices& vertices) {
  Mesh surface;
  const Eigen::Index used = tet_mesh.triangles.rows() > 0 ? tet_mesh.triangles.maxCoeff() + 1 : 0;
  surface.vertices = vertices.topRows(used);
  surface.triangles = tet_mesh.triangles;
  surface.uvs = tet_mesh.uvs;
  surface.uv_triangles = tet_mesh.uv_triangles;
  return surface;
}

}  // namespace pf
