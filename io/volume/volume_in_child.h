#pragma once
// ITK's and GDCM's readers run in a child process (io/isolated_read.h): the Volume (or the
// list of series) comes back through a byte stream (internal to io/volume).
#include "core/types/volume.h"
#include "io/volume/volume_reader.h"

#include <functional>
#include <string>
#include <vector>

namespace pf {

// Runs `read` in a child; `reader` names it in errors ("ITK's NIfTI reader").
Volume read_volume_in_child(const std::string& path, const std::string& reader,
                            const std::function<Volume()>& read);

std::vector<DicomSeriesInfo> list_series_in_child(
    const std::string& folder, const std::function<std::vector<DicomSeriesInfo>()>& list);

}  // namespace pf
