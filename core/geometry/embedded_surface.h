#pragma once
// A surface carried along by a tet mesh (paper Fig. 12): a high-resolution surface, or the
// template's own surface when its tets were made from a remeshed one. Each vertex is a tet-mesh
// vertex (when it coincides with one) or a material point of the tets plus an offset, so any
// deformation of the tets moves it, while its triangles and texture coordinates stay as they are.
#include "core/geometry/material_point.h"
#include "core/types/mesh.h"

#include <vector>

namespace pf {

struct EmbeddedSurface {
  Mesh surface;  // as given, at rest (triangles, UVs)
  // Per surface vertex: the tet-mesh vertex at exactly its position, or -1.
  std::vector<int> tet_vertices;
  // Per surface vertex not in tet_vertices: its material point, and the offset (rest frame)
  // from there to the vertex, zero unless the vertex lies outside the tets; a deformation
  // carries the offset with its tet's deformation gradient.
  std::vector<MaterialPoint> points;
  Vertices offsets;
  // Largest distance from a vertex to the tets (mm): 0 when every vertex lies in them.
  double max_snap_distance = 0.0;
};

// Embeds every vertex of `surface` in `tet_mesh` (both in the same coordinates, usually the
// template at rest). Throws std::invalid_argument for a surface without vertices or a mesh
// without tets.
EmbeddedSurface embed_surface(const Mesh& surface, const Mesh& tet_mesh);

// The surface where the tets `rest` (the mesh it was embedded in) put it when their vertices
// move to `x` (one row per tet-mesh vertex): the same triangles and UVs, each vertex at its tet
// vertex, or at its material point plus F times its offset (x = F X within the tet). A vertex
// whose tet did not move keeps its rest position bit for bit.
Mesh deformed_surface(const EmbeddedSurface& embedded, const Mesh& rest, const Vertices& x);

}  // namespace pf
