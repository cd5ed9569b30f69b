#pragma once
// DICOM halves of read_volume (io/volume/volume_reader.h).
#include "core/types/volume.h"

#include <string>

namespace pf {

Volume read_dicom_file(const std::string& path);
// `series_uid` may be empty when the folder holds one series.
Volume read_dicom_folder(const std::string& folder, const std::string& series_uid);

}  // namespace pf
