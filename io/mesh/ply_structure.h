#pragma once
// A check of a PLY file's layout before VTK reads it: vtkPLYReader (VTK 9.1) crashes on
// truncated files instead of reporting them.
#include <string>

namespace pf::mesh_formats {

// Throws FileError naming `path` when the header is malformed or the body is shorter than the
// header announces (ASCII, binary little- or big-endian).
void check_ply_structure(const std::string& path);

}  // namespace pf::mesh_formats
