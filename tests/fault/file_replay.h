#pragma once
// What the fault tests that replay input files share: the file read by the reader the app (and
// the fuzz target of that kind of file) uses for its name, and a test name made from the file's.
#include <string>

namespace pf::test {

// Reads `path` with the reader chosen by its name: .nii/.dcm volumes, .mrk.json, .fcsv,
// *pairs.csv pairs, other .csv points, other .json fit cases, anything else a mesh (a .node or
// .ele with its pair).
void read_as_the_app_does(const std::string& path);

// `file` with every character that cannot be in a GoogleTest name replaced by '_'.
std::string test_name_of_file(std::string file);

}  // namespace pf::test
