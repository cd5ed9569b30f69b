#pragma once
// The only door to ITK: reading pixel data (and ITK's own geometry) into plain types, so that
// the ITK headers are compiled in one translation unit. Errors are ItkReadError with ITK's own
// description; callers turn them into FileError with the context the user needs.
// No Eigen here either: ITK bundles its own Eigen 3.3, which clashes with the system's 3.4.
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace pf::itk_io {

class ItkReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Image {
  std::array<int, 3> size{0, 0, 0};
  std::vector<float> voxels;              // i fastest
  std::array<double, 16> voxel_to_lps{};  // row-major, as ITK computed it
  std::string stored_pixel_type;          // DICOM: as stored, before the rescale ITK applies
};

// NIfTI voxels (no stored_pixel_type), with NIfTI's scl_slope/scl_inter applied by ITK.
Image read_nifti(const std::string& path);
// One DICOM file (GDCM), with the rescale slope/intercept applied.
Image read_dicom_file(const std::string& path);
// DICOM slices stacked in the given order (slice k = files[k]).
Image read_dicom_series(const std::vector<std::string>& files);

bool is_dicom_file(const std::string& path);

}  // namespace pf::itk_io

namespace pf {
struct Volume;
// size, voxels, ITK's geometry and the stored pixel type, as a Volume.
Volume to_volume(itk_io::Image&& image);
}  // namespace pf
