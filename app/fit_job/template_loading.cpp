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

void note_remeshing(const SimulationMesh& mesh, const std::string& path, std::ostream& notes) {
  if (mesh.report.remeshed) notes << path << ": " << mesh.report.describe() << '\n';
}

}  // namespace

SimulationMesh simulation_mesh_of_surface_file(Mesh surface, const std::string& path,
                                               const SimulationMeshOptions& options,
                                               std::ostream& notes) {
  SimulationMesh mesh;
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
    mesh = simulation_mesh(surface, options);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  note_remeshing(mesh, path, notes);
  return mesh;
}

SimulationMesh load_template(const std::string& path, const SimulationMeshOptions& options,
                             std::ostream& notes) {
  Mesh mesh = read_mesh(path);
  if (!mesh.has_tets()) {
    if (mesh.triangles.rows() == 0) {
      throw FileError(path, "the template has neither triangles nor tetrahedra");
    }
    return simulation_mesh_of_surface_file(std::move(mesh), path, options, notes);
  }
  try {
    require_valid_tets(mesh.vertices, mesh.tets, "the template's tet mesh");
  } catch (const std::invalid_argument& e) {
    throw FileError(path, e.what());
  }
  complete_boundary(mesh, path);
  SimulationMesh simulation;
  try {
    simulation = simulation_mesh_of_tets(mesh, options);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  note_remeshing(simulation, path, notes);
  return simulation;
}

}  // namespace pf
