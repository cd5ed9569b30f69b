// TetGen's .node/.ele pair. Node numbering starts at the first node's number (0 or 1, as TetGen
// allows) and .ele refers to those numbers. Node attributes, boundary markers, region
// attributes and the mid-edge nodes of 10-node tets are ignored. Written 1-based, as TetGen
// itself writes by default; boundary triangles are not stored (TetGen keeps them in .face).
#include "io/atomic_file.h"
#include "io/file_error.h"
#include "io/mesh/mesh_formats.h"
#include "io/mesh/text_lines.h"

namespace pf::mesh_formats {

namespace {

std::string with_extension(const std::string& path, const char* extension) {
  const std::size_t dot = path.find_last_of('.');
  return path.substr(0, dot) + extension;
}

struct Nodes {
  Vertices vertices;
  long first_number = 0;
};

Nodes read_nodes(const std::string& path) {
  const std::string text = read_text_file(path);
  TextLines lines(path, text);
  if (!lines.next()) throw FileError(path, "no header line (<#points> 3 <#attributes> <markers>)");
  const long count = lines.count(0, "nodes");
  if (lines.size() > 1 && lines.integer(1) != 3) {
    lines.fail("only 3-dimensional nodes are supported");
  }
  Nodes nodes;
  nodes.vertices.resize(count, 3);
  for (long v = 0; v < count; ++v) {
    if (!lines.next()) {
      throw FileError(path, "the file ends after " + std::to_string(v) + " of " +
                                std::to_string(count) + " nodes");
    }
    const long number = lines.integer(0);
    if (v == 0) {
      if (number != 0 && number != 1)
        lines.fail("node numbers start at " + std::to_string(number) +
                   "; TetGen numbers from 0 or 1");
      nodes.first_number = number;
    }
    if (number != nodes.first_number + v) {
      lines.fail("node number " + std::to_string(number) + " out of sequence (expected " +
                 std::to_string(nodes.first_number + v) + ")");
    }
    for (int c = 0; c < 3; ++c) {
      nodes.vertices(v, c) = lines.number(1 + static_cast<std::size_t>(c));
    }
  }
  return nodes;
}

Tetrahedra read_elements(const std::string& path, const Nodes& nodes) {
  const std::string text = read_text_file(path);
  TextLines lines(path, text);
  if (!lines.next()) throw FileError(path, "no header line (<#tetrahedra> <4 or 10> <region>)");
  const long count = lines.count(0, "tetrahedra");
  const long corners = lines.size() > 1 ? lines.integer(1) : 4;
  if (corners != 4 && corners != 10)
    lines.fail("tetrahedra have 4 or 10 nodes, not " + std::to_string(corners));
  const long last_number = nodes.first_number + nodes.vertices.rows() - 1;
  Tetrahedra tets(count, 4);
  for (long t = 0; t < count; ++t) {
    if (!lines.next()) {
      throw FileError(path, "the file ends after " + std::to_string(t) + " of " +
                                std::to_string(count) + " tetrahedra");
    }
    for (int c = 0; c < 4; ++c) {
      const long number = lines.integer(1 + static_cast<std::size_t>(c));
      if (number < nodes.first_number || number > last_number) {
        lines.fail("tetrahedron " + std::string(lines[0]) + " refers to node " +
                   std::to_string(number) + ", but the nodes are numbered " +
                   std::to_string(nodes.first_number) + ".." + std::to_string(last_number));
      }
      tets(t, c) = static_cast<int>(number - nodes.first_number);
    }
  }
  return tets;
}

}  // namespace

Mesh read_tetgen(const std::string& path) {
  Mesh mesh;
  const Nodes nodes = read_nodes(with_extension(path, ".node"));
  mesh.vertices = nodes.vertices;
  mesh.tets = read_elements(with_extension(path, ".ele"), nodes);
  return mesh;
}

void write_tetgen(const std::string& path, const Mesh& mesh) {
  require_tetrahedra(path, mesh);
  const std::string node_path = with_extension(path, ".node");
  const std::string ele_path = with_extension(path, ".ele");
  require_replaceable(node_path);
  require_replaceable(ele_path);
  // The .ele is committed once the .node is fully written but before the .node replaces the
  // old one, so a failure in either (but for a failed rename) keeps the old pair.
  write_file_atomically(node_path, [&](std::ostream& out) {
    out << "# PlasticFit mesh, " << kSpaceTag << "\n" << mesh.vertices.rows() << " 3 0 0\n";
    write_numbered_vertices(out, mesh.vertices);
    if (!out.flush()) throw FileError(node_path, "writing failed (disk full?)");
    write_file_atomically(ele_path, [&](std::ostream& ele) {
      ele << "# PlasticFit mesh, " << kSpaceTag << "\n" << mesh.tets.rows() << " 4 0\n";
      write_numbered_tets(ele, mesh.tets);
    });
  });
}

}  // namespace pf::mesh_formats
