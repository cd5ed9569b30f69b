// Third-party readers run in a child process (io/isolated_read.h): whatever they do to the
// child (crash, abort, hang, throw), the caller gets a FileError naming the file and goes on.
#include "io/file_error.h"
#include "io/isolated_read.h"
#include "io/mesh/mesh_io.h"
#include "tests/support/file_errors.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <thread>

namespace pf {
namespace {

using test::expect_file_error;

const std::string kPath = "/scans/patient 7/brain.vtu";

TEST(ReaderInAChildProcess, ReturnsWhatTheChildRead) {
  const std::string bytes = read_in_child(kPath, "a reader", [](ByteWriter& out) {
    out.value(42);
    out.text("forty-two");
    out.bytes(std::string(1 << 20, 'v').data(), 1 << 20);  // more than a pipe holds at once
  });
  ByteReader in(bytes);
  EXPECT_EQ(in.value<int>(), 42);
  EXPECT_EQ(in.text(), "forty-two");
  std::string big(1 << 20, '\0');
  in.bytes(big.data(), big.size());
  EXPECT_EQ(big, std::string(1 << 20, 'v'));
}

TEST(ReaderInAChildProcess, ACrashBecomesAFileErrorNamingTheFileAndTheReader) {
  expect_file_error(
      [] { read_in_child(kPath, "VTK's XML reader", [](ByteWriter&) { std::raise(SIGSEGV); }); },
      kPath, {"VTK's XML reader crashed", "signal 11"});
  expect_file_error([] { read_in_child(kPath, "GDCM", [](ByteWriter&) { std::abort(); }); }, kPath,
                    {"GDCM crashed", "signal 6"});
}

TEST(ReaderInAChildProcess, AHangIsStoppedAfterTheTimeout) {
  expect_file_error(
      [] {
        read_in_child(
            kPath, "ITK's reader",
            [](ByteWriter&) { std::this_thread::sleep_for(std::chrono::seconds(60)); }, 1);
      },
      kPath, {"ITK's reader was still reading after 1 s", "stopped"});
}

TEST(ReaderInAChildProcess, ErrorsOfTheChildComeBackNamingTheFile) {
  expect_file_error(
      [] {
        read_in_child(kPath, "r", [](ByteWriter&) { throw FileError(kPath, "line 3: broken"); });
      },
      kPath, "line 3: broken");
  expect_file_error(
      [] {
        read_in_child(kPath, "VTK", [](ByteWriter&) { throw std::runtime_error("bad cell"); });
      },
      kPath, "VTK failed: bad cell");
  expect_file_error([] { read_in_child(kPath, "VTK", [](ByteWriter&) { ::_exit(3); }); }, kPath,
                    "exit status 3");
}

TEST(ReaderInAChildProcess, TheCallerGoesOnReadingAfterACrash) {
  EXPECT_THROW(read_in_child(kPath, "r", [](ByteWriter&) { std::raise(SIGSEGV); }), FileError);
  const std::string path = test::write_text(test::fresh_folder("mesh") / "tet.vtk",
                                            "# vtk DataFile Version 3.0\nt\nASCII\n"
                                            "DATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n"
                                            "0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\n"
                                            "CELL_TYPES 1\n10\n");
  const Mesh mesh = read_mesh(path);
  EXPECT_EQ(mesh.tets.rows(), 1);
  EXPECT_EQ(mesh.vertices(3, 2), 1.0);
}

}  // namespace
}  // namespace pf
