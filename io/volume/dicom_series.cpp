#include "io/file_error.h"
#include "io/volume/dicom_volume.h"
#include "io/volume/gdcm_warnings.h"
#include "io/volume/itk_image_io.h"
#include "io/volume/slice_stack.h"
#include "io/volume/volume_in_child.h"
#include "io/volume/volume_reader.h"

#include <gdcmExplicitDataElement.h>
#include <gdcmImplicitDataElement.h>
#include <gdcmReader.h>
#include <gdcmScanner.h>
#include <gdcmTransferSyntax.h>
#include <gdcmUIDs.h>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>

namespace pf {
namespace {

namespace fs = std::filesystem;

const gdcm::Tag kTransferSyntax(0x0002, 0x0010);
const gdcm::Tag kModality(0x0008, 0x0060);
const gdcm::Tag kSeriesDescription(0x0008, 0x103e);
const gdcm::Tag kSeriesInstanceUid(0x0020, 0x000e);
const gdcm::Tag kSeriesNumber(0x0020, 0x0011);
const gdcm::Tag kInstanceNumber(0x0020, 0x0013);
const gdcm::Tag kImagePosition(0x0020, 0x0032);
const gdcm::Tag kImageOrientation(0x0020, 0x0037);
const gdcm::Tag kNumberOfFrames(0x0028, 0x0008);
const gdcm::Tag kPixelSpacing(0x0028, 0x0030);
const gdcm::Tag kPixelData(0x7fe0, 0x0010);
const gdcm::Tag kFirstDataSetTag(0x0008, 0x0000);

// DICOM pads values with spaces (and UIDs with a NUL).
std::string trimmed(const char* value) {
  if (!value) return {};
  std::string text(value);
  const auto first = text.find_first_not_of(" \0", 0, 2);
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(" \0", std::string::npos, 2) - first + 1);
}

// A decimal-string (DS/IS) value with several parts: "a\b\c".
std::vector<double> decimals(const std::string& text) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size() && !text.empty()) {
    const std::size_t end = std::min(text.find('\\', start), text.size());
    const std::string part = text.substr(start, end - start);
    char* parsed_end = nullptr;
    const double value = std::strtod(part.c_str(), &parsed_end);
    if (parsed_end == part.c_str()) return {};
    values.push_back(value);
    start = end + 1;
  }
  return values;
}

// The values of a few header tags for a set of files (GDCM stops reading before the pixels).
class TagTable {
 public:
  TagTable(const std::vector<std::string>& files, std::initializer_list<gdcm::Tag> tags) {
    const SilencedGdcmWarnings silenced;
    for (const gdcm::Tag& tag : tags) scanner_.AddTag(tag);
    scanner_.Scan(files);
  }
  bool is_dicom(const std::string& file) const { return scanner_.IsKey(file.c_str()); }
  std::string text(const std::string& file, const gdcm::Tag& tag) const {
    return trimmed(scanner_.GetValue(file.c_str(), tag));
  }
  std::vector<double> numbers(const std::string& file, const gdcm::Tag& tag) const {
    return decimals(text(file, tag));
  }

 private:
  gdcm::Scanner scanner_;
};

struct TransferSyntaxInfo {
  std::string uid, name;
  bool compressed = false;
  std::string describe() const { return uid + " (" + name + ")"; }
};

