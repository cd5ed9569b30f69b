// Files that cannot be read or written: the error names the file, and a failed write never
// replaces a good file.
#include "io/file_error.h"
#include "io/mesh/mesh_io.h"
#include "mesh_test_support.h"
#include "tests/support/file_size_limit.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sys/stat.h>

namespace pf {
namespace {

using test::absent_path;
using test::expect_file_error;

TEST(ReadMeshErrors, MissingFileIsNamed) {
  const std::string path = absent_path("does_not_exist.obj").string();
  expect_file_error([&] { read_mesh(path); }, path, "cannot open: No such file or directory");
}

TEST(ReadMeshErrors, UnknownExtensionIsNamed) {
  const std::string path = absent_path("mesh.off").string();
  test::write_text(path, "OFF\n");
  expect_file_error([&] { read_mesh(path); }, path, "unknown mesh file extension '.off'");
  expect_file_error([&] { write_mesh(path, test::octahedron()); }, path,
                    "unknown mesh file extension '.off'");
}

TEST(ReadMeshErrors, DirectoryIsNotAMesh) {
  const std::string path = absent_path("folder.obj").string();
  std::filesystem::create_directories(path);
  expect_file_error([&] { read_mesh(path); }, path, "is a directory");
  std::filesystem::remove(path);
}

class EmptyFile : public ::testing::TestWithParam<const char*> {};

TEST_P(EmptyFile, IsReportedAsEmpty) {
  const std::string path = absent_path(std::string("empty") + GetParam()).string();
  test::write_text(path, "");
  expect_file_error([&] { read_mesh(path); }, path, "the file is empty");
}

INSTANTIATE_TEST_SUITE_P(Formats, EmptyFile,
                         ::testing::Values(".obj", ".stl", ".ply", ".vtk", ".vtp", ".vtu", ".node",
                                           ".ele", ".veg"));

TEST(WriteMeshErrors, MissingDirectoryIsNamed) {
  const std::string path = absent_path("no_such_folder").string() + "/mesh.obj";
  expect_file_error([&] { write_mesh(path, test::octahedron()); }, path, "cannot create");
}

TEST(WriteMeshErrors, PathThroughADeviceIsNamed) {
  for (const char* path : {"/dev/full/mesh.obj", "/dev/full/mesh.vtu"}) {
    expect_file_error([&] { write_mesh(path, test::octahedron()); }, path, "");
  }
}

bool is_character_device(const char* path) {
  struct stat status {};
  return ::stat(path, &status) == 0 && S_ISCHR(status.st_mode);
}

TEST(WriteMeshErrors, DevFullFailsCleanlyAndStaysADevice) {
  ASSERT_TRUE(is_character_device("/dev/full"));
  expect_file_error([] { write_mesh("/dev/full", test::octahedron()); }, "/dev/full",
                    "no file extension");
  EXPECT_TRUE(is_character_device("/dev/full"));
}

TEST(WriteMeshErrors, NeverReplacesSomethingThatIsNotARegularFile) {
  const std::string path = absent_path("pipe.obj").string();
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  expect_file_error([&] { write_mesh(path, test::octahedron()); }, path, "not a regular file");
  EXPECT_TRUE(std::filesystem::is_fifo(path));
  std::filesystem::remove(path);
}

TEST(WriteMeshErrors, InvalidMeshesAreRefused) {
  const std::string path = absent_path("invalid.vtu").string();
  Mesh nan = test::octahedron();
  nan.vertices(2, 1) = std::numeric_limits<double>::quiet_NaN();
  expect_file_error([&] { write_mesh(path, nan); }, path, "NaN");
  Mesh out_of_range = test::octahedron();
  out_of_range.triangles(3, 2) = 6;
  expect_file_error([&] { write_mesh(path, out_of_range); }, path, "refer to vertex 6");
  Mesh wrong_rows = test::cube_of_five_tets();
  wrong_rows.cell_data["s"] = Eigen::MatrixXd::Zero(4, 6);
  expect_file_error([&] { write_mesh(path, wrong_rows); }, path,
                    "cell array 's' has 4 rows for 5 tetrahedra");
  expect_file_error([&] { write_mesh(path, Mesh()); }, path, "no vertices");
  EXPECT_FALSE(std::filesystem::exists(path));
}

// A cube refined enough that every format needs more than the size limit.
Mesh large_mesh() {
  Mesh mesh = test::cube_of_five_tets();
  const int copies = 200;
  Mesh large;
  large.vertices.resize(8 * copies, 3);
  large.tets.resize(5 * copies, 4);
  large.triangles.resize(12 * copies, 3);
  for (int k = 0; k < copies; ++k) {
    large.vertices.middleRows(8 * k, 8) = mesh.vertices.array() + 2.0 * k;
    large.tets.middleRows(5 * k, 5) = mesh.tets.array() + 8 * k;
    large.triangles.middleRows(12 * k, 12) = mesh.triangles.array() + 8 * k;
  }
  large.cell_data["s"] = Eigen::MatrixXd::Random(5 * copies, 6);
  return large;
}

class FailedWrite : public ::testing::TestWithParam<const char*> {};

TEST_P(FailedWrite, LeavesThePreviousFileIntact) {
  const std::string path = absent_path(std::string("kept") + GetParam()).string();
  write_mesh(path, test::cube_of_five_tets());
  const std::string before = test::read_text(path);
  const Mesh read_before = read_mesh(path);
  ASSERT_LT(before.size(), 4000u);
  {
    const test::FileSizeLimit limit(4000);
    // The error names the file that failed: for TetGen, possibly the .ele of the pair.
    EXPECT_THROW(write_mesh(path, large_mesh()), FileError);
  }
  EXPECT_EQ(test::read_text(path), before);
  const Mesh read_after = read_mesh(path);
  EXPECT_EQ(read_after.vertices, read_before.vertices);
  EXPECT_EQ(read_after.triangles, read_before.triangles);
  EXPECT_EQ(read_after.tets, read_before.tets);
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(path).parent_path())) {
    EXPECT_EQ(entry.path().filename().string().find("kept.tmp"), std::string::npos);
    EXPECT_EQ(entry.path().filename().string().find(std::string("kept") + GetParam() + ".tmp"),
              std::string::npos)
        << "temporary file left behind: " << entry.path();
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, FailedWrite,
                         ::testing::Values(".obj", ".stl", ".ply", ".vtk", ".vtp", ".vtu", ".node",
                                           ".veg"));

}  // namespace
}  // namespace pf
