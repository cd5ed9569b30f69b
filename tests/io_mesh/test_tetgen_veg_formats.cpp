// TetGen .node/.ele and Vega .veg specifics: numbering, skipped sections, broken files.
#include "io/mesh/mesh_io.h"
#include "mesh_test_support.h"

#include <gtest/gtest.h>

namespace pf {
namespace {

using test::absent_path;
using test::expect_file_error;
using test::write_text;

const char* const kZeroBasedNodes =
    "# a tetrahedron and its mirror, numbered from 0\n"
    "5 3 1 1\n"
    "0 0.0 0.0 0.0 7.5 1\n"
    "1 1.0 0.0 0.0 7.5 1\n"
    "2 0.0 1.0 0.0 7.5 0  # interior\n"
    "3 0.0 0.0 1.0 7.5 1\n"
    "4 0.0 0.0 -1.0 7.5 1\n";

TEST(TetGenReader, ReadsZeroBasedFilesWithAttributesAndMarkersFromEitherFile) {
  const std::string node = absent_path("zero_based.node").string();
  const std::string ele = absent_path("zero_based.ele").string();
  write_text(node, kZeroBasedNodes);
  write_text(ele, "2 4 1\n0 0 1 2 3 -1\n1 0 2 1 4 -1\n");
  Tetrahedra tets(2, 4);
  tets << 0, 1, 2, 3, 0, 2, 1, 4;
  for (const std::string& path : {node, ele}) {
    const Mesh mesh = read_mesh(path);
    EXPECT_EQ(mesh.tets, tets);
    ASSERT_EQ(mesh.vertices.rows(), 5);
    EXPECT_EQ(mesh.vertices.row(4), Eigen::RowVector3d(0, 0, -1));
  }
}

TEST(TetGenReader, KeepsTheCornersOfTenNodeTets) {
  const std::string node = absent_path("quadratic.node").string();
  write_text(node, "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n");
  write_text(absent_path("quadratic.ele").string(), "1 10 0\n1 1 2 3 4 1 2 3 4 1 2\n");
  EXPECT_EQ(read_mesh(node).tets, (Tetrahedra(1, 4) << 0, 1, 2, 3).finished());
}

TEST(TetGenReaderErrors, ElementReferringToAMissingNodeNamesTheEleFileAndLine) {
  const std::string node = absent_path("missing_node.node").string();
  const std::string ele = absent_path("missing_node.ele").string();
  write_text(node, kZeroBasedNodes);
  write_text(ele, "2 4 0\n0 0 1 2 3\n1 0 2 1 5\n");
  expect_file_error([&] { read_mesh(node); }, ele,
                    "line 3: tetrahedron 1 refers to node 5, but the nodes are numbered 0..4");
}

TEST(TetGenReaderErrors, MissingPartnerFileIsNamed) {
  const std::string node = absent_path("lonely.node").string();
  const std::string ele = absent_path("lonely.ele").string();
  write_text(node, kZeroBasedNodes);
  expect_file_error([&] { read_mesh(node); }, ele, "cannot open");
}

TEST(TetGenReaderErrors, NodesOutOfSequenceNameTheLine) {
  const std::string node = absent_path("sequence.node").string();
  write_text(node, "3 3 0 0\n1 0 0 0\n2 1 0 0\n4 0 1 0\n");
  write_text(absent_path("sequence.ele").string(), "1 4 0\n1 1 2 3 3\n");
  expect_file_error([&] { read_mesh(node); }, node,
                    "line 4: node number 4 out of sequence (expected 3)");
}

TEST(TetGenReaderErrors, TooFewNodesForTheHeader) {
  const std::string node = absent_path("few.node").string();
  write_text(node, "4 3 0 0\n1 0 0 0\n2 1 0 0\n");
  write_text(absent_path("few.ele").string(), "1 4 0\n1 1 2 3 4\n");
  expect_file_error([&] { read_mesh(node); }, node, "the file ends after 2 of 4 nodes");
}

const char* const kVegWithMaterial =
    "# Vega mesh with extras\n"
    "*VERTICES\n"
    "5 3 0 0\n"
    "1 0 0 0\n2 1, 0, 0\n3 0 1 0\n4 0 0 1\n5 0 0 -1\n"
    "\n*ELEMENTS\nTET\n2 4 0\n1 1 2 3 4\n2 1 3 2 5\n"
    "*MATERIAL muscle\nENU, 1000, 10000, 0.45\n"
    "*REGION\nallElements, muscle\n";

TEST(VegReader, ReadsVerticesAndTetsAndSkipsMaterialsAndRegions) {
  const std::string path = absent_path("with_material.veg").string();
  write_text(path, kVegWithMaterial);
  const Mesh mesh = read_mesh(path);
  EXPECT_EQ(mesh.vertices.rows(), 5);
  EXPECT_EQ(mesh.vertices.row(1), Eigen::RowVector3d(1, 0, 0));
  EXPECT_EQ(mesh.tets, (Tetrahedra(2, 4) << 0, 1, 2, 3, 0, 2, 1, 4).finished());
}

struct BrokenVeg {
  const char* name;
  const char* text;
  const char* problem;
};

class VegReaderErrors : public ::testing::TestWithParam<BrokenVeg> {};

TEST_P(VegReaderErrors, NameTheFileTheLineAndTheProblem) {
  const std::string path = absent_path(GetParam().name).string();
  write_text(path, GetParam().text);
  expect_file_error([&] { read_mesh(path); }, path, GetParam().problem);
}

INSTANTIATE_TEST_SUITE_P(
    BrokenFiles, VegReaderErrors,
    ::testing::Values(
        BrokenVeg{"vertex_out_of_range.veg",
                  "*VERTICES\n4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n"
                  "*ELEMENTS\nTET\n1 4 0\n1 1 2 3 9\n",
                  "line 10: element 1 refers to vertex 9, but the vertices are numbered 1..4"},
        BrokenVeg{"cubic.veg",
                  "*VERTICES\n1 3 0 0\n1 0 0 0\n*ELEMENTS\nCUBIC\n1 8 0\n1 1 1 1 1 1 1 1 1\n",
                  "line 5: element type 'CUBIC' is not supported"},
        BrokenVeg{"truncated.veg", "*VERTICES\n4 3 0 0\n1 0 0 0\n2 1 0 0\n",
                  "the section ends after 2 of 4 vertices"},
        BrokenVeg{"no_elements.veg", "*VERTICES\n1 3 0 0\n1 0 0 0\n", "no *ELEMENTS section"},
        BrokenVeg{"garbage.veg", "this is not a mesh\n", "line 1: expected a section"},
        BrokenVeg{"include.veg", "*INCLUDE other.veg\n", "line 1: *INCLUDE is not supported"}));

TEST(TetOnlyFormats, RefuseASurface) {
  for (const char* name : {"surface.veg", "surface.node", "surface.ele"}) {
    const std::string path = absent_path(name).string();
    expect_file_error([&] { write_mesh(path, test::octahedron()); }, path,
                      "holds tetrahedral meshes only");
  }
}

}  // namespace
}  // namespace pf
