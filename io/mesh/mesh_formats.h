#pragma once
// The per-format readers and writers behind read_mesh / write_mesh (internal to io/mesh).
// Readers may assume the file exists and is not empty; read_mesh validates what they return.
// Writers get a valid, non-empty mesh whose data arrays have the right number of rows.
#include "core/types/mesh.h"

#include <string>

namespace pf::mesh_formats {

Mesh read_obj(const std::string& path);
void write_obj(const std::string& path, const Mesh& mesh);

Mesh read_stl(const std::string& path);
void write_stl(const std::string& path, const Mesh& mesh);

Mesh read_ply(const std::string& path);
void write_ply(const std::string& path, const Mesh& mesh);

Mesh read_vtk_legacy(const std::string& path);
void write_vtk_legacy(const std::string& path, const Mesh& mesh);

Mesh read_vtp(const std::string& path);
void write_vtp(const std::string& path, const Mesh& mesh);

Mesh read_vtu(const std::string& path);
void write_vtu(const std::string& path, const Mesh& mesh);

// `path` is either file of the pair; both <stem>.node and <stem>.ele are read or written.
Mesh read_tetgen(const std::string& path);
void write_tetgen(const std::string& path, const Mesh& mesh);

Mesh read_veg(const std::string& path);
void write_veg(const std::string& path, const Mesh& mesh);

// The triangles a surface-only format writes: the surface, or the boundary of a tet mesh.
// Throws FileError when the mesh has tetrahedra but no boundary triangles.
const Triangles& surface_to_write(const std::string& path, const Mesh& mesh);

// Throws FileError when the mesh has no tetrahedra (for the tet-only formats).
void require_tetrahedra(const std::string& path, const Mesh& mesh);

// Text written before the data in every format with a header or comments.
inline constexpr const char* kSpaceTag = "SPACE=LPS";

}  // namespace pf::mesh_formats
