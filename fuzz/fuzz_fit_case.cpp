// A fit case's JSON: read as a case file naming the files beside it, and as the settings file
// (plasticfit.json) of a case folder.
#include "fuzz_input.h"
#include "io/fit_case/fit_case.h"

#include <filesystem>

namespace {

void write_text(const std::string& name, const std::string& text) {
  pf::fuzz::write_input(name, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

// The files a case names (the seeds use these names), written once.
const std::filesystem::path& case_folder() {
  static const std::filesystem::path folder = [] {
    const std::string tetrahedron =
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    write_text("case/template.obj", tetrahedron);
    write_text("case/skin.obj", tetrahedron);
    write_text(
        "case/landmarks.csv",
        "template_x,template_y,template_z,target_x,target_y,target_z,label\n0,0,0,0.1,0,0,a\n");
    write_text("case/icp.csv", "x,y,z\n1,0,0\n0,1,0\n");
    write_text("case/markers.mrk.json",
               R"({"markups":[{"type":"Fiducial","controlPoints":[{"position":[0,0,1]}]}]})");
    return pf::fuzz::scratch_folder() / "case";
  }();
  return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path& folder = case_folder();
  const std::string case_file = pf::fuzz::write_input("case/case.json", data, size);
  pf::fuzz::expect_success_or_file_error(
      folder.string(), [&] { pf::read_fit_case(case_file); }, true);
  pf::fuzz::write_input("case/plasticfit.json", data, size);
  pf::fuzz::expect_success_or_file_error(
      folder.string(), [&] { pf::read_fit_case(folder.string()); }, true);
  std::filesystem::remove(folder / "plasticfit.json");
  return 0;
}
