// OBJ specifics: face index forms, relative indices, polygons, texture coordinates, errors.
#include "io/mesh/mesh_io.h"
#include "mesh_test_support.h"

#include <gtest/gtest.h>

namespace pf {
namespace {

using test::absent_path;
using test::expect_file_error;
using test::write_text;

Mesh read_obj_text(const std::string& name, const std::string& text) {
  const std::string path = absent_path(name).string();
  write_text(path, text);
  return read_mesh(path);
}

TEST(ObjReader, UnderstandsEveryFaceFormAndIgnoresNormalsGroupsAndMaterials) {
  const Mesh mesh = read_obj_text("forms.obj",
                                  "# exported by somebody\n"
                                  "mtllib scene.mtl\no square\n"
                                  "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0 1.0\n"
                                  "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                  "vn 0 0 1\ng top\nusemtl skin\ns off\n"
                                  "f 1/1/1 2/2/1 3/3/1\r\n"
                                  "f 1/1 3/3 4/4\n");
  Vertices vertices(4, 3);
  vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  EXPECT_EQ(mesh.vertices, vertices);
  Triangles triangles(2, 3);
  triangles << 0, 1, 2, 0, 2, 3;
  EXPECT_EQ(mesh.triangles, triangles);
  EXPECT_EQ(mesh.uv_triangles, triangles);
  EXPECT_EQ(mesh.uvs.rows(), 4);
}

TEST(ObjReader, ResolvesNegativeIndicesRelativeToTheVerticesSoFar) {
  const Mesh mesh = read_obj_text("relative.obj",
                                  "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3//1 -2//1 -1//1\n"
                                  "v 0 0 1\nf -4 -3 -1\n");
  Triangles triangles(2, 3);
  triangles << 0, 1, 2, 0, 1, 3;
  EXPECT_EQ(mesh.triangles, triangles);
  EXPECT_FALSE(mesh.has_uvs());
}

TEST(ObjReader, FanTriangulatesPolygonsAroundTheirFirstCorner) {
  const Mesh mesh = read_obj_text("pentagon.obj",
                                  "v 1 0 0\nv 0.3 0.95 0\nv -0.8 0.6 0\nv -0.8 -0.6 0\n"
                                  "v 0.3 -0.95 0\nf 1 2 3 4 5\n");
  Triangles triangles(3, 3);
  triangles << 0, 1, 2, 0, 2, 3, 0, 3, 4;
  EXPECT_EQ(mesh.triangles, triangles);
}

TEST(ObjReader, DropsTextureCoordinatesWhenSomeFacesHaveNone) {
  const Mesh mesh = read_obj_text("partial_uvs.obj",
                                  "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                  "f 1/1 2/2 3/3\nf 1 2 4\n");
  EXPECT_EQ(mesh.triangles.rows(), 2);
  EXPECT_FALSE(mesh.has_uvs());
}

TEST(ObjReader, ReadsTheSpaceCommentItWrote) {
  const std::string path = absent_path("space_comment.obj").string();
  write_mesh(path, test::octahedron());
  EXPECT_EQ(test::read_text(path).rfind("# PlasticFit mesh\n# SPACE=LPS\nv ", 0), 0u);
  EXPECT_EQ(read_mesh(path).vertices, test::octahedron().vertices);
}

struct BrokenObj {
  const char* name;
  const char* text;
  const char* problem;
};

class ObjReaderErrors : public ::testing::TestWithParam<BrokenObj> {};

TEST_P(ObjReaderErrors, NameTheFileTheLineAndTheProblem) {
  const std::string path = absent_path(GetParam().name).string();
  write_text(path, GetParam().text);
  expect_file_error([&] { read_mesh(path); }, path, GetParam().problem);
}

INSTANTIATE_TEST_SUITE_P(
    BrokenFiles, ObjReaderErrors,
    ::testing::Values(
        BrokenObj{"index_out_of_range.obj", "v 0 0 0\nv 1 0 0\n\nv 0 1 0\nf 1 2 4\n",
                  "line 5: face refers to vertex 4 but 3 vertices are defined before it"},
        BrokenObj{"index_zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "line 4: face"},
        BrokenObj{"relative_too_far.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", "line 4"},
        BrokenObj{"texture_out_of_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n",
                  "line 5: face refers to texture coordinate 2"},
        BrokenObj{"bad_number.obj", "v 0 0 0\nv 1 zero 0\n",
                  "line 2: expected a number, found 'zero'"},
        BrokenObj{"short_vertex.obj", "v 0 0\n", "line 1: expected a number"},
        BrokenObj{"two_corners.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n", "line 3: a face needs"},
        BrokenObj{"garbage.obj", "<html><body>Not Found</body></html>\n",
                  "line 1: not an OBJ statement"},
        BrokenObj{"binary.obj",
                  "\x7f"
                  "ELF\x02\x01\x01",
                  "line 1: not an OBJ statement"},
        BrokenObj{"no_vertices.obj", "# nothing but a comment\n", "no vertices"}));

}  // namespace
}  // namespace pf
