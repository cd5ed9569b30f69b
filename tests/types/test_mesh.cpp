// The mesh type's checks and measures: the bounding box and its diagonal (the organ "size" the
// defaults scale with), and validate_mesh's errors, which name the mesh and what is wrong.
#include "core/types/mesh.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

namespace pf {
namespace {

Mesh tet() {
  Mesh m;
  m.vertices.resize(4, 3);
  m.vertices << 0, 0, 0, 30, 0, 0, 0, 40, 0, 0, 0, 120;
  m.tets.resize(1, 4);
  m.tets << 0, 1, 2, 3;
  m.triangles.resize(1, 3);
  m.triangles << 0, 2, 1;
  return m;
}

std::string validation_error(const Mesh& m) {
  try {
    validate_mesh(m, "template.vtu");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Mesh, BoundingBoxAndItsDiagonalInMillimetres) {
  const Mesh m = tet();
  const Eigen::Matrix<double, 2, 3> box = bounding_box(m.vertices);
  EXPECT_EQ(Eigen::RowVector3d(box.row(0)), Eigen::RowVector3d(0, 0, 0));
  EXPECT_EQ(Eigen::RowVector3d(box.row(1)), Eigen::RowVector3d(30, 40, 120));
  EXPECT_DOUBLE_EQ(bounding_box_diagonal(m.vertices), 130.0);
  EXPECT_EQ(bounding_box_diagonal(Vertices()), 0.0);
}

TEST(Mesh, PositionVectorIsAViewOfTheVerticesVertexMajor) {
  const Mesh m = tet();
  const Eigen::Map<const Eigen::VectorXd> x = as_position_vector(m.vertices);
  ASSERT_EQ(x.size(), 12);
  EXPECT_EQ(x.data(), m.vertices.data());
  EXPECT_EQ(x(3 * 3 + 2), 120.0);  // vertex 3, z
}

TEST(Mesh, ValidationNamesTheMeshAndTheProblem) {
  EXPECT_EQ(validation_error(tet()), "");
  Mesh m = tet();
  m.vertices(2, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(validation_error(m), "template.vtu: vertex coordinates contain NaN or infinity");
  m = tet();
  m.tets(0, 3) = 7;
  EXPECT_EQ(validation_error(m),
            "template.vtu: tetrahedra refer to vertex 7 but there are only 4 vertices");
  m = tet();
  m.triangles(0, 1) = 4;
  EXPECT_EQ(validation_error(m),
            "template.vtu: triangles refer to vertex 4 but there are only 4 vertices");
  m = tet();
  m.triangles(0, 0) = -1;
  EXPECT_THROW(validate_mesh(m, "template.vtu"), std::invalid_argument);
  m = tet();
  m.uvs.resize(3, 2);
  m.uvs.setZero();
  m.uv_triangles.resize(2, 3);
  m.uv_triangles.setZero();
  EXPECT_NE(validation_error(m).find("texture coordinates are given for 2 of 1 triangles"),
            std::string::npos);
}

}  // namespace
}  // namespace pf
