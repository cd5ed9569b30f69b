// Vega FEM's .veg: *VERTICES and *ELEMENTS (TET), 1-based. Materials, regions, sets and other
// sections are skipped; *INCLUDE is refused (the included file may hold the geometry).
#include "io/atomic_file.h"
#include "io/file_error.h"
#include "io/mesh/mesh_formats.h"
#include "io/mesh/text_lines.h"

namespace pf::mesh_formats {

namespace {

bool is_section(const TextLines& lines) { return lines[0].front() == '*'; }

// Reads the "<count> <columns> ..." line after a section keyword.
long read_count(TextLines& lines, const char* what) {
  if (!lines.next() || is_section(lines)) {
    lines.fail(std::string("expected the number of ") + what);
  }
  return lines.count(0, what);
}

// Reads `count` lines "<1-based number> <values...>", calling read_row(row) for each.
template <typename ReadRow>
void read_numbered_rows(TextLines& lines, long count, const char* what, ReadRow read_row) {
  for (long row = 0; row < count; ++row) {
    if (!lines.next() || is_section(lines)) {
      lines.fail("the section ends after " + std::to_string(row) + " of " + std::to_string(count) +
                 " " + what);
    }
    if (lines.integer(0) != row + 1) {
      lines.fail(std::string(what) + " are numbered 1, 2, ...; expected " +
                 std::to_string(row + 1) + ", found " + std::string(lines[0]));
    }
    read_row(row);
  }
}

void read_vertices(TextLines& lines, Mesh& mesh) {
  const long count = read_count(lines, "vertices");
  mesh.vertices.resize(count, 3);
  read_numbered_rows(lines, count, "vertices", [&](long v) {
    for (int c = 0; c < 3; ++c) mesh.vertices(v, c) = lines.number(1 + static_cast<std::size_t>(c));
  });
}

void read_elements(TextLines& lines, Mesh& mesh) {
  if (!lines.next() || is_section(lines)) lines.fail("expected the element type (TET)");
  if (lines[0] != "TET") {
    lines.fail("element type '" + std::string(lines[0]) + "' is not supported; only TET");
  }
  const long count = read_count(lines, "elements");
  mesh.tets.resize(count, 4);
  read_numbered_rows(lines, count, "elements", [&](long t) {
    for (int c = 0; c < 4; ++c) {
      const long vertex = lines.integer(1 + static_cast<std::size_t>(c));
      if (vertex < 1 || vertex > mesh.vertices.rows()) {
        lines.fail("element " + std::to_string(t + 1) + " refers to vertex " +
                   std::to_string(vertex) + ", but the vertices are numbered 1.." +
                   std::to_string(mesh.vertices.rows()));
      }
      mesh.tets(t, c) = static_cast<int>(vertex - 1);
    }
  });
}

}  // namespace

Mesh read_veg(const std::string& path) {
  const std::string text = read_text_file(path);
  TextLines lines(path, text, '#', " \t\r\v\f,");
  Mesh mesh;
  bool have_line = lines.next();
  while (have_line) {
    if (!is_section(lines))
      lines.fail("expected a section such as *VERTICES, found '" +
                 std::string(lines[0].substr(0, 40)) + "'");
    const std::string_view section = lines[0];
    if (section == "*VERTICES") {
      read_vertices(lines, mesh);
    } else if (section == "*ELEMENTS") {
      if (mesh.vertices.rows() == 0) lines.fail("*ELEMENTS before *VERTICES");
      read_elements(lines, mesh);
    } else if (section == "*INCLUDE") {
      lines.fail("*INCLUDE is not supported");
    }
    // Skip the rest of this section (e.g. the lines of *MATERIAL or *REGION).
    while ((have_line = lines.next()) && !is_section(lines)) {
      if (section == "*VERTICES" || section == "*ELEMENTS") {
        lines.fail("more rows than the section announces");
      }
    }
  }
  if (mesh.vertices.rows() == 0) throw FileError(path, "no *VERTICES section");
  if (mesh.tets.rows() == 0) throw FileError(path, "no *ELEMENTS section");
  return mesh;
}

void write_veg(const std::string& path, const Mesh& mesh) {
  require_tetrahedra(path, mesh);
  write_file_atomically(path, [&](std::ostream& out) {
    out << "# Vega mesh file written by PlasticFit\n# " << kSpaceTag << "\n\n*VERTICES\n"
        << mesh.vertices.rows() << " 3 0 0\n";
    write_numbered_vertices(out, mesh.vertices);
    out << "\n*ELEMENTS\nTET\n" << mesh.tets.rows() << " 4 0\n";
    write_numbered_tets(out, mesh.tets);
  });
}

}  // namespace pf::mesh_formats
