#pragma once
// Reading scans (NIfTI files and DICOM series) into pf::Volume with ITK/GDCM.
// No ITK type appears here, so including this header costs nothing.
#include "core/types/volume.h"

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

// Reads a NIfTI file (.nii, .nii.gz), a single DICOM file, or a DICOM folder (not recursive).
// Throws FileError naming the file and the problem; fills Volume::warnings with what the user
// must be told (which NIfTI transform was used and why, uneven DICOM slice spacing, ...).
//
// NIfTI: the geometry comes from our own parse of the header (io/volume/nifti_header.h): the
// sform when valid (code > 0, orthogonal columns), warning when a valid qform disagrees; the
// qform when the sform is sheared or absent; the pixdim diagonal when both codes are 0. ITK only
// reads the voxels. 4-D files, NIfTI-2 and non-scalar types are refused.
//
// DICOM folders: several series need `options.series_uid` (list them with list_dicom_series).
// The geometry is computed from each slice's ImagePositionPatient/ImageOrientationPatient,
// sorted along the slice normal. Unevenly spaced slices are NOT resampled: the origin is the
// first slice's position (exact), the slice spacing is the mean step, and a warning gives the
// smallest and largest step and the largest slice position error (mm) the mean spacing implies
// (io/volume/slice_stack.h).
//
// Compressed DICOM is decoded by GDCM; a transfer syntax it cannot decode gives a FileError that
// names the syntax (UID and name).
Volume read_volume(const std::string& path, const VolumeReadOptions& options = {});

}  // namespace pf
