// Which NIfTI transform is used, on synthetic variants of the real files made by patching header
// fields (offsets from the NIfTI-1 standard) in a scratch copy.
#include "io/volume/nifti_header.h"
#include "io/volume/volume_reader.h"
#include "tests/support/file_errors.h"
#include "volume_test_files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace pf {
namespace {

// A decompressed copy of a NIfTI file whose header fields can be rewritten in its byte order.
class PatchedNifti {
 public:
  explicit PatchedNifti(const std::string& source) : bytes_(test::file_bytes(source)) {
    std::int32_t size;
    std::memcpy(&size, bytes_.data(), 4);
    swap_ = size != 348;
  }
  void set_int16(std::size_t offset, std::int16_t value) { put(offset, value); }
  void set_float(std::size_t offset, float value) { put(offset, value); }
  std::string write(const std::string& name) const {
    const std::string path = (test::fresh_folder(name) / (name + ".nii")).string();
    test::write_bytes(path, bytes_);
    return path;
  }

 private:
  template <typename T>
  void put(std::size_t offset, T value) {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if (swap_) std::reverse(raw, raw + sizeof(T));
    std::memcpy(bytes_.data() + offset, raw, sizeof(T));
  }
  std::vector<unsigned char> bytes_;
  bool swap_ = false;
};

constexpr std::size_t kDim0 = 40, kDim4 = 48, kQformCode = 252, kSformCode = 254;
constexpr std::size_t kQoffsetX = 268, kSrowX = 280;

const std::string kAnatomical = test::test_data("volumes/orientation/anatomical.nii");
const std::string kAniso = test::test_data("volumes/orientation/aniso_vox.nii.gz");

bool any_warning_contains(const Volume& volume, const std::string& text) {
  return std::any_of(volume.warnings.begin(), volume.warnings.end(),
                     [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

// anatomical.nii: sform = qform = diag(-2, 2, 2) + (32, -40, -16) in RAS (see
// test_nifti_volumes.cpp); shifting qoffset_x by 3 mm moves only the qform.
TEST(NiftiTransforms, DisagreeingQformIsOverruledByTheSformWithAWarning) {
  PatchedNifti copy(kAnatomical);
  copy.set_float(kQoffsetX, 35.0f);
  const Volume volume = read_volume(copy.write("disagreeing"));
  test::expect_positions(
      volume, {{{0, 0, 0}, {-32.0, 40.0, -16.0}}, {{32, 40, 24}, {32.0, -40.0, 32.0}}}, 1e-6);
  ASSERT_EQ(volume.warnings.size(), 1u);
  EXPECT_NE(volume.warnings[0].find("disagree by up to 3 mm"), std::string::npos)
      << volume.warnings[0];
  EXPECT_TRUE(any_warning_contains(volume, "using the sform"));
}

// srow_x[1] = 0.5 gives column j an x component: the sform is sheared and the (untouched)
// qform, which is the original geometry, must be used.
TEST(NiftiTransforms, ShearedSformFallsBackToTheQformWithAWarning) {
  PatchedNifti copy(kAnatomical);
  copy.set_float(kSrowX + 4, 0.5f);
  const Volume volume = read_volume(copy.write("sheared"));
  test::expect_positions(volume,
                         {{{0, 0, 0}, {-32.0, 40.0, -16.0}},
                          {{32, 40, 24}, {32.0, -40.0, 32.0}},
                          {{11, 20, 6}, {-10.0, 0.0, -4.0}}},
                         1e-6);
  ASSERT_EQ(volume.warnings.size(), 1u);
  EXPECT_TRUE(any_warning_contains(volume, "sheared")) << volume.warnings[0];
  EXPECT_TRUE(any_warning_contains(volume, "using the qform"));
}

TEST(NiftiTransforms, ShearedSformWithoutQformIsAnErrorNamingTheFile) {
  PatchedNifti copy(kAnatomical);
  copy.set_float(kSrowX + 4, 0.5f);
  copy.set_int16(kQformCode, 0);
  const std::string path = copy.write("sheared_no_qform");
  test::expect_file_error([&] { read_volume(path); }, path, "no usable transform");
}

// Both codes 0: NIfTI's ANALYZE-style method, pixdim (4, 4, 5) in RAS, no offset; in LPS
// voxel (1, 2, 3) is at (-4, -8, 15).
TEST(NiftiTransforms, NoTransformFallsBackToPixdimWithAWarning) {
  PatchedNifti copy(kAniso);
  copy.set_int16(kQformCode, 0);
  copy.set_int16(kSformCode, 0);
  const Volume volume = read_volume(copy.write("no_transform"));
  test::expect_positions(volume, {{{0, 0, 0}, {0.0, 0.0, 0.0}}, {{1, 2, 3}, {-4.0, -8.0, 15.0}}},
                         1e-9);
  ASSERT_EQ(volume.warnings.size(), 1u);
  EXPECT_TRUE(any_warning_contains(volume, "qform_code and sform_code are 0"))
      << volume.warnings[0];
  EXPECT_EQ(volume.size, (std::array<int, 3>{58, 58, 24}));
}

TEST(NiftiTransforms, AgreeingTransformsAreSilent) {
  const nifti::Header header = nifti::read_header(kAniso);
  const nifti::Geometry geometry = nifti::choose_voxel_to_lps(header, kAniso);
  EXPECT_TRUE(geometry.warnings.empty());
  EXPECT_LT((nifti::sform_ras(header) - nifti::qform_ras(header)).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(NiftiHeader, BigEndianFieldsAreRead) {
  const nifti::Header header = nifti::read_header(kAnatomical);
  EXPECT_TRUE(header.big_endian);
  EXPECT_EQ(header.dim[1], 33);
  EXPECT_EQ(header.datatype, 4);
  EXPECT_EQ(header.qform_code, 2);
  EXPECT_DOUBLE_EQ(header.pixdim[0], -1.0);
  EXPECT_DOUBLE_EQ(header.srow(1, 3), -40.0);
}

TEST(NiftiHeader, FourDimensionalFileIsAnErrorNamingTheFile) {
  PatchedNifti copy(kAnatomical);
  copy.set_int16(kDim0, 4);
  copy.set_int16(kDim4, 2);
  const std::string path = copy.write("four_d");
  test::expect_file_error([&] { read_volume(path); }, path, "2 volumes");
}

TEST(NiftiHeader, SingleVolumeInFourDimensionsIsRead) {
  PatchedNifti copy(kAnatomical);
  copy.set_int16(kDim0, 4);
  copy.set_int16(kDim4, 1);
  const Volume volume = read_volume(copy.write("four_d_one_volume"));
  EXPECT_EQ(volume.size, (std::array<int, 3>{33, 41, 25}));
}

TEST(NiftiHeader, Nifti2IsRejectedClearly) {
  std::vector<unsigned char> bytes(600, 0);
  const std::int32_t nifti2 = 540;
  std::memcpy(bytes.data(), &nifti2, 4);
  const std::string path = (test::fresh_folder("nifti2") / "image.nii").string();
  test::write_bytes(path, bytes);
  test::expect_file_error([&] { read_volume(path); }, path, "NIfTI-2");
}

}  // namespace
}  // namespace pf
