#include "io/volume/volume_reader.h"

#include "io/file_error.h"
#include "io/volume/dicom_volume.h"
#include "io/volume/itk_image_io.h"
#include "io/volume/nifti_header.h"
#include "io/volume/volume_in_child.h"

#include <Eigen/LU>

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace pf {
namespace {

namespace fs = std::filesystem;

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         std::equal(suffix.rbegin(), suffix.rend(), text.rbegin(),
                    [](char a, char b) { return std::tolower(a) == std::tolower(b); });
}

bool has_nifti_extension(const std::string& path) {
  return ends_with(path, ".nii") || ends_with(path, ".nii.gz");
}

std::string size_text(const std::array<int, 3>& size) {
  return std::to_string(size[0]) + " x " + std::to_string(size[1]) + " x " +
         std::to_string(size[2]);
}

// Geometry from our own reading of the header, voxels from ITK (see nifti_header.h for why).
Volume read_nifti(const std::string& path) {
  const nifti::Header header = nifti::read_header(path);
  const std::array<int, 3> size = nifti::volume_size(header, path);
  const std::string pixel_type = nifti::pixel_type_name(header, path);
  nifti::Geometry geometry = nifti::choose_voxel_to_lps(header, path);
  nifti::check_voxel_data_complete(header, path);
  Volume volume = read_volume_in_child(path, "ITK's NIfTI reader", [&] {
    try {
      return to_volume(itk_io::read_nifti(path));
    } catch (const itk_io::ItkReadError& e) {
      throw FileError(path, std::string("cannot read the NIfTI voxels: ") + e.what());
    }
  });
  if (volume.size != size)
    throw FileError(path, "ITK read " + size_text(volume.size) + " voxels where the header says " +
                              size_text(size));
  volume.voxel_to_lps = geometry.voxel_to_lps;
  volume.source = path;
  volume.pixel_type = pixel_type;
  volume.warnings = std::move(geometry.warnings);
  return volume;
}

}  // namespace

Volume to_volume(itk_io::Image&& image) {
  Volume volume;
  volume.size = image.size;
  volume.voxels = std::move(image.voxels);
  volume.voxel_to_lps =
      Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(image.voxel_to_lps.data());
  volume.pixel_type = std::move(image.stored_pixel_type);
  return volume;
}

namespace {

Volume read_any_volume(const std::string& path, const VolumeReadOptions& options) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) throw FileError(path, "no such file or folder");
  if (fs::is_directory(status))
    return read_volume_in_child(path, "GDCM's DICOM reader",
                                [&] { return read_dicom_folder(path, options.series_uid); });
  if (fs::is_regular_file(status) && fs::file_size(path, error) == 0)
    throw FileError(path, "the file is empty");
  if (has_nifti_extension(path)) return read_nifti(path);
  return read_volume_in_child(path, "GDCM's DICOM reader", [&] {
    if (!itk_io::is_dicom_file(path))
      throw FileError(path, "neither a NIfTI file (.nii, .nii.gz) nor a DICOM file");
    return read_dicom_file(path);
  });
}

}  // namespace

Volume read_volume(const std::string& path, const VolumeReadOptions& options) {
  Volume volume = read_any_volume(path, options);
  // Whatever ITK made of the position, orientation and spacing tags: a scan must have a place.
  if (!volume.voxel_to_lps.allFinite() ||
      volume.voxel_to_lps.topLeftCorner<3, 3>().determinant() == 0.0)
    throw FileError(path,
                    "the scan's position, orientation or voxel size is not usable (not "
                    "finite, or a zero voxel size)");
  return volume;
}

}  // namespace pf
