// Wavefront OBJ: `v`, `vt` and `f` (v, v/vt, v/vt/vn, v//vn, negative = relative indices).
// Polygons are fan-triangulated around their first corner. Texture coordinates are kept only
// when every face has them. Normals, groups, materials and free-form statements are ignored.
#include "io/atomic_file.h"
#include "io/file_error.h"
#include "io/mesh/mesh_formats.h"
#include "io/mesh/rows_to_matrix.h"
#include "io/mesh/text_lines.h"

#include <array>
#include <charconv>
#include <set>
#include <vector>

namespace pf::mesh_formats {

namespace {

// Statements that carry nothing a Mesh holds.
const std::set<std::string_view> kIgnoredStatements = {
    "vn",     "vp",     "g",          "o",         "s",        "mtllib",   "usemtl",
    "l",      "p",      "cstype",     "deg",       "bmat",     "step",     "curv",
    "curv2",  "surf",   "parm",       "trim",      "hole",     "scrv",     "sp",
    "end",    "con",    "mg",         "bevel",     "c_interp", "d_interp", "lod",
    "maplib", "usemap", "shadow_obj", "trace_obj", "ctech",    "stech"};

struct ObjContent {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<double, 2>> uvs;
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::array<int, 3>> uv_triangles;
  bool every_face_has_uvs = true;
};

// An OBJ index (1-based, or negative counting back from the last defined element) as 0-based.
int resolve_index(const TextLines& lines, std::string_view token, std::size_t defined,
                  const char* kind, const char* kinds) {
  long index = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), index);
  if (error != std::errc() || end != token.data() + token.size()) {
    lines.fail("expected a " + std::string(kind) + " index, found '" + std::string(token) + "'");
  }
  const long resolved = index < 0 ? static_cast<long>(defined) + index : index - 1;
  if (index == 0 || resolved < 0 || resolved >= static_cast<long>(defined)) {
    lines.fail("face refers to " + std::string(kind) + " " + std::to_string(index) + " but " +
               std::to_string(defined) + " " + kinds + " are defined before it");
  }
  return static_cast<int>(resolved);
}

void read_face(const TextLines& lines, ObjContent& obj) {
  if (lines.size() < 4) lines.fail("a face needs at least 3 corners");
  std::vector<int> corners;
  std::vector<int> uv_corners;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::string_view corner = lines[i];
    const std::size_t slash = corner.find('/');
    corners.push_back(
        resolve_index(lines, corner.substr(0, slash), obj.vertices.size(), "vertex", "vertices"));
    if (slash == std::string_view::npos) continue;
    const std::string_view rest = corner.substr(slash + 1);
    const std::string_view uv = rest.substr(0, rest.find('/'));
    if (!uv.empty()) {
      uv_corners.push_back(
          resolve_index(lines, uv, obj.uvs.size(), "texture coordinate", "texture coordinates"));
    }
  }
  const bool has_uvs = uv_corners.size() == corners.size();
  if (!has_uvs && !uv_corners.empty()) {
    lines.fail("some corners of the face have texture coordinates and others do not");
  }
  obj.every_face_has_uvs = obj.every_face_has_uvs && has_uvs;
  for (std::size_t i = 2; i < corners.size(); ++i) {
    obj.triangles.push_back({corners[0], corners[i - 1], corners[i]});
    if (has_uvs) obj.uv_triangles.push_back({uv_corners[0], uv_corners[i - 1], uv_corners[i]});
  }
}

}  // namespace

Mesh read_obj(const std::string& path) {
  const std::string text = read_text_file(path);
  TextLines lines(path, text);
  ObjContent obj;
  while (lines.next()) {
    const std::string_view statement = lines[0];
    if (statement == "v") {
      obj.vertices.push_back({lines.number(1), lines.number(2), lines.number(3)});
    } else if (statement == "vt") {
      obj.uvs.push_back({lines.number(1), lines.size() > 2 ? lines.number(2) : 0.0});
    } else if (statement == "f") {
      read_face(lines, obj);
    } else if (kIgnoredStatements.count(statement) == 0) {
      lines.fail("not an OBJ statement: '" + std::string(statement.substr(0, 40)) + "'");
    }
  }
  Mesh mesh;
  mesh.vertices = rows_to_matrix<Vertices>(obj.vertices);
  mesh.triangles = rows_to_matrix<Triangles>(obj.triangles);
  if (obj.every_face_has_uvs && !obj.triangles.empty()) {
    mesh.uvs = rows_to_matrix<TexCoords>(obj.uvs);
    mesh.uv_triangles = rows_to_matrix<Triangles>(obj.uv_triangles);
  }
  return mesh;
}

void write_obj(const std::string& path, const Mesh& mesh) {
  const Triangles& triangles = surface_to_write(path, mesh);
  const bool with_uvs = mesh.has_uvs() && mesh.uv_triangles.rows() == triangles.rows();
  write_file_atomically(path, [&](std::ostream& out) {
    out << "# PlasticFit mesh\n# " << kSpaceTag << "\n";
    for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
      out << "v " << format_coordinates(mesh.vertices, v) << '\n';
    }
    if (with_uvs) {
      for (Eigen::Index t = 0; t < mesh.uvs.rows(); ++t) {
        out << "vt " << format_number(mesh.uvs(t, 0)) << ' ' << format_number(mesh.uvs(t, 1))
            << '\n';
      }
    }
    for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
      out << 'f';
      for (int c = 0; c < 3; ++c) {
        out << ' ' << triangles(f, c) + 1;
        if (with_uvs) out << '/' << mesh.uv_triangles(f, c) + 1;
      }
      out << '\n';
    }
  });
}

}  // namespace pf::mesh_formats
