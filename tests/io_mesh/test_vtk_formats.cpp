// PLY, legacy VTK, VTP and VTU through VTK: other writers' cell types, and broken files that
// must give a FileError without VTK printing to the terminal.
#include "io/file_error.h"
#include "io/mesh/mesh_io.h"
#include "mesh_test_support.h"

#include <gtest/gtest.h>

#include <vtkFieldData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

namespace pf {
namespace {

using test::absent_path;
using test::expect_file_error;
using test::write_text;

Mesh read_text_file_as_mesh(const std::string& name, const std::string& text) {
  const std::string path = absent_path(name).string();
  write_text(path, text);
  return read_mesh(path);
}

TEST(VtkLegacyReader, FanTriangulatesPolygonsAndIgnoresVertexCells) {
  const Mesh mesh = read_text_file_as_mesh("quad.vtk",
                                           "# vtk DataFile Version 3.0\nquad\nASCII\n"
                                           "DATASET POLYDATA\nPOINTS 4 double\n"
                                           "0 0 0 1 0 0 1 1 0 0 1 0\n"
                                           "VERTICES 1 2\n1 0\n"
                                           "POLYGONS 1 5\n4 0 1 2 3\n"
                                           "CELL_DATA 2\nSCALARS label int 1\n"
                                           "LOOKUP_TABLE default\n"
                                           "7 9\n");
  EXPECT_EQ(mesh.triangles, (Triangles(2, 3) << 0, 1, 2, 0, 2, 3).finished());
  ASSERT_EQ(mesh.cell_data.count("label"), 1u);
  EXPECT_EQ(mesh.cell_data.at("label"), (Eigen::MatrixXd(2, 1) << 9, 9).finished());
}

TEST(PlyReader, ReadsAnAsciiFileWithAQuad) {
  const Mesh mesh = read_text_file_as_mesh("quad.ply",
                                           "ply\nformat ascii 1.0\ncomment by hand\n"
                                           "element vertex 4\nproperty float x\n"
                                           "property float y\nproperty float z\n"
                                           "element face 1\n"
                                           "property list uchar int vertex_indices\n"
                                           "end_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  EXPECT_EQ(mesh.vertices.rows(), 4);
  EXPECT_EQ(mesh.vertices.row(2), Eigen::RowVector3d(1, 1, 0));
  EXPECT_EQ(mesh.triangles, (Triangles(2, 3) << 0, 1, 2, 0, 2, 3).finished());
}

const char* const kHexahedronVtu =
    "<?xml version=\"1.0\"?>\n"
    "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    "<UnstructuredGrid><Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">\n"
    "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n"
    "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1</DataArray></Points>\n"
    "<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 4 5 6 7"
    "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">8</DataArray>\n"
    "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">12</DataArray></Cells>\n"
    "</Piece></UnstructuredGrid></VTKFile>\n";

TEST(VtuReaderErrors, UnsupportedCellTypeIsNamed) {
  const std::string path = absent_path("hexahedron.vtu").string();
  write_text(path, kHexahedronVtu);
  expect_file_error([&] { read_mesh(path); }, path, "cell 0 is a vtkHexahedron");
}

struct BrokenVtkFile {
  const char* name;
  const char* text;
};

class VtkReaderErrors : public ::testing::TestWithParam<BrokenVtkFile> {};

TEST_P(VtkReaderErrors, GiveAFileErrorAndPrintNothing) {
  const std::string path = absent_path(GetParam().name).string();
  write_text(path, GetParam().text);
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  expect_file_error([&] { read_mesh(path); }, path, "");
  const std::string printed =
      ::testing::internal::GetCapturedStderr() + ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(printed, "");
}

INSTANTIATE_TEST_SUITE_P(
    BrokenFiles, VtkReaderErrors,
    ::testing::Values(BrokenVtkFile{"not_xml.vtu", "solid this is an STL, not XML\n"},
                      BrokenVtkFile{"not_xml.vtp", "just some words\n"},
                      BrokenVtkFile{"wrong_type.vtp", kHexahedronVtu},
                      BrokenVtkFile{"garbage.vtk", "# not really\nhello\n"},
                      BrokenVtkFile{"structured.vtk",
                                    "# vtk DataFile Version 3.0\nimage\nASCII\n"
                                    "DATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\n"
                                    "ORIGIN 0 0 0\nSPACING 1 1 1\n"},
                      BrokenVtkFile{"garbage.ply", "ply\nformat nonsense\n"},
                      BrokenVtkFile{"no_header.ply", "these are not the bytes of a PLY file\n"}));

TEST(VtuReaderErrors, TruncatedFileGivesAFileError) {
  const std::string good = absent_path("to_truncate.vtu").string();
  write_mesh(good, test::cube_of_five_tets());
  const std::string data = test::read_text(good);
  const std::string path = absent_path("truncated.vtu").string();
  write_text(path, data.substr(0, data.size() / 2));
  ::testing::internal::CaptureStderr();
  expect_file_error([&] { read_mesh(path); }, path, "");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

// A file written by us, cut short: readers must report it (vtkPLYReader alone would crash).
class TruncatedFile : public ::testing::TestWithParam<const char*> {};

TEST_P(TruncatedFile, GivesAFileErrorAndPrintsNothing) {
  const std::string good = absent_path(std::string("to_truncate") + GetParam()).string();
  write_mesh(good, test::cube_of_five_tets());
  const std::string data = test::read_text(good);
  for (const std::size_t size : {data.size() * 9 / 10, data.size() / 2, data.size() / 5}) {
    const std::string path = absent_path(std::string("truncated") + GetParam()).string();
    write_text(path, data.substr(0, size));
    ::testing::internal::CaptureStderr();
    expect_file_error([&] { read_mesh(path); }, path, "");
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, TruncatedFile, ::testing::Values(".ply", ".vtk", ".vtp", ".vtu"));

const char* const kAsciiPlyHeader =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
    "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";

TEST(PlyReaderErrors, TruncatedAsciiBodyIsNamed) {
  const std::string path = absent_path("truncated_ascii.ply").string();
  write_text(path, std::string(kAsciiPlyHeader) + "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2\n");
  expect_file_error([&] { read_mesh(path); }, path, "line 6: expected a number");
}

TEST(PlyReaderErrors, FaceReferringToAMissingVertexIsNamed) {
  const std::string path = absent_path("missing_vertex.ply").string();
  write_text(path, std::string(kAsciiPlyHeader) + "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 9\n");
  expect_file_error([&] { read_mesh(path); }, path, "refer to vertex 9");
}

TEST(PlyReaderErrors, HugeCountsInTheHeaderAreATruncatedFile) {
  const std::string path = absent_path("huge_count.ply").string();
  write_text(path,
             "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
             "property float x\nproperty float y\nproperty float z\nend_header\n"
             "0123456789ab");
  expect_file_error([&] { read_mesh(path); }, path, "truncated PLY");
}

TEST(VtpWriter, RefusesATetMeshWithoutBoundary) {
  Mesh cube = test::cube_of_five_tets();
  cube.triangles.resize(0, 3);
  const std::string path = absent_path("no_boundary.vtp").string();
  expect_file_error([&] { write_mesh(path, cube); }, path, "holds surfaces only");
}

template <typename Reader>
std::string space_field_of(const std::string& path) {
  auto reader = vtkSmartPointer<Reader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  auto* space =
      vtkStringArray::SafeDownCast(reader->GetOutput()->GetFieldData()->GetAbstractArray("SPACE"));
  return space != nullptr && space->GetNumberOfValues() == 1 ? space->GetValue(0) : "";
}

TEST(XmlWriters, MarkTheFileAsLpsInTheFieldData) {
  const std::string vtu = absent_path("space.vtu").string();
  write_mesh(vtu, test::cube_of_five_tets());
  EXPECT_EQ(space_field_of<vtkXMLUnstructuredGridReader>(vtu), "LPS");
  const std::string vtp = absent_path("space.vtp").string();
  write_mesh(vtp, test::octahedron());
  EXPECT_EQ(space_field_of<vtkXMLPolyDataReader>(vtp), "LPS");
}

}  // namespace
}  // namespace pf
