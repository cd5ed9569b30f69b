// A folder of DICOM files (the input split at kFileSeparator lines): listed, then read.
#include "fuzz_input.h"
#include "io/volume/volume_reader.h"

#include <filesystem>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path folder = pf::fuzz::scratch_folder() / "series";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const std::vector<std::string> files = pf::fuzz::split_files(data, size);
  for (std::size_t k = 0; k < files.size() && k < 8; ++k) {
    pf::fuzz::write_input("series/slice" + std::to_string(k) + ".dcm",
                          reinterpret_cast<const std::uint8_t*>(files[k].data()), files[k].size());
  }
  pf::fuzz::expect_success_or_file_error(folder.string(), [&] {
    const std::vector<pf::DicomSeriesInfo> series = pf::list_dicom_series(folder.string());
    pf::VolumeReadOptions options;
    options.series_uid = series.front().uid;
    pf::read_volume(folder.string(), options);
  });
  return 0;
}
