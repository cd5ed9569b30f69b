#pragma once
// Reading scans (NIfTI files and DICOM series) into pf::Volume with ITK/GDCM.
// No ITK type appears here, so including this header costs nothing.
#include "core/volume.h"

#include <string>
#include <vector>

namespace pf {

struct DicomSeriesInfo {
  std::string uid;          // SeriesInstanceUID
  std::string description;  // SeriesDescription
  std::string modality;     // e.g. "MR", "CT"
  int number = 0;           // SeriesNumber, 0 when absent
  int files = 0;            // slices found in the folder
};

// The DICOM series in a folder (not recursive). Throws FileError for a missing or empty folder.
std::vector<DicomSeriesInfo> list_dicom_series(const std::string& folder);

struct VolumeReadOptions {
  std::string series_uid;  // which DICOM series of a folder; required when it holds several
};

// Reads a NIfTI file (.nii, .nii.gz), a single DICOM file, or a DICOM folder.
// Throws FileError naming the file and the problem; fills Volume::warnings with what the user
// must be told (which NIfTI transform was used and why, uneven DICOM slice spacing, ...).
Volume read_volume(const std::string& path, const VolumeReadOptions& options = {});

}  // namespace pf
