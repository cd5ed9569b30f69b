// Voxel positions of every NIfTI volume of the shared data, against numbers derived without our
// code: a throwaway Python script (struct + gzip only) read srow_x/y/z from each raw header
// (every file has sform_code > 0 and an orthogonal sform, and where a qform exists it agrees),
// evaluated RAS = srow * (i, j, k, 1) and negated x and y for LPS.
#include "io/volume/itk_image_io.h"
#include "io/volume/volume_reader.h"
#include "volume_test_files.h"

#include <gtest/gtest.h>

namespace pf {
namespace {

using test::VoxelPosition;

struct NiftiCase {
  std::string file;
  std::array<int, 3> size;
  std::array<double, 3> spacing;
  const char* pixel_type;
  std::vector<VoxelPosition> positions;
};

// 128 x 128 x 62, i -> L, j -> S, k -> A (the "L,S,A" orientation).
const std::vector<VoxelPosition> kKmeansPositions = {
    {{0, 0, 0}, {0.0, 254.0, 0.0}},         {{127, 0, 0}, {254.0, 254.0, 0.0}},
    {{0, 127, 0}, {0.0, 254.0, 254.0}},     {{0, 0, 61}, {0.0, 71.0, 0.0}},
    {{127, 127, 61}, {254.0, 71.0, 254.0}}, {{42, 64, 15}, {84.0, 209.0, 128.0}}};
// 197 x 233 x 189, R,A,S.
const std::vector<VoxelPosition> kMniPositions = {
    {{0, 0, 0}, {98.0, 134.0, -72.0}},        {{196, 0, 0}, {-98.0, 134.0, -72.0}},
    {{0, 232, 0}, {98.0, -98.0, -72.0}},      {{0, 0, 188}, {98.0, 134.0, 116.0}},
    {{196, 232, 188}, {-98.0, -98.0, 116.0}}, {{65, 116, 47}, {33.0, 18.0, -25.0}}};

const std::vector<NiftiCase>& nifti_cases() {
  static const std::vector<NiftiCase> cases = {
      {test::demo_scan(), {128, 128, 62}, {2, 2, 3}, "int16", kKmeansPositions},
      {test::test_data("volumes/kmeans-t1/KmeansTest_T1RawSkullStrip.nii.gz"),
       {128, 128, 62},
       {2, 2, 3},
       "uint8",
       kKmeansPositions},
      {test::test_data("volumes/kmeans-t1/KmeansTest_T1KmeansPrelimSegmentation.nii.gz"),
       {128, 128, 62},
       {2, 2, 3},
       "uint8",
       kKmeansPositions},
      {test::test_data("volumes/mni152/mni_icbm152_t1_tal_nlin_sym_09a_converted.nii.gz"),
       {197, 233, 189},
       {1, 1, 1},
       "uint8",
       kMniPositions},
      {test::test_data("volumes/mni152/mni_icbm152_gm_tal_nlin_sym_09a_converted.nii.gz"),
       {197, 233, 189},
       {1, 1, 1},
       "uint8",
       kMniPositions},
      {test::test_data("volumes/mni152/mni_icbm152_wm_tal_nlin_sym_09a_converted.nii.gz"),
       {197, 233, 189},
       {1, 1, 1},
       "uint8",
       kMniPositions},
      // 33 x 41 x 25, big-endian, L,A,S.
      {test::test_data("volumes/orientation/anatomical.nii"),
       {33, 41, 25},
       {2, 2, 2},
       "int16",
       {{{0, 0, 0}, {-32.0, 40.0, -16.0}},
        {{32, 0, 0}, {32.0, 40.0, -16.0}},
        {{0, 40, 0}, {-32.0, -40.0, -16.0}},
        {{0, 0, 24}, {-32.0, 40.0, 32.0}},
        {{32, 40, 24}, {32.0, -40.0, 32.0}},
        {{11, 20, 6}, {-10.0, 0.0, -4.0}}}},
      // 58 x 58 x 24, oblique, nearly L,P,S.
      {test::test_data("volumes/orientation/aniso_vox.nii.gz"),
       {58, 58, 24},
       {4, 4, 5},
       "int16",
       {{{0, 0, 0}, {-118.763443, -132.198181, 22.819555}},
        {{57, 0, 0}, {109.224394, -133.565834, 20.902869}},
        {{0, 57, 0}, {-118.763111, 53.416217, -109.586237}},
        {{0, 0, 23}, {-117.575814, -65.418118, 116.435865}},
        {{57, 57, 23}, {110.412355, 118.828628, -17.886614}},
        {{19, 29, 6}, {-42.457512, -20.797784, -20.762045}}}},
  };
  return cases;
}

class NiftiVolumes : public ::testing::TestWithParam<std::size_t> {};

TEST_P(NiftiVolumes, VoxelCentresAreWhereTheHeaderPutsThem) {
  const NiftiCase& c = nifti_cases()[GetParam()];
  const Volume volume = read_volume(c.file);
  EXPECT_EQ(volume.size, c.size);
  EXPECT_EQ(volume.voxels.size(), static_cast<std::size_t>(c.size[0]) * c.size[1] * c.size[2]);
  EXPECT_EQ(volume.pixel_type, c.pixel_type);
  for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(volume.spacing()[axis], c.spacing[axis], 1e-5);
  EXPECT_TRUE(volume.warnings.empty()) << volume.warnings.front();
  EXPECT_GT(volume.value_range()[1], volume.value_range()[0]);
  test::expect_positions(volume, c.positions, 1e-4);
}

// On these well-formed files ITK's own choice of transform must be ours too.
TEST_P(NiftiVolumes, GeometryMatchesItksOwn) {
  const NiftiCase& c = nifti_cases()[GetParam()];
  const Volume ours = read_volume(c.file);
  const Volume itks = to_volume(itk_io::read_nifti(c.file));
  EXPECT_LT((ours.voxel_to_lps - itks.voxel_to_lps).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_EQ(ours.voxels, itks.voxels);
}

INSTANTIATE_TEST_SUITE_P(SharedData, NiftiVolumes,
                         ::testing::Range(std::size_t{0}, std::size_t{8}));

// Values read through ITK against the raw int16 words at vox_offset 352, index i + nx (j + ny k),
// read by the same Python script: checks byte swapping (anatomical.nii is big-endian), gzip and
// the i-fastest order.
TEST(NiftiValues, MatchTheRawVoxelWords) {
  const Volume anatomical = read_volume(test::test_data("volumes/orientation/anatomical.nii"));
  EXPECT_FLOAT_EQ(anatomical.at(16, 20, 12), 11881.0f);
  EXPECT_FLOAT_EQ(anatomical.at(32, 40, 24), 2971.0f);
  EXPECT_FLOAT_EQ(anatomical.at(10, 30, 5), 6777.0f);
  const Volume aniso = read_volume(test::test_data("volumes/orientation/aniso_vox.nii.gz"));
  EXPECT_FLOAT_EQ(aniso.at(29, 29, 12), 900.0f);
  EXPECT_FLOAT_EQ(aniso.at(57, 57, 23), 14.0f);
  EXPECT_FLOAT_EQ(aniso.at(20, 35, 10), 242.0f);
}

TEST(NiftiValues, SourceNamesTheFile) {
  const std::string path = test::test_data("volumes/orientation/anatomical.nii");
  EXPECT_EQ(read_volume(path).source, path);
}

}  // namespace
}  // namespace pf
