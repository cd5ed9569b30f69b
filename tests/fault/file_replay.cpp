#include "tests/fault/file_replay.h"

#include "io/fit_case/fit_case.h"
#include "io/markers/marker_io.h"
#include "io/mesh/mesh_io.h"
#include "io/volume/volume_reader.h"

#include <cctype>
#include <vector>

namespace pf::test {

namespace {

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

void read_as_the_app_does(const std::string& path) {
  if (ends_with(path, ".nii") || ends_with(path, ".dcm")) {
    read_volume(path);
  } else if (ends_with(path, ".mrk.json")) {
    std::vector<std::string> warnings;
    read_markups_json(path, warnings);
  } else if (ends_with(path, ".fcsv")) {
    read_fcsv(path);
  } else if (ends_with(path, "pairs.csv")) {
    read_pair_csv(path);
  } else if (ends_with(path, ".csv")) {
    read_point_csv(path);
  } else if (ends_with(path, ".json")) {
    read_fit_case(path);
  } else {
    read_mesh(path);
  }
}

std::string test_name_of_file(std::string file) {
  for (char& c : file)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return file;
}

}  // namespace pf::test