TransferSyntaxInfo transfer_syntax_of(const std::string& path) {
  TransferSyntaxInfo info{"unknown", "unreadable file meta information"};
  const SilencedGdcmWarnings silenced;
  gdcm::Reader reader;
  reader.SetFileName(path.c_str());
  reader.ReadUpToTag(kFirstDataSetTag);
  const gdcm::FileMetaInformation& meta = reader.GetFile().GetHeader();
  if (!meta.FindDataElement(kTransferSyntax)) return info;
  const gdcm::ByteValue* value = meta.GetDataElement(kTransferSyntax).GetByteValue();
  if (!value) return info;
  info.uid = trimmed(std::string(value->GetPointer(), value->GetLength()).c_str());
  gdcm::UIDs uids;
  info.name = uids.SetFromUID(info.uid.c_str()) ? uids.GetName() : "not a known transfer syntax";
  const gdcm::TransferSyntax syntax = gdcm::TransferSyntax::GetTSType(info.uid.c_str());
  info.compressed = syntax.IsEncapsulated() ||
                    syntax == gdcm::TransferSyntax::DeflatedExplicitVRLittleEndian ||
                    syntax == gdcm::TransferSyntax::TS_END;
  return info;
}

// A pixel read that failed: name the transfer syntax, since an unsupported compression is
// the usual reason a readable header comes with unreadable pixels.
FileError pixel_data_error(const std::string& path, const std::string& itk_problem) {
  const TransferSyntaxInfo syntax = transfer_syntax_of(path);
  if (syntax.compressed)
    return FileError(path, "cannot decode the pixel data in transfer syntax " + syntax.describe() +
                               ": not supported by this build's GDCM, or corrupt (" + itk_problem +
                               ")");
  return FileError(path, "cannot read the pixel data (transfer syntax " + syntax.describe() +
                             "; truncated or corrupt file?): " + itk_problem);
}

// GDCM accepts pixel data cut short by the end of the file ("Incomplete Pixel Data") and ITK
// then returns an image with made-up pixels: refuse files shorter than their header says.
void check_pixel_data_complete(const std::string& path) {
  const SilencedGdcmWarnings silenced;
  gdcm::Reader reader;
  reader.SetFileName(path.c_str());
  if (!reader.ReadUpToTag(kPixelData)) return;  // ITK has already read it
  const gdcm::File& file = reader.GetFile();
  const gdcm::TransferSyntax syntax = file.GetHeader().GetDataSetTransferSyntax();
  // Deflate: the data set lengths are those of the inflated stream.
  if (syntax == gdcm::TransferSyntax::DeflatedExplicitVRLittleEndian) return;
  const gdcm::DataSet& data = file.GetDataSet();
  // The meta information (with preamble) plus every element up to the end of the pixel data.
  const std::uintmax_t needed =
      static_cast<std::uintmax_t>(file.GetHeader().GetFullLength()) +
      (syntax.GetNegociatedType() == gdcm::TransferSyntax::Implicit
           ? static_cast<std::uintmax_t>(data.GetLength<gdcm::ImplicitDataElement>())
           : static_cast<std::uintmax_t>(data.GetLength<gdcm::ExplicitDataElement>()));
  std::error_code error;
  const std::uintmax_t file_bytes = fs::file_size(path, error);
  if (!error && file_bytes < needed)
    throw FileError(path, "truncated: its pixel data ends at byte " + std::to_string(needed) +
                              " but the file ends after " + std::to_string(file_bytes) + " bytes");
}

struct FolderSeries {
  DicomSeriesInfo info;
  std::vector<std::string> files;
};

