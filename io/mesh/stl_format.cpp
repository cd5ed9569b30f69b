// STL, ASCII or binary. STL repeats each corner per triangle: exactly equal coordinates are
// merged into one vertex, numbered in order of first appearance. Written as binary (floats).
#include "io/atomic_file.h"
#include "io/file_error.h"
#include "io/mesh/mesh_formats.h"
#include "io/mesh/rows_to_matrix.h"
#include "io/mesh/text_lines.h"

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <vector>

namespace pf::mesh_formats {

namespace {

constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kCountBytes = 4;
constexpr std::size_t kTriangleBytes = 50;

using Point = std::array<double, 3>;

// Numbers the distinct corners in order of first appearance.
class CornerMerger {
 public:
  int index_of(const Point& point) {
    const auto [it, inserted] = indices_.emplace(point, static_cast<int>(points_.size()));
    if (inserted) points_.push_back(point);
    return it->second;
  }
  void add_triangle(const std::array<Point, 3>& corners) {
    triangles_.push_back({index_of(corners[0]), index_of(corners[1]), index_of(corners[2])});
  }
  Mesh mesh() const {
    Mesh mesh;
    mesh.vertices = rows_to_matrix<Vertices>(points_);
    mesh.triangles = rows_to_matrix<Triangles>(triangles_);
    return mesh;
  }

 private:
  std::map<Point, int> indices_;
  std::vector<Point> points_;
  std::vector<std::array<int, 3>> triangles_;
};

std::uint32_t read_uint32(const char* bytes) {
  const auto* b = reinterpret_cast<const unsigned char*>(bytes);
  return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
         std::uint32_t(b[3]) << 24;
}

float read_float(const char* bytes) {
  const std::uint32_t bits = read_uint32(bytes);
  float value = 0.0f;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

void write_uint32(std::ostream& out, std::uint32_t value) {
  const char bytes[4] = {char(value & 0xff), char(value >> 8 & 0xff), char(value >> 16 & 0xff),
                         char(value >> 24 & 0xff)};
  out.write(bytes, 4);
}

void write_float(std::ostream& out, float value) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof(bits));
  write_uint32(out, bits);
}

bool finite(const std::array<Point, 3>& corners) {
  for (const Point& corner : corners)
    for (const double c : corner)
      if (!std::isfinite(c)) return false;
  return true;
}

Mesh read_binary_stl(const std::string& path, const std::string& data) {
  const std::size_t count = read_uint32(data.data() + kHeaderBytes);
  CornerMerger merger;
  for (std::size_t t = 0; t < count; ++t) {
    // Each record: normal (ignored: recomputed from the corners), 3 corners, attribute bytes.
    const char* record = data.data() + kHeaderBytes + kCountBytes + t * kTriangleBytes;
    std::array<Point, 3> corners;
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < 3; ++k) corners[c][k] = read_float(record + 12 + 12 * c + 4 * k);
    }
    // Checked before merging: NaN compares equal to every number and would merge silently.
    if (!finite(corners))
      throw FileError(path, "triangle " + std::to_string(t + 1) +
                                ": a corner coordinate is not a finite number");
    merger.add_triangle(corners);
  }
  return merger.mesh();
}

Mesh read_ascii_stl(const std::string& path, const std::string& text) {
  TextLines lines(path, text, '\0');
  CornerMerger merger;
  std::vector<Point> loop;
  while (lines.next()) {
    const std::string_view keyword = lines[0];
    if (keyword == "vertex") {
      loop.push_back({lines.number(1), lines.number(2), lines.number(3)});
    } else if (keyword == "endloop") {
      if (loop.size() != 3) {
        lines.fail("a facet has " + std::to_string(loop.size()) +
                   " vertices; STL facets are "
                   "triangles");
      }
      if (!finite({loop[0], loop[1], loop[2]}))
        lines.fail("a corner coordinate of the facet is not a finite number");
      merger.add_triangle({loop[0], loop[1], loop[2]});
      loop.clear();
    } else if (keyword != "solid" && keyword != "endsolid" && keyword != "facet" &&
               keyword != "outer" && keyword != "endfacet") {
      lines.fail("not an STL keyword: '" + std::string(keyword.substr(0, 40)) + "'");
    }
  }
  if (!loop.empty()) lines.fail("the file ends inside a facet");
  return merger.mesh();
}

bool starts_with_solid(const std::string& data) {
  const std::size_t start = data.find_first_not_of(" \t\r\n");
  return start != std::string::npos && data.compare(start, 5, "solid") == 0;
}

}  // namespace

Mesh read_stl(const std::string& path) {
  const std::string data = read_text_file(path);
  // Binary files may also start with "solid": the size announced by the header decides.
  const bool has_count = data.size() >= kHeaderBytes + kCountBytes;
  const std::size_t announced = has_count ? read_uint32(data.data() + kHeaderBytes) : 0;
  const std::size_t binary_size = kHeaderBytes + kCountBytes + announced * kTriangleBytes;
  if (has_count && data.size() == binary_size) return read_binary_stl(path, data);
  if (starts_with_solid(data)) return read_ascii_stl(path, data);
  if (!has_count) {
    throw FileError(path, "too short for a binary STL (" + std::to_string(data.size()) +
                              " bytes) and not an ASCII STL (no 'solid')");
  }
  if (data.size() < binary_size) {
    throw FileError(path, "truncated binary STL: the header announces " +
                              std::to_string(announced) + " triangles (" +
                              std::to_string(binary_size) + " bytes) but the file has " +
                              std::to_string(data.size()) + " bytes");
  }
  throw FileError(path, "not an STL file: no ASCII 'solid', and " + std::to_string(data.size()) +
                            " bytes do not match the " + std::to_string(announced) +
                            " triangles a binary header announces");
}

void write_stl(const std::string& path, const Mesh& mesh) {
  const Triangles& triangles = surface_to_write(path, mesh);
  write_file_atomically(path, [&](std::ostream& out) {
    // A binary header must not start with "solid", or readers may take it for ASCII.
    std::string header = std::string("PlasticFit binary STL ") + kSpaceTag;
    header.resize(kHeaderBytes, ' ');
    out.write(header.data(), static_cast<std::streamsize>(header.size()));
    write_uint32(out, static_cast<std::uint32_t>(triangles.rows()));
    for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
      const Eigen::Vector3d a = mesh.vertices.row(triangles(t, 0));
      const Eigen::Vector3d b = mesh.vertices.row(triangles(t, 1));
      const Eigen::Vector3d c = mesh.vertices.row(triangles(t, 2));
      const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
      for (const Eigen::Vector3d& vector : {normal, a, b, c}) {
        for (int k = 0; k < 3; ++k) write_float(out, static_cast<float>(vector[k]));
      }
      out.write("\0\0", 2);
    }
  });
}

}  // namespace pf::mesh_formats
