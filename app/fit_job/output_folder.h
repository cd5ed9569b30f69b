#pragma once
// The output folder of a CLI job: created if needed, and every file the job will write checked
// before the (long) work starts, so that a bad folder fails at once and not after a fit.
#include <initializer_list>
#include <string>
#include <vector>

namespace pf {

// The paths of `names` inside `dir`, in the same order. Throws FileError when the folder cannot
// be created or one of the files exists and is not a regular file.
std::vector<std::string> prepare_output_files(const std::string& dir,
                                              std::initializer_list<const char*> names);

}  // namespace pf
