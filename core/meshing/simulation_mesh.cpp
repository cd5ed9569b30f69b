#include "core/meshing/simulation_mesh.h"

#include "core/geometry/local_thickness.h"
#include "core/geometry/tet_quality.h"
#include "core/meshing/isotropic_remesh.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace pf {

namespace {

// The inward thickness below which 5 % of the surface lies: the thin sheet, not one odd vertex.
constexpr double kThinQuantile = 0.05;

double min_dihedral(const Mesh& tets) {
  return tet_quality(tets.vertices, tets.tets).min_dihedral_degrees;
}

// The surface without the vertices its triangles do not use, in the same order.
Mesh compacted(const Vertices& vertices, const Triangles& triangles) {
  std::vector<int> index(static_cast<std::size_t>(vertices.rows()), -1);
  for (Eigen::Index i = 0; i < triangles.size(); ++i) index[triangles.data()[i]] = 0;
  int next = 0;
  for (int& i : index) {
    if (i == 0) i = next++;
  }
  Mesh surface;
  surface.vertices.resize(next, 3);
  for (int v = 0; v < static_cast<int>(index.size()); ++v) {
    if (index[v] >= 0) surface.vertices.row(index[v]) = vertices.row(v);
  }
  surface.triangles = triangles.unaryExpr([&](int v) { return index[v]; });
  return surface;
}

struct RemeshedTets {
  Mesh tets;
  double min_dihedral_degrees = -1.0;  // -1: none meshed yet
};

// Isotropic surfaces of shrinking edge length until TetGen's tets of one reach the bound; the
// best tets found. `report` gets the edge length, the thickness and the tries.
Mesh remeshed_tets(const Mesh& surface, const SimulationMeshOptions& options,
                   MeshingReport& report) {
  const double area = surface_area(surface.vertices, surface.triangles);
  const int target = std::clamp(static_cast<int>(surface.vertices.rows()), options.min_vertices,
                                options.max_vertices);
  const double shortest = edge_length_for_vertex_count(area, options.vertex_limit);
  double edge = std::max(std::min(edge_length_for_vertex_count(area, target),
                                  options.thickness_fraction * report.thinnest_mm),
                         shortest);
  RemeshedTets best;
  std::string failure;
  for (int attempt = 0; attempt < options.max_tries; ++attempt) {
    report.tries = attempt + 1;
    report.edge_length_mm = edge;
    const Mesh remeshed = remesh_isotropic(surface.vertices, surface.triangles, edge);
    try {
      Mesh tets = tetrahedralize_surface(remeshed.vertices, remeshed.triangles, options.tetgen);
      const double quality = min_dihedral(tets);
      if (quality > best.min_dihedral_degrees) best = {std::move(tets), quality};
    } catch (const std::exception& e) {
      // A remeshed surface can still trip TetGen (nearly touching parts): a finer one may not.
      failure = e.what();
    }
    if (best.min_dihedral_degrees >= options.min_dihedral_degrees || edge <= shortest) break;
    edge = std::max(edge * options.edge_shrink, shortest);
  }
  if (best.min_dihedral_degrees < 0.0) {
    throw std::runtime_error("tet meshing failed on the given and on " +
                             std::to_string(report.tries) + " remeshed surfaces: " + failure);
  }
  report.min_dihedral = best.min_dihedral_degrees;
  return std::move(best.tets);
}

void check_options(const SimulationMeshOptions& o) {
  if (!(o.min_dihedral_degrees >= 0.0 && o.min_dihedral_degrees < 70.0) || o.min_vertices < 4 ||
      o.max_vertices < o.min_vertices || o.vertex_limit < o.max_vertices ||
      !(o.thickness_fraction > 0.0) || !(o.edge_shrink > 0.0 && o.edge_shrink < 1.0) ||
      o.max_tries < 1) {
    throw std::invalid_argument("simulation mesh: inconsistent meshing options");
  }
}

// `given` is TetGen's mesh of `surface` (empty when TetGen failed on it with `failure`);
// `carried` is the surface the result carries.
SimulationMesh finished(const Mesh& surface, Mesh given, const std::string& failure,
                        const Mesh& carried, const SimulationMeshOptions& options) {
  SimulationMesh result;
  MeshingReport& report = result.report;
  report.bound_degrees = options.min_dihedral_degrees;
  report.given_failure = failure;
  report.given_min_dihedral = given.has_tets() ? min_dihedral(given) : 0.0;
  report.thinnest_mm =
      finite_quantile(inward_local_thickness(surface.vertices, surface.triangles), kThinQuantile);
  if (given.has_tets() &&
      (options.keep_surface || report.given_min_dihedral >= options.min_dihedral_degrees)) {
    report.min_dihedral = report.given_min_dihedral;
    result.tets = std::move(given);
  } else {
    report.remeshed = true;
    result.tets = remeshed_tets(surface, options, report);
  }
  result.surface = embed_surface(carried, result.tets);
  return result;
}

}  // namespace

SimulationMesh simulation_mesh(const Mesh& surface, const SimulationMeshOptions& options) {
  check_options(options);
  Mesh given;
  std::string failure;
  try {
    given = tetrahedralize_surface(surface.vertices, surface.triangles, options.tetgen);
  } catch (const std::runtime_error& e) {
    // TetGen's own failures on a valid surface (tiny features, close triangles) are what a
    // remeshed surface avoids; a surface that fails the checks throws invalid_argument.
    if (options.keep_surface) throw;
    failure = e.what();
  }
  return finished(surface, std::move(given), failure, surface, options);
}

SimulationMesh simulation_mesh_of_tets(const Mesh& tet_mesh, const SimulationMeshOptions& options) {
  check_options(options);
  if (!tet_mesh.has_tets() || tet_mesh.triangles.rows() == 0) {
    throw std::invalid_argument("simulation mesh: the tet mesh needs tets and boundary triangles");
  }
  Mesh carried;
  carried.vertices = tet_mesh.vertices.topRows(tet_mesh.triangles.maxCoeff() + 1);
  carried.triangles = tet_mesh.triangles;
  carried.uvs = tet_mesh.uvs;
  carried.uv_triangles = tet_mesh.uv_triangles;
  const Mesh boundary = compacted(tet_mesh.vertices, tet_mesh.triangles);
  SimulationMeshOptions given = options;
  given.keep_surface = options.keep_surface || options.keep_given_tets;
  return finished(boundary, tet_mesh, "", carried, given);
}

}  // namespace pf
