#include "core/types/mesh.h"

#include <stdexcept>

namespace pf {

Eigen::Matrix<double, 2, 3> bounding_box(const Vertices& vertices) {
  Eigen::Matrix<double, 2, 3> box;
  if (vertices.rows() == 0) {
    box.setZero();
    return box;
  }
  box.row(0) = vertices.colwise().minCoeff();
  box.row(1) = vertices.colwise().maxCoeff();
  return box;
}

double bounding_box_diagonal(const Vertices& vertices) {
  const auto box = bounding_box(vertices);
  return (box.row(1) - box.row(0)).norm();
}

namespace {
template <typename Indices>
void check_indices(const Indices& indices, Eigen::Index count, const std::string& what,
                   const char* kind) {
  if (indices.size() == 0) return;
  if (indices.minCoeff() < 0 || indices.maxCoeff() >= count) {
    throw std::invalid_argument(what + ": " + kind + " refer to vertex " +
                                std::to_string(indices.maxCoeff()) + " but there are only " +
                                std::to_string(count) + " vertices");
  }
}
}  // namespace

void validate_mesh(const Mesh& mesh, const std::string& what) {
  if (!mesh.vertices.allFinite()) {
    throw std::invalid_argument(what + ": vertex coordinates contain NaN or infinity");
  }
  check_indices(mesh.triangles, mesh.vertices.rows(), what, "triangles");
  check_indices(mesh.tets, mesh.vertices.rows(), what, "tetrahedra");
  if (mesh.has_uvs()) {
    if (mesh.uv_triangles.rows() != mesh.triangles.rows()) {
      throw std::invalid_argument(what + ": texture coordinates are given for " +
                                  std::to_string(mesh.uv_triangles.rows()) + " of " +
                                  std::to_string(mesh.triangles.rows()) + " triangles");
    }
    check_indices(mesh.uv_triangles, mesh.uvs.rows(), what, "texture triangles");
  }
}

}  // namespace pf
