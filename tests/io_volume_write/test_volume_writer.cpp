// NIfTI written by write_volume re-reads with the same geometry and values, in both of NIfTI's
// transforms, and every failure names the file.
#include "io/file_error.h"
#include "io/volume/nifti_header.h"
#include "io/volume/volume_reader.h"
#include "io/volume/volume_writer.h"
#include "tests/support/file_errors.h"
#include "tests/support/test_files.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <filesystem>

namespace pf {
namespace {

namespace fs = std::filesystem;

// Float storage of the matrix: about 1e-7 relative, i.e. well below 1e-4 mm here.
void expect_same_volume(const Volume& written, const Volume& read) {
  EXPECT_EQ(read.size, written.size);
  EXPECT_LT((read.voxel_to_lps - written.voxel_to_lps).cwiseAbs().maxCoeff(), 1e-4)
      << read.voxel_to_lps << "\n vs \n"
      << written.voxel_to_lps;
  EXPECT_EQ(read.voxels, written.voxels);
  EXPECT_TRUE(read.warnings.empty()) << read.warnings.front();
}

// Left-handed, oblique, anisotropic, with negative and fractional values.
Volume oblique_volume(bool fractional) {
  Volume volume;
  volume.size = {7, 5, 4};
  Eigen::Matrix3d direction =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  direction.col(2) *= -1.0;
  volume.voxel_to_lps = voxel_to_lps_matrix(Eigen::Vector3d(12.5, -40.25, 7.75),
                                            Eigen::Vector3d(0.8, 1.25, 3.0), direction);
  for (int v = 0; v < 7 * 5 * 4; ++v)
    volume.voxels.push_back(fractional ? v * 0.37f - 9.0f : static_cast<float>(v * 13 - 700));
  return volume;
}

TEST(VolumeWriter, RealScanRoundTripsCompressed) {
  const Volume scan = read_volume(test::demo_scan());
  const std::string path = (test::fresh_folder("scan") / "copy.nii.gz").string();
  write_volume(path, scan);
  const Volume again = read_volume(path);
  expect_same_volume(scan, again);
  EXPECT_EQ(again.pixel_type, "uint8");
}

TEST(VolumeWriter, ObliqueLeftHandedGridInBothTransforms) {
  for (const bool fractional : {false, true}) {
    const Volume volume = oblique_volume(fractional);
    const std::string path =
        (test::fresh_folder(fractional ? "float" : "int16") / "oblique.nii").string();
    write_volume(path, volume);
    const Volume again = read_volume(path);
    expect_same_volume(volume, again);
    EXPECT_EQ(again.pixel_type, fractional ? "float32" : "int16");
    const nifti::Header header = nifti::read_header(path);
    EXPECT_EQ(header.sform_code, 1);
    EXPECT_EQ(header.qform_code, 1);
    EXPECT_LT(
        (nifti::ras_to_lps(nifti::qform_ras(header)) - volume.voxel_to_lps).cwiseAbs().maxCoeff(),
        1e-4);
    EXPECT_LT(
        (nifti::ras_to_lps(nifti::sform_ras(header)) - volume.voxel_to_lps).cwiseAbs().maxCoeff(),
        1e-4);
  }
}

TEST(VolumeWriter, FailuresNameTheFileAndKeepTheOldOne) {
  const Volume volume = oblique_volume(false);
  const fs::path folder = test::fresh_folder("failures");
  const std::string missing = (folder / "no such folder" / "labels.nii.gz").string();
  test::expect_file_error([&] { write_volume(missing, volume); }, missing, "cannot create");
  const std::string under_device = "/dev/full/labels.nii.gz";
  test::expect_file_error([&] { write_volume(under_device, volume); }, under_device,
                          "cannot create");
  // A name that leads to a device must not be renamed over.
  const std::string device = (folder / "full.nii").string();
  fs::create_symlink("/dev/full", device);
  test::expect_file_error([&] { write_volume(device, volume); }, device, "not a regular file");
  const std::string mha = (folder / "labels.mha").string();
  test::expect_file_error([&] { write_volume(mha, volume); }, mha, ".nii");

  const std::string kept = (folder / "kept.nii").string();
  write_volume(kept, volume);
  Volume sheared = volume;
  sheared.voxel_to_lps(0, 1) += 0.3;
  test::expect_file_error([&] { write_volume(kept, sheared); }, kept, "sheared");
  Volume empty = volume;
  empty.voxels.clear();
  test::expect_file_error([&] { write_volume(kept, empty); }, kept, "empty");
  expect_same_volume(volume, read_volume(kept));
}

}  // namespace
}  // namespace pf
