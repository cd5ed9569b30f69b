#pragma once
// A small project a test saves and reads: a scan, two organs with markers of every kind (one
// with changed settings, a result and a colour), and a bone with a patient mesh. The files it
// names exist (their contents do not matter to the project file).
#include "io/project/project.h"

#include <filesystem>

namespace pf::test {

// The project's files under `dir`; the project is to be saved as `dir`/hand.plasticfit.
Project project_in(const std::filesystem::path& dir);

// Fails the test unless `a` and `b` hold the same organs, markers, settings and files.
void expect_same_project(const Project& a, const Project& b);

}  // namespace pf::test
