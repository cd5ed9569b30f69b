#pragma once
// Writes that never leave a half-written file in place of a good one: write to a temporary
// file beside the target, flush and fsync it, then rename it over the target.
#include <functional>
#include <ostream>
#include <string>

namespace pf {

// Calls `write` with a stream to a temporary file and renames it to `path` on success.
// Throws FileError naming `path` if writing, flushing or renaming fails; the old file survives.
void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);

// For writers that need a file name (e.g. VTK's): `write` gets the temporary path to write to.
void replace_file_atomically(const std::string& path,
                             const std::function<void(const std::string& temporary)>& write);

// Throws FileError when `path` exists but is not a regular file: an atomic write renames over
// the target, which must never replace a device (/dev/full), a FIFO or a folder. The writers
// below check it themselves; call it to check several targets before writing any of them.
void require_replaceable(const std::string& path);

std::string read_text_file(const std::string& path);

}  // namespace pf
