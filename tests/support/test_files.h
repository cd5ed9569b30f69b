#pragma once
// Files a test writes and reads. Every test case has its own folder, as ctest runs test cases
// in parallel.
#include <filesystem>
#include <string>
#include <vector>

namespace pf::test {

// <test output>/<suite>/<test> of the running test, created if missing. Throws std::logic_error
// outside a running test.
std::filesystem::path test_folder();

// test_folder() / name, emptied and created: scratch space for the files this run writes.
std::filesystem::path fresh_folder(const std::string& name);

// test_folder() / name with nothing there, for a folder the program under test creates: any
// file found in it later was written by this run.
std::filesystem::path absent_path(const std::string& name);

// Writes `contents` byte for byte, creating the parent folders; returns the path as a string.
std::string write_text(const std::filesystem::path& path, const std::string& contents);

// Writes `bytes` as they are, creating the parent folders.
void write_bytes(const std::filesystem::path& path, const std::vector<unsigned char>& bytes);

// The bytes of the file; empty when it cannot be read.
std::string read_text(const std::filesystem::path& path);

// `relative` under the project's real test data (tests/data; NOTICE.md there says what each is).
std::string test_data(const std::string& relative);

// The demo's real T1 scan (resources/demo/scan.nii.gz, the ITK examples' KmeansTest_T1UCharRaw),
// which the tests read there rather than keep a second copy.
std::string demo_scan();

}  // namespace pf::test
