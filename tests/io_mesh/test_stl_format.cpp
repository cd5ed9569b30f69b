// STL specifics: ASCII/binary detection, merging of repeated corners, broken files.
#include "io/mesh/mesh_io.h"
#include "mesh_test_support.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

namespace pf {
namespace {

using test::absent_path;
using test::expect_file_error;
using test::write_text;

const char* const kTwoFacets =
    "solid two\n"
    "  facet normal 0 0 1\n    outer loop\n"
    "      vertex 0 0 0\n      vertex 1.5 0 0\n      vertex 0 2.25 0\n"
    "    endloop\n  endfacet\n"
    "  facet normal 0 0 1\r\n    outer loop\r\n"
    "      vertex 1.5 0 0\r\n      vertex 1.5 2.25 0\r\n      vertex 0 2.25 0\r\n"
    "    endloop\r\n  endfacet\r\n"
    "endsolid two\n";

TEST(StlReader, MergesEqualCornersInOrderOfFirstAppearance) {
  const std::string path = absent_path("two_facets.stl").string();
  write_text(path, kTwoFacets);
  const Mesh mesh = read_mesh(path);
  Vertices vertices(4, 3);
  vertices << 0, 0, 0, 1.5, 0, 0, 0, 2.25, 0, 1.5, 2.25, 0;
  EXPECT_EQ(mesh.vertices, vertices);
  Triangles triangles(2, 3);
  triangles << 0, 1, 2, 1, 3, 2;
  EXPECT_EQ(mesh.triangles, triangles);
}

std::string binary_stl(const std::string& header_start, const std::vector<float>& corners) {
  std::string header = header_start;
  header.resize(80, ' ');
  const std::uint32_t count = static_cast<std::uint32_t>(corners.size() / 9);
  std::string data = header + std::string(reinterpret_cast<const char*>(&count), 4);
  for (std::uint32_t t = 0; t < count; ++t) {
    const float normal[3] = {0, 0, 1};
    data += std::string(reinterpret_cast<const char*>(normal), 12);
    data += std::string(reinterpret_cast<const char*>(&corners[9 * t]), 36);
    data += std::string(2, '\0');
  }
  return data;
}

TEST(StlReader, ReadsABinaryFileWhoseHeaderStartsWithSolid) {
  const std::string path = absent_path("solid_header.stl").string();
  write_text(path, binary_stl("solid exported by a CAD tool",
                              {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}));
  const Mesh mesh = read_mesh(path);
  EXPECT_EQ(mesh.vertices.rows(), 4);
  Triangles triangles(2, 3);
  triangles << 0, 1, 2, 1, 3, 2;
  EXPECT_EQ(mesh.triangles, triangles);
}

TEST(StlWriter, WritesABinaryHeaderThatDoesNotLookLikeAscii) {
  const std::string path = absent_path("header.stl").string();
  write_mesh(path, test::octahedron());
  const std::string data = test::read_text(path);
  ASSERT_EQ(data.size(), 84u + 50u * 8u);
  EXPECT_NE(data.substr(0, 5), "solid");
  EXPECT_NE(data.substr(0, 80).find("SPACE=LPS"), std::string::npos);
}

TEST(StlReaderErrors, TruncatedBinaryNamesTheSizes) {
  const std::string good = absent_path("to_truncate.stl").string();
  write_mesh(good, test::octahedron());
  const std::string path = absent_path("truncated.stl").string();
  write_text(path, test::read_text(good).substr(0, 84 + 50 * 5 + 17));
  expect_file_error([&] { read_mesh(path); }, path,
                    "truncated binary STL: the header announces 8 triangles (484 bytes) but the "
                    "file has 351 bytes");
}

TEST(StlReaderErrors, FacetWithFourVerticesNamesTheLine) {
  const std::string path = absent_path("quad_facet.stl").string();
  write_text(path,
             "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
             "vertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid q\n");
  expect_file_error([&] { read_mesh(path); }, path, "line 8: a facet has 4 vertices");
}

TEST(StlReaderErrors, GarbageInAnAsciiFileNamesTheLine) {
  const std::string path = absent_path("garbage_ascii.stl").string();
  write_text(path, "solid g\nfacet normal 0 0 1\nouter loop\nvertex 0 0 zero\n");
  expect_file_error([&] { read_mesh(path); }, path, "line 4: expected a number, found 'zero'");
}

TEST(StlReaderErrors, ShortTextIsNeitherAsciiNorBinary) {
  const std::string path = absent_path("short.stl").string();
  write_text(path, "hello\n");
  expect_file_error([&] { read_mesh(path); }, path, "too short for a binary STL");
}

TEST(StlReaderErrors, LongTextIsNeitherAsciiNorBinary) {
  const std::string path = absent_path("text.stl").string();
  write_text(path, std::string(200, 'x'));
  expect_file_error([&] { read_mesh(path); }, path, "STL");
}

TEST(StlReaderErrors, AsciiFileWithoutFacetsHasNoVertices) {
  const std::string path = absent_path("no_facets.stl").string();
  write_text(path, "solid nothing\nendsolid nothing\n");
  expect_file_error([&] { read_mesh(path); }, path, "no vertices");
}

}  // namespace
}  // namespace pf
