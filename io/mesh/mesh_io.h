#pragma once
// Reading and writing surface and tetrahedral meshes, keeping vertex order.
// Formats by extension (case-insensitive): .obj .stl .ply .vtk .vtp .vtu, TetGen .node/.ele,
// Vega .veg. What each format keeps:
// - .obj: vertices, triangles, texture coordinates (vt; kept only when every face has them).
//   Polygons are fan-triangulated around their first corner; normals, groups and materials
//   are ignored.
// - .stl: geometry only. STL repeats corners per triangle: exactly equal coordinates become one
//   vertex, numbered in order of first appearance (so vertex order is the triangles' order).
//   Reads ASCII and binary (the announced size decides, even after a "solid" header); writes
//   binary, in floats.
// - .ply (floats), .vtp: vertices and triangles; .vtp also point and per-triangle cell arrays.
// - .vtu, .vtk: tets as VTK_TETRA cells with the boundary triangles in the field array
//   "boundary_triangles" (3 ints per triangle), or triangles as VTK_TRIANGLE cells; point and
//   cell arrays (cell arrays per tet, or per triangle for a surface). On reading, quads and
//   polygons are fan-triangulated, strips split, vertex and line cells ignored; other cells
//   (hexahedra, wedges, quadratic cells, ...) are an error naming the cell type.
// - .node/.ele: vertices and tets; reading either file reads both. Numbering starts at the
//   first node's number (0 or 1); written 1-based, as TetGen does by default.
// - .veg: *VERTICES and *ELEMENTS TET (1-based); other sections (*MATERIAL, ...) are skipped.
// Surface formats write a tet mesh's boundary triangles; tet formats refuse surfaces. Texture
// coordinates are only kept by .obj, data arrays only by .vtp/.vtu/.vtk. The header, a comment
// or (.vtp/.vtu) a field string array "SPACE" says SPACE=LPS.
#include "core/types/mesh.h"

#include <string>
#include <vector>

namespace pf {

// Throws FileError naming the file and the problem (and the line, for text formats) for a
// missing, empty, broken or unsupported file. The mesh returned passes validate_mesh.
Mesh read_mesh(const std::string& path);

// Writes atomically (the old file survives a failed write). Throws FileError on failure, for an
// invalid mesh, when the target exists but is not a regular file (a device, a FIFO), or when
// the format cannot hold the mesh (a tet mesh without boundary triangles to a surface format,
// a surface to .node/.ele/.veg).
void write_mesh(const std::string& path, const Mesh& mesh);

// Extensions read_mesh and write_mesh understand, lower case with the dot (".obj", ".stl",
// ...); a file dialog filter is "*" + each.
std::vector<std::string> mesh_file_extensions();

}  // namespace pf
