// Failing writes fail cleanly: the error names the file, the previous file survives byte for
// byte and no temporary file is left behind; a save killed half-way leaves the previous file.
// CI runs as root, so failures are injected: a write error on the stream, a file size limit
// (as a full disk), a device target, a process killed in the middle of a save.
#include "core/meshing/box_tet_mesh.h"
#include "io/atomic_file.h"
#include "io/file_error.h"
#include "io/fit_case/fit_report.h"
#include "io/markers/marker_io.h"
#include "tests/fault/file_replay.h"
#include "tests/support/file_errors.h"
#include "tests/support/file_size_limit.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace pf {
namespace {

namespace fs = std::filesystem;
using test::expect_file_error;

// Names of the files in the folder of `path` other than `path` itself (temporaries, leftovers).
std::vector<std::string> other_files(const std::string& path) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(fs::path(path).parent_path()))
    if (entry.path() != fs::path(path)) names.push_back(entry.path().filename().string());
  return names;
}

std::string good_file(const std::string& name) {
  const std::string path = (test::fresh_folder("files") / name).string();
  test::write_text(path, "the good file the user saved before\n");
  return path;
}

TEST(AtomicWrite, AStreamErrorHalfWayKeepsThePreviousFile) {
  const std::string path = good_file("markers.csv");
  const std::string before = test::read_text(path);
  expect_file_error(
      [&] {
        write_file_atomically(path, [](std::ostream& out) {
          out << "x,y,z\n1,2,";
          out.setstate(std::ios::badbit);  // as a disk that stops taking data
        });
      },
      path, "writing failed");
  EXPECT_EQ(test::read_text(path), before);
  EXPECT_TRUE(other_files(path).empty());
}

TEST(AtomicWrite, AWriterThatThrowsKeepsThePreviousFile) {
  const std::string path = good_file("mesh.obj");
  const std::string before = test::read_text(path);
  EXPECT_THROW(write_file_atomically(path,
                                     [](std::ostream& out) {
                                       out << "v 0 0 0\n";
                                       throw std::runtime_error("the writer gave up");
                                     }),
               std::runtime_error);
  EXPECT_EQ(test::read_text(path), before);
  EXPECT_TRUE(other_files(path).empty());
}

TEST(AtomicWrite, AFullDiskKeepsThePreviousFile) {
  const std::string path = good_file("report.json");
  const std::string before = test::read_text(path);
  {
    const test::FileSizeLimit limit(1000);
    expect_file_error(
        [&] {
          write_file_atomically(path, [](std::ostream& out) { out << std::string(100000, 'x'); });
        },
        path, "disk full");
  }
  EXPECT_EQ(test::read_text(path), before);
  EXPECT_TRUE(other_files(path).empty());
}

TEST(AtomicWrite, ASaveKilledHalfWayLeavesThePreviousFile) {
  const std::string path = good_file("markers.mrk.json");
  const std::string before = test::read_text(path);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    write_file_atomically(path, [](std::ostream& out) {
      out << std::string(50000, '{');
      out.flush();
      ::raise(SIGKILL);  // the app killed (power cut, OOM killer) during the save
    });
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(test::read_text(path), before);
  // The next save replaces it as usual.
  write_file_atomically(path, [](std::ostream& out) { out << "saved again\n"; });
  EXPECT_EQ(test::read_text(path), "saved again\n");
}

// A marker set and a fit report too large for the size limit below.
MarkerSet many_markers() {
  MarkerSet markers;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p(i * 0.001, 1.0 / (i + 1), -i);
    markers.icp.push_back({"icp " + std::to_string(i), p, i % 2 == 0});
    markers.landmarks.push_back({"landmark " + std::to_string(i), p, p * 2.0, false});
  }
  return markers;
}

struct Writer {
  const char* file;
  void (*write)(const std::string& path);
};

void write_large_report(const std::string& path) {
  FitCase fit_case;
  fit_case.path = "case";
  FitInput input;
  input.tet_mesh = box_tet_mesh({2, 2, 2}, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  FitResult result;
  result.x = as_position_vector(input.tet_mesh.vertices);
  for (const MarkerPoint& m : many_markers().icp) {
    input.icp_targets.push_back(m.position);
    input.icp_labels.push_back(m.label);
    result.before.icp.push_back(1.0);
    result.after.icp.push_back(0.5);
  }
  write_fit_report(path, FitRun{fit_case, input, result});
}

const Writer kWriters[] = {
    {"markers.mrk.json", [](const std::string& p) { write_markups_json(p, many_markers()); }},
    {"icp.csv", [](const std::string& p) { write_point_csv(p, many_markers().icp); }},
    {"landmarks.csv", [](const std::string& p) { write_pair_csv(p, many_markers().landmarks); }},
    {"report.json", write_large_report},
};

class FailingWriter : public ::testing::TestWithParam<Writer> {};

TEST_P(FailingWriter, OnAFullDiskNamesTheFileAndKeepsThePreviousOne) {
  const std::string path = good_file(GetParam().file);
  const std::string before = test::read_text(path);
  {
    const test::FileSizeLimit limit(4000);
    expect_file_error([&] { GetParam().write(path); }, path, "disk full");
  }
  EXPECT_EQ(test::read_text(path), before);
  EXPECT_TRUE(other_files(path).empty());
  GetParam().write(path);  // without the limit the same write succeeds
  EXPECT_GT(test::read_text(path).size(), 4000u);
}

bool is_character_device(const char* path) {
  struct stat status {};
  return ::stat(path, &status) == 0 && S_ISCHR(status.st_mode);
}

TEST_P(FailingWriter, NeverReplacesADevice) {
  ASSERT_TRUE(is_character_device("/dev/full"));
  expect_file_error([&] { GetParam().write("/dev/full"); }, "/dev/full", "not a regular file");
  EXPECT_TRUE(is_character_device("/dev/full"));
}

INSTANTIATE_TEST_SUITE_P(MarkersAndReports, FailingWriter, ::testing::ValuesIn(kWriters),
                         [](const auto& info) { return test::test_name_of_file(info.param.file); });

}  // namespace
}  // namespace pf
