// A marker file: Slicer .mrk.json, .fcsv, or a marker CSV read as points and as pairs
// (PF_FUZZ_EXTENSION).
#include "fuzz_input.h"
#include "io/markers/marker_io.h"

#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view extension = PF_FUZZ_EXTENSION;
  const std::string path =
      pf::fuzz::write_input(std::string("markers") + PF_FUZZ_EXTENSION, data, size);
  pf::fuzz::expect_success_or_file_error(path, [&] {
    if (extension == ".mrk.json") {
      std::vector<std::string> warnings;
      pf::read_markups_json(path, warnings);
    } else if (extension == ".fcsv") {
      pf::read_fcsv(path);
    }
  });
  if (extension == ".csv") {
    pf::fuzz::expect_success_or_file_error(path, [&] { pf::read_point_csv(path); });
    pf::fuzz::expect_success_or_file_error(path, [&] { pf::read_pair_csv(path); });
  }
  return 0;
}
