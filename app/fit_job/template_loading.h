#pragma once
// Templates as the commands take them: a closed surface, which is tetrahedralized here, or a tet
// mesh used as it is. Either way the result is a tet mesh with its outward boundary triangles.
#include "core/meshing/tet_mesher.h"
#include "core/types/mesh.h"

#include <ostream>
#include <string>

namespace pf {

// The tet mesh of a closed surface read from `path`. A surface whose triangles all face inwards
// is flipped, with a note on `notes`. The surface's vertices come first, in their order, and its
// texture coordinates are kept. Throws std::runtime_error "path: why" for a surface that cannot
// be meshed (open, non-manifold, self-intersecting, ...).
Mesh tetrahedralize_surface_file(Mesh surface, const std::string& path,
                                 const TetMeshOptions& options, std::ostream& notes);

// Reads a template: a closed surface (triangles only, any mesh format) is tetrahedralized with
// `options`; a tet mesh (.vtu, .vtk, .node, .veg) is checked for degenerate or inverted tets and
// gets its boundary triangles computed when the file has none. Throws pf::FileError or
// std::runtime_error naming `path`.
Mesh load_template_tet_mesh(const std::string& path, const TetMeshOptions& options,
                            std::ostream& notes);

// The template's surface for vertex positions `vertices` (one row per tet-mesh vertex): its
// boundary triangles over the vertices up to the last one they use. TetGen puts the surface's
// vertices first, so for a meshed surface this is that surface, in its own vertex order.
Mesh template_surface(const Mesh& tet_mesh, const Vertices& vertices);

}  // namespace pf
