#pragma once
// Asks which DICOM series of a folder to open when it holds several.
#include "io/volume/volume_reader.h"

#include <QString>
#include <vector>

class QWidget;

namespace pf {

// The chosen series' UID, or an empty string when the user cancels.
QString choose_dicom_series(const std::vector<DicomSeriesInfo>& series, QWidget* parent);

}  // namespace pf
