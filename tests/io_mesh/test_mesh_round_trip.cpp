// Every format re-reads what it wrote: same vertices in the same order, same faces.
#include "io/mesh/mesh_io.h"
#include "mesh_test_support.h"

#include <gtest/gtest.h>

namespace pf {
namespace {

using test::absent_path;
using test::cube_of_five_tets;
using test::octahedron;

Vertices as_floats(const Vertices& vertices) { return vertices.cast<float>().cast<double>(); }

Mesh write_and_read(const std::string& name, const Mesh& mesh) {
  const std::string path = absent_path(name).string();
  write_mesh(path, mesh);
  return read_mesh(path);
}

class ExactSurfaceRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(ExactSurfaceRoundTrip, KeepsVerticesBitForBitAndFaces) {
  const Mesh mesh = octahedron();
  const Mesh read = write_and_read(std::string("octahedron") + GetParam(), mesh);
  EXPECT_EQ(read.vertices, mesh.vertices);
  EXPECT_EQ(read.triangles, mesh.triangles);
  EXPECT_EQ(read.tets.rows(), 0);
}

INSTANTIATE_TEST_SUITE_P(Formats, ExactSurfaceRoundTrip,
                         ::testing::Values(".obj", ".vtk", ".vtp", ".vtu"));

TEST(PlyRoundTrip, KeepsVerticesToFloatPrecisionAndFaces) {
  const Mesh mesh = octahedron();
  const Mesh read = write_and_read("octahedron.ply", mesh);
  EXPECT_EQ(read.vertices, as_floats(mesh.vertices));
  EXPECT_EQ(read.triangles, mesh.triangles);
}

TEST(StlRoundTrip, KeepsTheGeometryOfEveryTriangle) {
  const Mesh mesh = octahedron();
  const Mesh read = write_and_read("octahedron.stl", mesh);
  ASSERT_EQ(read.triangles.rows(), mesh.triangles.rows());
  ASSERT_EQ(read.vertices.rows(), 6);  // corners shared by triangles are merged again
  const Vertices expected = as_floats(mesh.vertices);
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(read.vertices.row(read.triangles(t, c)), expected.row(mesh.triangles(t, c)));
    }
  }
}

TEST(StlRoundTrip, WritesTheBoundaryOfATetMesh) {
  const Mesh cube = cube_of_five_tets();
  const Mesh read = write_and_read("cube_boundary.stl", cube);
  EXPECT_EQ(read.triangles.rows(), 12);
  EXPECT_EQ(read.vertices.rows(), 8);
  EXPECT_EQ(read.tets.rows(), 0);
}

class ExactTetRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(ExactTetRoundTrip, KeepsVerticesBitForBitAndTets) {
  const Mesh cube = cube_of_five_tets();
  const Mesh read = write_and_read(std::string("cube") + GetParam(), cube);
  EXPECT_EQ(read.vertices, cube.vertices);
  EXPECT_EQ(read.tets, cube.tets);
}

INSTANTIATE_TEST_SUITE_P(Formats, ExactTetRoundTrip,
                         ::testing::Values(".vtu", ".vtk", ".node", ".ele", ".veg"));

class BoundaryRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(BoundaryRoundTrip, KeepsTheBoundaryTrianglesOfATetMesh) {
  const Mesh cube = cube_of_five_tets();
  ASSERT_EQ(cube.triangles.rows(), 12);
  const Mesh read = write_and_read(std::string("cube_with_boundary") + GetParam(), cube);
  EXPECT_EQ(read.tets, cube.tets);
  EXPECT_EQ(read.triangles, cube.triangles);
}

INSTANTIATE_TEST_SUITE_P(Formats, BoundaryRoundTrip, ::testing::Values(".vtu", ".vtk"));

TEST(TetGenRoundTrip, WritesBothFilesOfThePairOneBased) {
  const std::string ele = absent_path("pair.ele").string();
  const std::string node = absent_path("pair.node").string();
  write_mesh(ele, cube_of_five_tets());
  const std::string nodes = test::read_text(node);
  const std::string elements = test::read_text(ele);
  EXPECT_NE(nodes.find("SPACE=LPS"), std::string::npos);
  EXPECT_NE(nodes.find("\n8 3 0 0\n1 "), std::string::npos) << nodes;
  EXPECT_NE(elements.find("\n5 4 0\n1 2 3 5 8\n"), std::string::npos) << elements;
  EXPECT_EQ(read_mesh(node).tets, read_mesh(ele).tets);
}

