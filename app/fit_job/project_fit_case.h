#pragma once
// A project's organs as fit jobs: the organ's template, markers and settings as the FitCase that
// `fit` runs on a case folder, and where each organ's results go.
#include "io/fit_case/fit_case.h"
#include "io/project/project.h"

#include <string>
#include <vector>

namespace pf {

// True for a project file (a name ending in ".plasticfit"), false for a case.
bool is_project_file(const std::string& path);

// The organ's fit case; its path is the project file, which messages name. Throws pf::FileError
// naming the project when the organ has no markers.
FitCase organ_fit_case(const std::string& project_path, const Organ& organ);

// "<project folder>/results": where fits of a project go when no output folder is given.
std::string default_results_dir(const std::string& project_path);

// One output folder per organ, in the project's order, under `results_dir`: the organ's name
// as a file name, made unique when two names differ only in punctuation.
std::vector<std::string> organ_output_dirs(const std::string& results_dir, const Project& project);

}  // namespace pf
