#pragma once
// Third-party readers (VTK, ITK, GDCM) run in a child process. They are not ours to fix, our
// sanitizers and fuzzers do not instrument them, and a broken file can crash them (VTK 9.1's PLY
// reader double-frees on a truncated file), hang them or make them allocate without bound.
// Validating every format they read before them would mean writing those readers again; a
// child process (as Slicer runs its CLI modules) keeps the app, and the clinician's unsaved
// markers, alive whatever the reader does: a crash or a hang becomes a FileError naming the file.
#include <cstdint>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace pf {

// The child's result, as bytes: values are written and read back in the same order.
class ByteWriter {
 public:
  void bytes(const void* data, std::size_t count) {
    if (count == 0) return;  // an empty matrix's data() may be null
    buffer_.append(static_cast<const char*>(data), count);
  }
  template <typename T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof(T));
  }
  void text(const std::string& s) {
    value<std::uint64_t>(s.size());
    bytes(s.data(), s.size());
  }
  const std::string& buffer() const { return buffer_; }

 private:
  std::string buffer_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::string& buffer) : buffer_(buffer) {}
  void bytes(void* data, std::size_t count) {
    if (count == 0) return;  // an empty matrix's data() may be null
    if (count > buffer_.size() - position_) throw std::runtime_error("isolated read: short result");
    std::memcpy(data, buffer_.data() + position_, count);
    position_ += count;
  }
  template <typename T>
  T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    bytes(&v, sizeof(T));
    return v;
  }
  std::string text() {
    const auto count = value<std::uint64_t>();
    if (count > buffer_.size() - position_) throw std::runtime_error("isolated read: short result");
    std::string s = buffer_.substr(position_, count);
    position_ += count;
    return s;
  }

 private:
  const std::string& buffer_;
  std::size_t position_ = 0;
};

// Runs `read` in a forked child and returns what it wrote. A FileError thrown in the child is
// thrown again here; any other exception becomes a FileError naming `path`. A child that crashes,
// is killed or is still running after `timeout_seconds` (it is then killed) gives a FileError
// naming `path` and `reader` ("VTK's PLY reader"). The child's stderr is discarded: what the
// user must know comes back in the result or the error. `timeout_seconds` <= 0: the default,
// $PLASTICFIT_READER_TIMEOUT or else 300 s (a fuzzed DICOM header can keep GDCM busy for
// minutes; the fuzz runs set a few seconds).
std::string read_in_child(const std::string& path, const std::string& reader,
                          const std::function<void(ByteWriter&)>& read, int timeout_seconds = 0);

}  // namespace pf