TEST(ObjRoundTrip, KeepsTextureCoordinates) {
  Mesh mesh = octahedron();
  mesh.uvs.resize(4, 2);
  mesh.uvs << 0.1, 0.2, 0.9, 0.2, 0.5, 1.0 / 3.0, 0.5, 0.7;
  mesh.uv_triangles.resize(8, 3);
  mesh.uv_triangles << 0, 1, 2, 1, 0, 2, 0, 1, 3, 1, 0, 3, 2, 1, 3, 0, 2, 3, 3, 2, 1, 0, 1, 2;
  const Mesh read = write_and_read("textured.obj", mesh);
  EXPECT_EQ(read.vertices, mesh.vertices);
  EXPECT_EQ(read.triangles, mesh.triangles);
  EXPECT_EQ(read.uvs, mesh.uvs);
  EXPECT_EQ(read.uv_triangles, mesh.uv_triangles);
}

Mesh cube_with_data() {
  Mesh cube = cube_of_five_tets();
  Eigen::MatrixXd strain(5, 6);
  for (int t = 0; t < 5; ++t) {
    for (int k = 0; k < 6; ++k) strain(t, k) = (t + 1) * 0.1 + k / 7.0;
  }
  cube.cell_data["s"] = strain;
  cube.point_data["displacement"] = cube.vertices * (1.0 / 9.0);
  cube.point_data["weight"] = Eigen::VectorXd::LinSpaced(8, -1.0, 2.5);
  return cube;
}

class DataRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(DataRoundTrip, KeepsPointAndCellArrays) {
  const Mesh cube = cube_with_data();
  const Mesh read = write_and_read(std::string("cube_with_data") + GetParam(), cube);
  EXPECT_EQ(read.tets, cube.tets);
  ASSERT_EQ(read.cell_data.count("s"), 1u);
  EXPECT_EQ(read.cell_data.at("s"), cube.cell_data.at("s"));
  ASSERT_EQ(read.point_data.count("displacement"), 1u);
  EXPECT_EQ(read.point_data.at("displacement"), cube.point_data.at("displacement"));
  ASSERT_EQ(read.point_data.count("weight"), 1u);
  EXPECT_EQ(read.point_data.at("weight"), cube.point_data.at("weight"));
}

INSTANTIATE_TEST_SUITE_P(Formats, DataRoundTrip, ::testing::Values(".vtu", ".vtk"));

TEST(VtpRoundTrip, KeepsPerTriangleCellData) {
  Mesh mesh = octahedron();
  mesh.cell_data["area_change"] = Eigen::VectorXd::LinSpaced(8, 0.5, 1.5);
  const Mesh read = write_and_read("octahedron_with_data.vtp", mesh);
  ASSERT_EQ(read.cell_data.count("area_change"), 1u);
  EXPECT_EQ(read.cell_data.at("area_change"), mesh.cell_data.at("area_change"));
}

class SpaceHeader : public ::testing::TestWithParam<const char*> {};

TEST_P(SpaceHeader, MarksTheFileAsLps) {
  const std::string path = absent_path(std::string("space") + GetParam()).string();
  write_mesh(path, cube_of_five_tets());
  EXPECT_NE(test::read_text(path).find("SPACE=LPS"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Formats, SpaceHeader,
                         ::testing::Values(".obj", ".stl", ".ply", ".vtk", ".veg", ".node"));

TEST(MeshFileExtensions, ListsEveryFormat) {
  const std::vector<std::string> extensions = mesh_file_extensions();
  for (const char* extension :
       {".obj", ".stl", ".ply", ".vtk", ".vtp", ".vtu", ".node", ".ele", ".veg"}) {
    EXPECT_NE(std::find(extensions.begin(), extensions.end(), extension), extensions.end())
        << extension;
  }
}

TEST(ReadMesh, AcceptsUpperCaseExtensions) {
  const std::string path = absent_path("upper.OBJ").string();
  write_mesh(path, octahedron());
  EXPECT_EQ(read_mesh(path).vertices, octahedron().vertices);
}

}  // namespace
}  // namespace pf
