#include "io/volume/volume_in_child.h"

#include "io/isolated_read.h"

namespace pf {

Volume read_volume_in_child(const std::string& path, const std::string& reader,
                            const std::function<Volume()>& read) {
  const std::string bytes = read_in_child(path, reader, [&](ByteWriter& out) {
    const Volume volume = read();
    out.value(volume.size);
    out.value<std::uint64_t>(volume.voxels.size());
    out.bytes(volume.voxels.data(), sizeof(float) * volume.voxels.size());
    out.bytes(volume.voxel_to_lps.data(), sizeof(double) * 16);
    out.text(volume.source);
    out.text(volume.pixel_type);
    out.value<std::uint64_t>(volume.warnings.size());
    for (const std::string& warning : volume.warnings) out.text(warning);
  });
  ByteReader in(bytes);
  Volume volume;
  volume.size = in.value<std::array<int, 3>>();
  volume.voxels.resize(in.value<std::uint64_t>());
  in.bytes(volume.voxels.data(), sizeof(float) * volume.voxels.size());
  in.bytes(volume.voxel_to_lps.data(), sizeof(double) * 16);
  volume.source = in.text();
  volume.pixel_type = in.text();
  volume.warnings.resize(in.value<std::uint64_t>());
  for (std::string& warning : volume.warnings) warning = in.text();
  return volume;
}

std::vector<DicomSeriesInfo> list_series_in_child(
    const std::string& folder, const std::function<std::vector<DicomSeriesInfo>()>& list) {
  const std::string bytes = read_in_child(folder, "GDCM's DICOM scanner", [&](ByteWriter& out) {
    const std::vector<DicomSeriesInfo> series = list();
    out.value<std::uint64_t>(series.size());
    for (const DicomSeriesInfo& s : series) {
      out.text(s.uid);
      out.text(s.description);
      out.text(s.modality);
      out.value(s.number);
      out.value(s.files);
    }
  });
  ByteReader in(bytes);
  std::vector<DicomSeriesInfo> series(in.value<std::uint64_t>());
  for (DicomSeriesInfo& s : series) {
    s.uid = in.text();
    s.description = in.text();
    s.modality = in.text();
    s.number = in.value<int>();
    s.files = in.value<int>();
  }
  return series;
}

}  // namespace pf
