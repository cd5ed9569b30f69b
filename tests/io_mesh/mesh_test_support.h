#pragma once
// Small meshes with known geometry and helpers shared by the mesh I/O tests.
#include "core/mesh.h"
#include "io/file_error.h"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

namespace pf::test {

// A fresh file name under PLASTICFIT_TEST_OUTPUT/io_mesh (any old file of that name removed).
inline std::string output_path(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::path(PLASTICFIT_TEST_OUTPUT) / "io_mesh";
  std::filesystem::create_directories(folder);
  const std::filesystem::path path = folder / name;
  std::filesystem::remove(path);
  return path.string();
}

inline void write_bytes(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
}

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Octahedron around (10.1, -20.3, 30.7) with radius 1/3: coordinates that are not exact floats.
inline Mesh octahedron() {
  Mesh mesh;
  const double r = 1.0 / 3.0;
  mesh.vertices.resize(6, 3);
  mesh.vertices << r, 0, 0, -r, 0, 0, 0, r, 0, 0, -r, 0, 0, 0, r, 0, 0, -r;
  mesh.vertices.rowwise() += Eigen::RowVector3d(10.1, -20.3, 30.7);
  mesh.triangles.resize(8, 3);
  mesh.triangles << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
  return mesh;
}

// Faces of the tets that belong to one tet only, in order of appearance.
inline Triangles boundary_of(const Tetrahedra& tets) {
  const int faces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  std::map<std::array<int, 3>, int> count;
  std::vector<std::array<int, 3>> ordered;
  for (Eigen::Index t = 0; t < tets.rows(); ++t) {
    for (const auto& face : faces) {
      std::array<int, 3> corners = {tets(t, face[0]), tets(t, face[1]), tets(t, face[2])};
      ordered.push_back(corners);
      std::sort(corners.begin(), corners.end());
      ++count[corners];
    }
  }
  std::vector<std::array<int, 3>> boundary;
  for (const auto& face : ordered) {
    std::array<int, 3> key = face;
    std::sort(key.begin(), key.end());
    if (count[key] == 1) boundary.push_back(face);
  }
  Triangles triangles(static_cast<Eigen::Index>(boundary.size()), 3);
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    for (int c = 0; c < 3; ++c) triangles(static_cast<Eigen::Index>(i), c) = boundary[i][c];
  }
  return triangles;
}

// A cube of edge 1.7 mm at (-3.3, 0.1, 7.9) cut into 5 tets, with its 12 boundary triangles.
// Vertex i is corner (i & 1, i >> 1 & 1, i >> 2 & 1).
inline Mesh cube_of_five_tets() {
  Mesh mesh;
  mesh.vertices.resize(8, 3);
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.row(i) = Eigen::RowVector3d(-3.3, 0.1, 7.9) +
                           1.7 * Eigen::RowVector3d(i & 1, i >> 1 & 1, i >> 2 & 1);
  }
  mesh.tets.resize(5, 4);
  mesh.tets << 1, 2, 4, 7, 0, 1, 2, 4, 3, 2, 1, 7, 5, 1, 4, 7, 6, 4, 2, 7;
  mesh.triangles = boundary_of(mesh.tets);
  return mesh;
}

// Runs `action`, expecting a FileError whose message names `path` and contains `fragment`.
template <typename Action>
void expect_file_error(Action action, const std::string& path, const std::string& fragment) {
  try {
    action();
    ADD_FAILURE() << "no FileError for " << path;
  } catch (const FileError& error) {
    EXPECT_EQ(error.path(), path) << error.what();
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
    EXPECT_NE(error.problem().find(fragment), std::string::npos)
        << "expected '" << fragment << "' in: " << error.what();
  }
}

}  // namespace pf::test
