// The oblique, unevenly spaced brain series, and folders holding several series.
#include "io/file_error.h"
#include "io/volume/slice_stack.h"
#include "io/volume/volume_reader.h"
#include "volume_test_files.h"

#include <gtest/gtest.h>

namespace pf {
namespace {

namespace fs = std::filesystem;

const std::string kBrainFolder = test::test_data("dicom/brain-series");
const std::string kBrainUid = "0.0.0.0.3.8811.2.20010413115754.12432";

// ImagePositionPatient (0020,0032) of brain_001 ... brain_020, as printed by gdcmdump; all share
// ImageOrientationPatient 1\0\0\0\0.990960\0.134158 and PixelSpacing 0.859375\0.859375.
const std::vector<Eigen::Vector3d> kSlicePositions = {
    {-110.5, -78.3063, -72.7575}, {-110.5, -79.3063, -65.7575}, {-110.5, -80.2063, -58.8575},
    {-110.5, -81.2063, -51.9575}, {-110.5, -82.1063, -44.9575}, {-110.5, -83.0063, -38.0575},
    {-110.5, -84.0063, -31.1575}, {-110.5, -84.9063, -24.1575}, {-110.5, -85.9063, -17.2575},
    {-110.5, -86.8063, -10.2575}, {-110.5, -87.7063, -3.35753}, {-110.5, -88.7063, 3.54247},
    {-110.5, -89.6063, 10.5425},  {-110.5, -90.5063, 17.4425},  {-110.5, -91.5063, 24.3425},
    {-110.5, -92.4063, 31.3425},  {-110.5, -93.4063, 38.2425},  {-110.5, -94.3063, 45.1425},
    {-110.5, -95.2063, 52.1425},  {-110.5, -96.2063, 59.0425}};

// Voxel centres from those tags alone (a throwaway Python script): IPP of slice k
// + i * 0.859375 * row direction + j * 0.859375 * column direction.
const std::vector<test::VoxelPosition> kFirstSlice = {
    {{0, 0, 0}, {-110.5, -78.3063, -72.7575}},
    {{255, 0, 0}, {108.640625, -78.3063, -72.7575}},
    {{0, 255, 0}, {-110.5, 138.853294, -43.358032}},
    {{255, 255, 0}, {108.640625, 138.853294, -43.358032}}};
const std::vector<test::VoxelPosition> kOtherSlices = {
    {{0, 0, 19}, {-110.5, -96.2063, 59.0425}},
    {{255, 255, 19}, {108.640625, 120.953294, 88.441968}},
    {{100, 150, 9}, {-24.5625, 40.934637, 7.036305}},
    {{17, 200, 12}, {-95.890625, 80.71495, 33.600906}}};

double reported_position_error() {
  return stack_slices(kSlicePositions, {1, 0, 0}, {0, 0.990960, 0.134158}, {0.859375, 0.859375})
      .max_position_error_mm;
}

// brain_001.dcm carries ~2.5 MB of padding that GDCM parses for seconds, several times
// over in ITK: one test reads the series and checks geometry and warning together.
TEST(BrainSeries, FirstSliceExactOthersWithinTheWarnedError) {
  const Volume volume = read_volume(kBrainFolder);
  EXPECT_EQ(volume.size, (std::array<int, 3>{256, 256, 20}));
  EXPECT_EQ(volume.source, kBrainFolder);
  EXPECT_EQ(volume.pixel_type, "int16");
  EXPECT_EQ(volume.origin(), kSlicePositions[0]);
  // The stored column direction has norm 1 + 4.5e-8; normalising it moves far corners by 1e-5 mm.
  test::expect_positions(volume, kFirstSlice, 2e-5);
  const double error = reported_position_error();
  EXPECT_GT(error, 0.01);  // the gaps really are uneven
  EXPECT_LT(error, 0.2);
  test::expect_positions(volume, kOtherSlices, error + 1e-6);
  EXPECT_GT(volume.value_range()[1], 0.0f);
  // Slice spacing: the mean step along the normal.
  // (d_last - d_first) / 19 with d = IPP . (0, -0.134158, 0.99096), from the same script.
  EXPECT_NEAR(volume.spacing()[2], 7.00052, 1e-4);
  EXPECT_NEAR(volume.spacing()[0], 0.859375, 1e-9);
  const Eigen::Vector3d normal = volume.direction().col(2);
  EXPECT_NEAR(normal.y(), -0.134158, 1e-5);
  EXPECT_NEAR(normal.z(), 0.99096, 1e-5);

  ASSERT_EQ(volume.warnings.size(), 1u);
  const std::string& warning = volume.warnings[0];
  EXPECT_NE(warning.find("uneven"), std::string::npos) << warning;
  EXPECT_NE(warning.find("6.958"), std::string::npos) << warning;  // smallest step
  EXPECT_NE(warning.find("7.071"), std::string::npos) << warning;  // largest step
  char error_text[32];
  std::snprintf(error_text, sizeof error_text, "%.3f mm", error);
  EXPECT_NE(warning.find(error_text), std::string::npos) << warning;
  EXPECT_NE(warning.find("not resampled"), std::string::npos) << warning;
}

TEST(BrainSeries, IsListedWithItsTags) {
  const std::vector<DicomSeriesInfo> series = list_dicom_series(kBrainFolder);
  ASSERT_EQ(series.size(), 1u);
  EXPECT_EQ(series[0].uid, kBrainUid);
  EXPECT_EQ(series[0].description, "FSE PD AXIAL OBL");
  EXPECT_EQ(series[0].modality, "MR");
  EXPECT_EQ(series[0].number, 2);
  EXPECT_EQ(series[0].files, 20);
}

// Three brain slices plus two single-slice series (CT and MR) in one folder.
fs::path mixed_folder() {
  const fs::path folder = test::fresh_folder("mixed_series");
  for (const char* name : {"brain_002.dcm", "brain_003.dcm", "brain_004.dcm"})
    fs::copy_file(kBrainFolder + "/" + name, folder / name);
  fs::copy_file(test::test_data("dicom/single/CT_small.dcm"), folder / "ct.dcm");
  fs::copy_file(test::test_data("dicom/single/MR_small.dcm"), folder / "mr.dcm");
  return folder;
}

TEST(SeveralSeries, AreListed) {
  const std::vector<DicomSeriesInfo> series = list_dicom_series(mixed_folder().string());
  ASSERT_EQ(series.size(), 3u);
  int brain_files = 0;
  for (const DicomSeriesInfo& s : series)
    if (s.uid == kBrainUid) brain_files = s.files;
  EXPECT_EQ(brain_files, 3);
}

TEST(SeveralSeries, WithoutAChoiceIsAnErrorListingThem) {
  const std::string folder = mixed_folder().string();
  try {
    read_volume(folder);
    FAIL() << "expected FileError";
  } catch (const FileError& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.path(), folder);
    EXPECT_NE(message.find("3 DICOM series"), std::string::npos) << message;
    EXPECT_NE(message.find(kBrainUid), std::string::npos) << message;
    EXPECT_NE(message.find("FSE PD AXIAL OBL"), std::string::npos) << message;
    EXPECT_NE(message.find("MR, 3 files"), std::string::npos) << message;
    EXPECT_NE(message.find("CT, 1 file"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line";
  }
}

TEST(SeveralSeries, TheChosenOneIsRead) {
  VolumeReadOptions options;
  options.series_uid = kBrainUid;
  const Volume volume = read_volume(mixed_folder().string(), options);
  EXPECT_EQ(volume.size, (std::array<int, 3>{256, 256, 3}));
  EXPECT_EQ(volume.origin(), kSlicePositions[1]);  // brain_002 comes first
}

TEST(SeveralSeries, AnUnknownUidIsAnErrorListingThem) {
  VolumeReadOptions options;
  options.series_uid = "1.2.3.4";
  try {
    read_volume(mixed_folder().string(), options);
    FAIL() << "expected FileError";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("1.2.3.4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(kBrainUid), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pf
