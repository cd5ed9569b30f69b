#include "io/file_error.h"
#include "io/mesh/mesh_formats.h"

namespace pf::mesh_formats {

const Triangles& surface_to_write(const std::string& path, const Mesh& mesh) {
  if (mesh.has_tets() && mesh.triangles.rows() == 0) {
    throw FileError(path,
                    "this format holds surfaces only, and the tetrahedral mesh has no boundary "
                    "triangles: extract its surface first, or write .vtu, .vtk, .node/.ele or "
                    ".veg");
  }
  return mesh.triangles;
}

void require_tetrahedra(const std::string& path, const Mesh& mesh) {
  if (!mesh.has_tets()) {
    throw FileError(path,
                    "this format holds tetrahedral meshes only, and the mesh is a surface: "
                    "write .obj, .stl, .ply, .vtp, .vtk or .vtu instead");
  }
}

}  // namespace pf::mesh_formats
