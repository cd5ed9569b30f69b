#pragma once
// What every fuzz target shares: the input written to files where the readers expect them, and
// the one outcome allowed besides success, a pf::FileError naming one of those files.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace pf::fuzz {

// This process's scratch folder (under $TMPDIR), emptied on first use and removed at exit.
const std::filesystem::path& scratch_folder();

// Writes `size` bytes to scratch_folder() / name and returns the path.
std::string write_input(const std::string& name, const std::uint8_t* data, std::size_t size);

// The input split at each kFileSeparator line: the files of a folder, or a pair of files.
inline constexpr const char* kFileSeparator = "\n=== next file ===\n";
std::vector<std::string> split_files(const std::uint8_t* data, std::size_t size);

// Runs `read`; returns when it succeeds or throws a FileError whose path is `path` or lies
// under it (a folder), or with `any_file`, names any file (a case may name files anywhere).
// Anything else (another exception, an error naming some other file or saying nothing) is a
// bug: it is printed and the process aborts, which libFuzzer records as a crash.
void expect_success_or_file_error(const std::string& path, const std::function<void()>& read,
                                  bool any_file = false);

}  // namespace pf::fuzz
