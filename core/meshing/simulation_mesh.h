#pragma once
// Tet meshes fit for simulation from any closed surface (issue 15). TetGen keeps the surface it
// is given (-Y) and cannot remove the slivers stuck to a poor one (lat-long poles, thin
// triangles of iso-surfaces), which leave the FEM ill-conditioned. So a surface whose tets come
// out below a min dihedral angle is remeshed isotropically and meshed again, and the given
// surface is embedded in the new tets and carried as the high-resolution one: results keep the
// template's vertices and triangles.
#include "core/geometry/embedded_surface.h"
#include "core/meshing/meshing_report.h"
#include "core/meshing/tet_mesher.h"
#include "core/types/mesh.h"

namespace pf {

struct SimulationMeshOptions {
  TetMeshOptions tetgen;      // for every TetGen run
  bool keep_surface = false;  // TetGen on the given surface whatever its quality
  // A mesh given as tets is used as it is: the result of an earlier step (a fit's result.vtu
  // that the overlap removal moves) must stay that mesh.
  bool keep_given_tets = false;
  double min_dihedral_degrees = 5.0;  // tets below this get a remeshed surface
  // The remeshed surface aims at the given vertex count clamped to [min, max] vertices, with
  // edges no longer than thickness_fraction x the thin end (5th percentile) of the thickness.
  int min_vertices = 1000;
  int max_vertices = 6000;
  double thickness_fraction = 0.8;
  // A remeshed surface whose tets are still below the bound gets edges shorter by this factor,
  // up to max_tries TetGen runs and never more than vertex_limit surface vertices.
  double edge_shrink = 0.75;
  int max_tries = 4;
  int vertex_limit = 60000;
};

struct SimulationMesh {
  Mesh tets;                // tets and their outward boundary triangles, for the FEM
  EmbeddedSurface surface;  // the given surface, carried by the tets
  MeshingReport report;
};

// The tets of a closed surface (kept, or remeshed when TetGen's tets of it are below the
// bound), with the surface embedded: every vertex of a kept surface is a tet vertex. Throws
// std::invalid_argument naming the problem for a surface that is not closed, manifold,
// outward and free of self-intersections, std::runtime_error when TetGen fails on every try.
SimulationMesh simulation_mesh(const Mesh& surface, const SimulationMeshOptions& options = {});

// A template given as tets: kept when its min dihedral angle reaches the bound (or with
// keep_surface or keep_given_tets), else its boundary is remeshed as above. The carried surface is
// its boundary triangles over its vertices up to the last one they use (so a kept mesh writes the
// surface it always did). Needs outward boundary triangles in tet_mesh.triangles.
SimulationMesh simulation_mesh_of_tets(const Mesh& tet_mesh,
                                       const SimulationMeshOptions& options = {});

}  // namespace pf
