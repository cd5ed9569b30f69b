// A TetGen .node/.ele pair: the input is the .node, a kFileSeparator line, then the .ele.
#include "fuzz_input.h"
#include "io/mesh/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> files = pf::fuzz::split_files(data, size);
  files.resize(2);
  const auto write = [](const char* name, const std::string& text) {
    return pf::fuzz::write_input(name, reinterpret_cast<const std::uint8_t*>(text.data()),
                                 text.size());
  };
  const std::string node = write("pair/mesh.node", files[0]);
  write("pair/mesh.ele", files[1]);
  const std::string pair_folder = (pf::fuzz::scratch_folder() / "pair").string();
  pf::fuzz::expect_success_or_file_error(pair_folder, [&] { pf::read_mesh(node); });
  return 0;
}
