#include "io/mesh/mesh_io.h"

#include "io/file_error.h"
#include "io/mesh/mesh_formats.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <sys/stat.h>

namespace pf {

namespace {

struct MeshFormat {
  const char* extension;
  Mesh (*read)(const std::string& path);
  void (*write)(const std::string& path, const Mesh& mesh);
};

using namespace mesh_formats;
constexpr MeshFormat kFormats[] = {
    {".obj", read_obj, write_obj},        {".stl", read_stl, write_stl},
    {".ply", read_ply, write_ply},        {".vtk", read_vtk_legacy, write_vtk_legacy},
    {".vtp", read_vtp, write_vtp},        {".vtu", read_vtu, write_vtu},
    {".node", read_tetgen, write_tetgen}, {".ele", read_tetgen, write_tetgen},
    {".veg", read_veg, write_veg},
};

std::string lower_case_extension(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string extension = path.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

const MeshFormat& format_of(const std::string& path) {
  const std::string extension = lower_case_extension(path);
  for (const MeshFormat& format : kFormats) {
    if (extension == format.extension) return format;
  }
  std::string known;
  for (const MeshFormat& format : kFormats) known += std::string(" ") + format.extension;
  throw FileError(path, (extension.empty() ? std::string("no file extension")
                                           : "unknown mesh file extension '" + extension + "'") +
                            "; known:" + known);
}

void require_readable_file(const std::string& path) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0) {
    throw FileError(path, std::string("cannot open: ") + std::strerror(errno));
  }
  if (S_ISDIR(status.st_mode)) throw FileError(path, "is a directory, not a mesh file");
  if (status.st_size == 0) throw FileError(path, "the file is empty");
}

// Data arrays must have one row per vertex / per cell, or the writers would read past them.
void require_consistent_data(const std::string& path, const Mesh& mesh) {
  for (const auto& [name, values] : mesh.point_data) {
    if (values.rows() != mesh.vertices.rows()) {
      throw FileError(path, "point array '" + name + "' has " + std::to_string(values.rows()) +
                                " rows for " + std::to_string(mesh.vertices.rows()) + " vertices");
    }
  }
  const Eigen::Index cells = mesh.has_tets() ? mesh.tets.rows() : mesh.triangles.rows();
  for (const auto& [name, values] : mesh.cell_data) {
    if (values.rows() != cells) {
      throw FileError(path, "cell array '" + name + "' has " + std::to_string(values.rows()) +
                                " rows for " + std::to_string(cells) +
                                (mesh.has_tets() ? " tetrahedra" : " triangles"));
    }
  }
}

void validate_mesh_of_file(const std::string& path, const Mesh& mesh) {
  if (mesh.vertices.rows() == 0) throw FileError(path, "the mesh has no vertices");
  try {
    validate_mesh(mesh, "invalid mesh");
  } catch (const std::invalid_argument& error) {
    throw FileError(path, error.what());
  }
  require_consistent_data(path, mesh);
}

}  // namespace

Mesh read_mesh(const std::string& path) {
  const MeshFormat& format = format_of(path);
  require_readable_file(path);
  Mesh mesh = format.read(path);
  validate_mesh_of_file(path, mesh);
  return mesh;
}

void write_mesh(const std::string& path, const Mesh& mesh) {
  const MeshFormat& format = format_of(path);
  validate_mesh_of_file(path, mesh);
  format.write(path, mesh);
}

std::vector<std::string> mesh_file_extensions() {
  std::vector<std::string> extensions;
  for (const MeshFormat& format : kFormats) extensions.emplace_back(format.extension);
  return extensions;
}

}  // namespace pf
