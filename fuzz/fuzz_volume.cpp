// A NIfTI (.nii) or DICOM (.dcm) file, as read_volume reads it (PF_FUZZ_EXTENSION).
#include "fuzz_input.h"
#include "io/volume/volume_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      pf::fuzz::write_input(std::string("volume") + PF_FUZZ_EXTENSION, data, size);
  pf::fuzz::expect_success_or_file_error(path, [&] { pf::read_volume(path); });
  return 0;
}