std::vector<FolderSeries> series_of_folder(const std::string& folder) {
  std::error_code error;
  const fs::file_status status = fs::status(folder, error);
  if (!fs::exists(status)) throw FileError(folder, "no such folder");
  if (!fs::is_directory(status)) throw FileError(folder, "not a folder");
  if (fs::directory_iterator(folder, error) == fs::directory_iterator())
    throw FileError(folder, error ? "cannot list the folder: " + error.message()
                                  : std::string("the folder is empty"));
  // GDCM's scanner reads each header only up to the tags asked for; ITK's GDCMSeriesFileNames
  // parses whole files, which takes seconds on files with trailing padding (brain_001.dcm).
  std::vector<std::string> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, error))
    if (entry.is_regular_file(error)) files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  const TagTable tags(
      files, {kModality, kSeriesDescription, kSeriesInstanceUid, kSeriesNumber, kInstanceNumber});
  std::vector<FolderSeries> series;
  for (const std::string& file : files) {
    const std::string uid = tags.text(file, kSeriesInstanceUid);
    if (!tags.is_dicom(file) || uid.empty()) continue;
    auto same = std::find_if(series.begin(), series.end(),
                             [&](const FolderSeries& s) { return s.info.uid == uid; });
    if (same == series.end()) {
      DicomSeriesInfo info;
      info.uid = uid;
      info.description = tags.text(file, kSeriesDescription);
      info.modality = tags.text(file, kModality);
      info.number = std::atoi(tags.text(file, kSeriesNumber).c_str());
      series.push_back({info, {}});
      same = series.end() - 1;
    }
    same->files.push_back(file);
  }
  if (series.empty())
    throw FileError(folder, "no DICOM series (no DICOM image files) in the folder");
  // Instance order; the geometry (slice_stack.h) re-sorts along the slice normal when it can.
  for (FolderSeries& s : series) {
    s.info.files = static_cast<int>(s.files.size());
    const auto instance = [&](const std::string& file) {
      return std::atoi(tags.text(file, kInstanceNumber).c_str());
    };
    std::stable_sort(
        s.files.begin(), s.files.end(),
        [&](const std::string& a, const std::string& b) { return instance(a) < instance(b); });
  }
  std::sort(series.begin(), series.end(), [](const FolderSeries& a, const FolderSeries& b) {
    return a.info.number != b.info.number ? a.info.number < b.info.number : a.info.uid < b.info.uid;
  });
  return series;
}

std::string series_list(const std::vector<FolderSeries>& series) {
  std::string text;
  for (const FolderSeries& s : series) {
    if (!text.empty()) text += "; ";
    text += s.info.uid + " (" +
            (s.info.description.empty() ? std::string("no description")
                                        : "\"" + s.info.description + "\"") +
            ", " + (s.info.modality.empty() ? std::string("no modality") : s.info.modality) + ", " +
            std::to_string(s.info.files) + (s.info.files == 1 ? " file)" : " files)");
  }
  return text;
}

Volume read_slices(const std::string& folder, const std::vector<std::string>& files) {
  Volume volume;
  try {
    volume = to_volume(itk_io::read_dicom_series(files));
  } catch (const itk_io::ItkReadError& e) {
    throw pixel_data_error(files.front(),
                           std::string("reading the series of ") + folder + " failed: " + e.what());
  }
  for (const std::string& file : files) check_pixel_data_complete(file);
  return volume;
}

bool same_values(const std::vector<double>& a, const std::vector<double>& b, double tolerance) {
  if (a.size() != b.size()) return false;
  for (std::size_t n = 0; n < a.size(); ++n)
    if (std::abs(a[n] - b[n]) > tolerance) return false;
  return true;
}

