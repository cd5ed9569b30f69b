#pragma once
// A high-resolution surface carried along by the tet mesh (paper Fig. 12): each of its vertices
// becomes a material point of the template's tets, so any deformation of the tets moves it,
// while its triangles and texture coordinates stay as they are.
#include "core/geometry/material_point.h"
#include "core/types/mesh.h"

#include <vector>

namespace pf {

struct EmbeddedSurface {
  Mesh surface;                       // as given, at rest (triangles, UVs)
  std::vector<MaterialPoint> points;  // one per surface vertex
  // Largest distance from a vertex to its material point (mm): 0 when every vertex lies in
  // the tets; vertices slightly outside are snapped to the closest boundary point.
  double max_snap_distance = 0.0;
};

// Embeds every vertex of `surface` in `tet_mesh` (both in the same coordinates, usually the
// template at rest). Throws std::invalid_argument for a surface without vertices or a mesh
// without tets.
EmbeddedSurface embed_surface(const Mesh& surface, const Mesh& tet_mesh);

// The surface where the tets with vertex positions `x` (one row per tet-mesh vertex) put it:
// the same triangles and UVs, vertices moved with their material points.
Mesh deformed_surface(const EmbeddedSurface& embedded, const Tetrahedra& tets, const Vertices& x);

}  // namespace pf
