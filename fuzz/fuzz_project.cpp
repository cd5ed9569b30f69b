// A project file (.plasticfit), then, after a kFileSeparator line, its autosave journal: the
// project is read, and the journal restored onto it, as the app does when it reopens a project.
#include "fuzz_input.h"
#include "io/project/journal.h"
#include "io/project/project.h"

#include <filesystem>

namespace {

void write_text(const std::string& name, const std::string& text) {
  pf::fuzz::write_input(name, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

// The files the seeds' projects name, written once.
const std::filesystem::path& project_folder() {
  static const std::filesystem::path folder = [] {
    write_text("project/templates/biceps.obj",
               "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
    write_text("project/biceps.icp.mrk.json",
               R"({"markups":[{"type":"Fiducial","plasticfit":{"kind":"icp"},)"
               R"("controlPoints":[{"label":"a","position":[0,0,1]}]}]})");
    return pf::fuzz::scratch_folder() / "project";
  }();
  return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path& folder = project_folder();
  std::vector<std::string> files = pf::fuzz::split_files(data, size);
  const std::string project = (folder / "muscles.plasticfit").string();
  write_text("project/muscles.plasticfit", files[0]);
  pf::fuzz::expect_success_or_file_error(
      folder.string(),
      [&] {
        std::vector<std::string> warnings;
        pf::read_project(project, warnings);
      },
      true);
  if (files.size() > 1) {
    const std::string journal = pf::journal_path_for(project);
    write_text("project/" + std::filesystem::path(journal).filename().string(), files[1]);
    pf::fuzz::expect_success_or_file_error(
        folder.string(), [&] { pf::restore_from_journal(journal); }, true);
    std::filesystem::remove(journal);
  }
  return 0;
}
