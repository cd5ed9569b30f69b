#pragma once
// The pf::FileError a test expects from reading or writing a file: the message a user sees must
// name the file and say what is wrong with it.
#include <functional>
#include <initializer_list>
#include <string>

namespace pf::test {

// `action` must throw a FileError for `path` whose message starts with "path: " and whose
// problem holds every fragment.
void expect_file_error(const std::function<void()>& action, const std::string& path,
                       std::initializer_list<std::string> fragments);

void expect_file_error(const std::function<void()>& action, const std::string& path,
                       const std::string& fragment);

}  // namespace pf::test
