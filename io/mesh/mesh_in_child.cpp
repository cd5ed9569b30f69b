#include "io/mesh/mesh_in_child.h"

#include "io/isolated_read.h"

namespace pf::mesh_formats {

namespace {

template <typename Matrix>
void write_matrix(ByteWriter& out, const Matrix& m) {
  out.value<std::int64_t>(m.rows());
  out.value<std::int64_t>(m.cols());
  out.bytes(m.data(), sizeof(typename Matrix::Scalar) * static_cast<std::size_t>(m.size()));
}

template <typename Matrix>
Matrix read_matrix(ByteReader& in) {
  const auto rows = in.value<std::int64_t>();
  const auto cols = in.value<std::int64_t>();
  Matrix m(rows, cols);
  in.bytes(m.data(), sizeof(typename Matrix::Scalar) * static_cast<std::size_t>(m.size()));
  return m;
}

void write_arrays(ByteWriter& out, const std::map<std::string, Eigen::MatrixXd>& arrays) {
  out.value<std::uint64_t>(arrays.size());
  for (const auto& [name, values] : arrays) {
    out.text(name);
    write_matrix(out, values);
  }
}

std::map<std::string, Eigen::MatrixXd> read_arrays(ByteReader& in) {
  std::map<std::string, Eigen::MatrixXd> arrays;
  const auto count = in.value<std::uint64_t>();
  for (std::uint64_t a = 0; a < count; ++a) {
    std::string name = in.text();
    arrays[std::move(name)] = read_matrix<Eigen::MatrixXd>(in);
  }
  return arrays;
}

}  // namespace

Mesh read_mesh_in_child(const std::string& path, const std::string& reader,
                        const std::function<Mesh()>& read) {
  const std::string bytes = read_in_child(path, reader, [&](ByteWriter& out) {
    const Mesh mesh = read();
    write_matrix(out, mesh.vertices);
    write_matrix(out, mesh.triangles);
    write_matrix(out, mesh.tets);
    write_matrix(out, mesh.uvs);
    write_matrix(out, mesh.uv_triangles);
    write_arrays(out, mesh.point_data);
    write_arrays(out, mesh.cell_data);
  });
  ByteReader in(bytes);
  Mesh mesh;
  mesh.vertices = read_matrix<Vertices>(in);
  mesh.triangles = read_matrix<Triangles>(in);
  mesh.tets = read_matrix<Tetrahedra>(in);
  mesh.uvs = read_matrix<TexCoords>(in);
  mesh.uv_triangles = read_matrix<Triangles>(in);
  mesh.point_data = read_arrays(in);
  mesh.cell_data = read_arrays(in);
  return mesh;
}

}  // namespace pf::mesh_formats
