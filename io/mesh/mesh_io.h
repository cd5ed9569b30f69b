#pragma once
// Reading and writing surface and tetrahedral meshes, keeping vertex order.
// Formats by extension: .obj .stl .ply .vtk .vtp .vtu, TetGen .node/.ele, Vega .veg.
#include "core/mesh.h"

#include <string>
#include <vector>

namespace pf {

// Throws FileError naming the file and the problem for a missing, broken or unsupported file.
Mesh read_mesh(const std::string& path);

// Writes atomically (the old file survives a failed write). Throws FileError on failure, or
// when the format cannot hold the mesh (e.g. tets to .stl: write the surface instead).
void write_mesh(const std::string& path, const Mesh& mesh);

// Extensions read_mesh understands, for file dialogs ("*.obj *.stl ...").
std::vector<std::string> mesh_file_extensions();

}  // namespace pf
