#include "tests/support/file_errors.h"

#include "io/file_error.h"

#include <gtest/gtest.h>

namespace pf::test {

void expect_file_error(const std::function<void()>& action, const std::string& path,
                       std::initializer_list<std::string> fragments) {
  try {
    action();
    ADD_FAILURE() << "no FileError for " << path;
  } catch (const FileError& error) {
    const std::string message = error.what();
    EXPECT_EQ(error.path(), path) << message;
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    for (const std::string& fragment : fragments) {
      EXPECT_NE(error.problem().find(fragment), std::string::npos)
          << "'" << fragment << "' is not in: " << message;
    }
  }
}

void expect_file_error(const std::function<void()>& action, const std::string& path,
                       const std::string& fragment) {
  expect_file_error(action, path, {fragment});
}

}  // namespace pf::test
