#pragma once
// Plain mesh data shared by the engine, the file readers and the viewers.
// Positions are millimetres in the scan's LPS space; indices are 0-based.
#include <Eigen/Core>

#include <map>
#include <string>

namespace pf {

using Vertices = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;
using Tetrahedra = Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>;
using TexCoords = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;

// A surface (triangles), a tetrahedral mesh (tets, with its boundary in `triangles` when known),
// or both. Vertex order is meaningful: results are written back in the template's order.
struct Mesh {
  Vertices vertices;
  Triangles triangles;
  Tetrahedra tets;
  // Optional texture coordinates (OBJ `vt`): per-corner indices into `uvs`, one row per triangle.
  TexCoords uvs;
  Triangles uv_triangles;
  // Named per-vertex and per-cell arrays (one row per vertex / per tet, or per triangle when
  // there are no tets), e.g. the plastic strain `s` with 6 columns.
  std::map<std::string, Eigen::MatrixXd> point_data;
  std::map<std::string, Eigen::MatrixXd> cell_data;

  bool has_tets() const { return tets.rows() > 0; }
  bool has_uvs() const { return uv_triangles.rows() > 0; }
};

// The vertices as one 3n vector (x[3 v + i], vertex-major), the layout of the engine's shapes;
// a view, not a copy.
inline Eigen::Map<const Eigen::VectorXd> as_position_vector(const Vertices& vertices) {
  return {vertices.data(), vertices.size()};
}

// Axis-aligned bounds of the vertices: row 0 minimum, row 1 maximum.
Eigen::Matrix<double, 2, 3> bounding_box(const Vertices& vertices);

// Length of the bounding-box diagonal: the "size" of an organ, used to scale defaults.
double bounding_box_diagonal(const Vertices& vertices);

// Throws std::invalid_argument naming `what` when an index is out of range or a value is not
// finite.
void validate_mesh(const Mesh& mesh, const std::string& what);

}  // namespace pf
