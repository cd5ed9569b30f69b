#include "io/mesh/ply_structure.h"

#include "io/atomic_file.h"
#include "io/file_error.h"
#include "io/mesh/text_lines.h"

#include <cstdint>
#include <cstring>
#include <map>
#include <vector>

namespace pf::mesh_formats {

namespace {

struct PlyProperty {
  std::size_t size = 0;        // bytes of a scalar, or of each list item
  std::size_t count_size = 0;  // bytes of a list's count; 0 for a scalar
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  std::string format;
  std::vector<PlyElement> elements;
  std::size_t body = 0;  // offset of the first byte after "end_header\n"
};

std::size_t type_size(const TextLines& lines, std::string_view type) {
  static const std::map<std::string_view, std::size_t> sizes = {
      {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
      {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto found = sizes.find(type);
  if (found == sizes.end()) lines.fail("unknown PLY type '" + std::string(type) + "'");
  return found->second;
}

PlyHeader read_header(const std::string& path, const std::string& data) {
  const std::string end = "end_header";
  std::size_t end_position = data.find("\n" + end);
  if (data.compare(0, 3, "ply") != 0 || end_position == std::string::npos) {
    throw FileError(path, "not a PLY file (no 'ply' ... 'end_header' header)");
  }
  PlyHeader header;
  header.body = data.find('\n', end_position + 1);
  header.body = header.body == std::string::npos ? data.size() : header.body + 1;
  TextLines lines(path, std::string_view(data).substr(0, end_position), '\0');
  lines.next();  // "ply"
  while (lines.next()) {
    const std::string_view keyword = lines[0];
    if (keyword == "format") {
      lines.require_tokens(2, "a format");
      header.format = std::string(lines[1]);
      if (header.format != "ascii" && header.format != "binary_little_endian" &&
          header.format != "binary_big_endian") {
        lines.fail("unknown PLY format '" + header.format + "'");
      }
    } else if (keyword == "element") {
      lines.require_tokens(3, "an element name and count");
      const long count = lines.integer(2);
      if (count < 0) lines.fail("negative element count");
      // Rows with properties take a byte or more, and no real file has more rows than bytes:
      // a larger count is broken (and one without properties would be checked for ever).
      if (static_cast<unsigned long>(count) > data.size())
        lines.fail("truncated PLY: element '" + std::string(lines[1]) + "' announces " +
                   std::to_string(count) + " rows, more than the " + std::to_string(data.size()) +
                   " bytes of the file can hold");
      header.elements.push_back({std::string(lines[1]), static_cast<std::uint64_t>(count), {}});
    } else if (keyword == "property") {
      if (header.elements.empty()) lines.fail("a property before any element");
      lines.require_tokens(3, "a property type and name");
      PlyProperty property;
      if (lines[1] == "list") {
        lines.require_tokens(5, "list types and a name");
        property.count_size = type_size(lines, lines[2]);
        property.size = type_size(lines, lines[3]);
      } else {
        property.size = type_size(lines, lines[1]);
      }
      header.elements.back().properties.push_back(property);
    } else if (keyword != "comment" && keyword != "obj_info") {
      lines.fail("unexpected PLY header line '" + std::string(keyword.substr(0, 40)) + "'");
    }
  }
  if (header.format.empty()) throw FileError(path, "the PLY header has no format line");
  return header;
}

std::uint64_t read_unsigned(const char* bytes, std::size_t size, bool big_endian) {
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < size; ++i) {
    const auto byte = static_cast<unsigned char>(bytes[big_endian ? i : size - 1 - i]);
    value = value << 8 | byte;
  }
  return value;
}

// Walks the binary body row by row; list counts decide the length of each row.
void check_binary_body(const std::string& path, const std::string& data, const PlyHeader& header) {
  const bool big_endian = header.format == "binary_big_endian";
  std::size_t position = header.body;
  for (const PlyElement& element : header.elements) {
    for (std::uint64_t row = 0; row < element.count; ++row) {
      for (const PlyProperty& property : element.properties) {
        std::uint64_t items = 1;
        if (property.count_size > 0) {
          if (position + property.count_size > data.size())
            position = data.size() + 1;
          else
            items = read_unsigned(data.data() + position, property.count_size, big_endian);
          position += property.count_size;
        }
        if (position > data.size() || items > (data.size() - position) / property.size) {
          throw FileError(path, "truncated PLY: the file ends in " + element.name + " " +
                                    std::to_string(row) + " of " + std::to_string(element.count));
        }
        position += items * property.size;
      }
    }
  }
}

// Counts the values of the ASCII body; list counts decide the length of each row.
void check_ascii_body(const std::string& path, const std::string& data, const PlyHeader& header) {
  TextLines lines(path, std::string_view(data).substr(header.body), '\0');
  for (const PlyElement& element : header.elements) {
    for (std::uint64_t row = 0; row < element.count; ++row) {
      if (!lines.next()) {
        throw FileError(path, "truncated PLY: the file ends before " + element.name + " " +
                                  std::to_string(row) + " of " + std::to_string(element.count));
      }
      std::size_t token = 0;
      for (const PlyProperty& property : element.properties) {
        if (property.count_size == 0) {
          lines.number(token++);
        } else {
          const long items = lines.integer(token++);
          if (items < 0) lines.fail("negative list length in the PLY body");
          for (long i = 0; i < items; ++i) lines.number(token++);
        }
      }
    }
  }
}

}  // namespace

void check_ply_structure(const std::string& path) {
  const std::string data = read_text_file(path);
  const PlyHeader header = read_header(path, data);
  if (header.format == "ascii") {
    check_ascii_body(path, data, header);
  } else {
    check_binary_body(path, data, header);
  }
}

}  // namespace pf::mesh_formats
