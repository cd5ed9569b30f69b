// Broken or unsuitable inputs give a FileError naming the path and the problem, never a crash.
#include "io/file_error.h"
#include "io/volume/volume_reader.h"
#include "tests/support/file_errors.h"
#include "volume_test_files.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace pf {
namespace {

namespace fs = std::filesystem;

// Reads `path`, expecting a FileError for that path whose problem mentions `problem`.
void expect_file_error(const std::string& path, const std::string& problem) {
  test::expect_file_error([&] { read_volume(path); }, path, problem);
}

TEST(BadInputs, TruncatedDicom) {
  expect_file_error(test::test_data("dicom/single/MR_truncated.dcm"), "truncated");
}

TEST(BadInputs, TextFile) {
  const fs::path path = test::fresh_folder("text") / "notes.txt";
  test::write_text(path, "not an image at all\n");
  expect_file_error(path.string(), "neither a NIfTI file");
}

TEST(BadInputs, TextFileNamedNifti) {
  const fs::path path = test::fresh_folder("text_nii") / "notes.nii";
  test::write_text(path, std::string(400, 'x'));
  expect_file_error(path.string(), "not a NIfTI-1 file");
}

TEST(BadInputs, EmptyFile) {
  const fs::path path = test::fresh_folder("empty_file") / "empty.nii.gz";
  test::write_text(path, "");
  expect_file_error(path.string(), "empty");
}

TEST(BadInputs, NiftiWithTruncatedVoxels) {
  std::vector<unsigned char> bytes =
      test::file_bytes(test::test_data("volumes/orientation/anatomical.nii"));
  bytes.resize(2000);
  const fs::path path = test::fresh_folder("truncated_nii") / "truncated.nii";
  test::write_bytes(path, bytes);
  expect_file_error(path.string(), "truncated");
}

// A .nii.gz cut in half: the header inflates, the rest of the stream ends early.
TEST(BadInputs, TruncatedGzip) {
  std::ifstream in(test::test_data("volumes/orientation/aniso_vox.nii.gz"), std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  bytes.resize(bytes.size() / 2);
  const fs::path path = test::fresh_folder("truncated_gz") / "truncated.nii.gz";
  test::write_bytes(path, bytes);
  try {
    read_volume(path.string());
    ADD_FAILURE() << path << " was read";
  } catch (const FileError& e) {
    EXPECT_EQ(e.path(), path.string());
    EXPECT_TRUE(e.problem().find("truncated") != std::string::npos ||
                e.problem().find("corrupt gzip") != std::string::npos)
        << e.what();
  }
}

TEST(BadInputs, EmptyFolder) {
  expect_file_error(test::fresh_folder("empty_folder").string(), "empty");
}

TEST(BadInputs, FolderWithoutDicom) {
  const fs::path folder = test::fresh_folder("no_dicom");
  test::write_text(folder / "readme.txt", "hello\n");
  expect_file_error(folder.string(), "no DICOM");
  EXPECT_THROW(list_dicom_series(folder.string()), FileError);
}

TEST(BadInputs, MissingPath) {
  expect_file_error(test::test_data("volumes/does_not_exist.nii.gz"), "no such file");
  EXPECT_THROW(list_dicom_series(test::test_data("no_such_folder")), FileError);
}

}  // namespace
}  // namespace pf