// Several single-frame slices: geometry from each slice's position and orientation (see
// slice_stack.h for what happens to uneven gaps).
Volume read_slice_stack(const std::string& folder, const std::vector<std::string>& files) {
  const TagTable tags(files, {kImagePosition, kImageOrientation, kPixelSpacing, kNumberOfFrames});
  const std::string& first = files.front();
  const std::vector<double> orientation = tags.numbers(first, kImageOrientation);
  const std::vector<double> pixel_spacing = tags.numbers(first, kPixelSpacing);
  std::vector<Eigen::Vector3d> positions;
  for (const std::string& file : files) {
    const std::vector<double> frames = tags.numbers(file, kNumberOfFrames);
    if (!frames.empty() && frames.front() > 1)
      throw FileError(file, "is a multi-frame image inside a series of " +
                                std::to_string(files.size()) + " files; read it on its own");
    const std::vector<double> position = tags.numbers(file, kImagePosition);
    if (position.size() == 3) positions.emplace_back(position[0], position[1], position[2]);
    if (!same_values(tags.numbers(file, kImageOrientation), orientation, 1e-4))
      throw FileError(folder, "slices of one series have different orientations (" + first +
                                  " and " + file + "): not a single volume");
    if (!same_values(tags.numbers(file, kPixelSpacing), pixel_spacing, 1e-4))
      throw FileError(folder, "slices of one series have different pixel spacings (" + first +
                                  " and " + file + ")");
  }
  if (positions.size() != files.size() || orientation.size() != 6) {
    Volume volume = read_slices(folder, files);
    volume.warnings.push_back(
        "the slices carry no ImagePositionPatient/ImageOrientationPatient: their order is "
        "ITK's and the volume's position and orientation in the patient are unknown");
    return volume;
  }
  std::vector<std::string> warnings;
  Eigen::Vector2d spacing_ij(1.0, 1.0);
  if (pixel_spacing.size() == 2)
    spacing_ij = Eigen::Vector2d(pixel_spacing[1], pixel_spacing[0]);
  else
    warnings.push_back("the slices have no PixelSpacing: 1 mm pixels assumed");
  SliceStack stack;
  try {
    stack =
        stack_slices(positions, Eigen::Vector3d(orientation[0], orientation[1], orientation[2]),
                     Eigen::Vector3d(orientation[3], orientation[4], orientation[5]), spacing_ij);
  } catch (const std::invalid_argument& e) {
    throw FileError(folder, e.what());
  }
  std::vector<std::string> ordered;
  for (const std::size_t index : stack.order) ordered.push_back(files[index]);
  Volume volume = read_slices(folder, ordered);
  if (volume.size[2] != static_cast<int>(files.size()))
    throw FileError(folder, "ITK stacked " + std::to_string(volume.size[2]) + " slices from " +
                                std::to_string(files.size()) + " files");
  volume.voxel_to_lps = stack.voxel_to_lps;
  if (stack.irregular()) warnings.push_back(stack.irregular_spacing_warning());
  volume.warnings = std::move(warnings);
  return volume;
}

}  // namespace

std::vector<DicomSeriesInfo> list_dicom_series(const std::string& folder) {
  return list_series_in_child(folder, [&] {
    std::vector<DicomSeriesInfo> infos;
    for (const FolderSeries& series : series_of_folder(folder)) infos.push_back(series.info);
    return infos;
  });
}

Volume read_dicom_file(const std::string& path) {
  Volume volume;
  try {
    volume = to_volume(itk_io::read_dicom_file(path));
  } catch (const itk_io::ItkReadError& e) {
    throw pixel_data_error(path, e.what());
  }
  check_pixel_data_complete(path);
  volume.source = path;
  const TagTable tags({path}, {kImagePosition, kImageOrientation});
  if (tags.numbers(path, kImagePosition).size() != 3 ||
      tags.numbers(path, kImageOrientation).size() != 6)
    volume.warnings.push_back(
        "no ImagePositionPatient/ImageOrientationPatient in the file: the image's position and "
        "orientation in the patient are unknown (origin 0, axes along L, P, S)");
  return volume;
}

Volume read_dicom_folder(const std::string& folder, const std::string& series_uid) {
  const std::vector<FolderSeries> series = series_of_folder(folder);
  auto chosen = series.begin();
  if (series_uid.empty()) {
    if (series.size() > 1)
      throw FileError(folder, "holds " + std::to_string(series.size()) +
                                  " DICOM series; choose one by its UID (--series UID): " +
                                  series_list(series));
  } else {
    chosen = std::find_if(series.begin(), series.end(),
                          [&](const FolderSeries& s) { return s.info.uid == series_uid; });
    if (chosen == series.end())
      throw FileError(folder, "has no DICOM series with UID " + series_uid +
                                  "; it holds: " + series_list(series));
  }
  Volume volume = chosen->files.size() == 1 ? read_dicom_file(chosen->files.front())
                                            : read_slice_stack(folder, chosen->files);
  volume.source = folder;
  return volume;
}

}  // namespace pf
