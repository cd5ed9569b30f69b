// Any mesh file read_mesh reads by its extension (PF_FUZZ_EXTENSION: ".obj", ".stl", ...).
#include "fuzz_input.h"
#include "io/mesh/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      pf::fuzz::write_input(std::string("mesh") + PF_FUZZ_EXTENSION, data, size);
  pf::fuzz::expect_success_or_file_error(path, [&] { pf::read_mesh(path); });
  return 0;
}
