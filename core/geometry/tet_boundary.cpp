#include "core/geometry/tet_boundary.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace pf {

namespace {

struct FaceRecord {
  std::array<int, 3> key;  // sorted vertex indices
  TetFace face;
  bool operator<(const FaceRecord& other) const { return key < other.key; }
};

std::array<int, 3> sorted_key(int a, int b, int c) {
  std::array<int, 3> key{a, b, c};
  std::sort(key.begin(), key.end());
  return key;
}

// The faces that occur once among all tet faces, sorted by their vertices. Sorting a flat list
// is several times faster than a map on meshes of 10^5 tets.
std::vector<FaceRecord> sorted_boundary(const Tetrahedra& tets) {
  std::vector<FaceRecord> all;
  all.reserve(4 * tets.rows());
  for (int t = 0; t < static_cast<int>(tets.rows()); ++t) {
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3i v = tet_face_vertices(tets, {t, k});
      all.push_back({sorted_key(v[0], v[1], v[2]), {t, k}});
    }
  }
  std::sort(all.begin(), all.end());
  std::vector<FaceRecord> boundary;
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i + 1;
    while (j < all.size() && all[j].key == all[i].key) ++j;
    if (j == i + 1) boundary.push_back(all[i]);
    i = j;
  }
  return boundary;
}

}  // namespace

Eigen::Vector3i tet_face_vertices(const Tetrahedra& tets, const TetFace& face) {
  const int* corners = kTetFaceCorners[face.face];
  return {tets(face.tet, corners[0]), tets(face.tet, corners[1]), tets(face.tet, corners[2])};
}

std::vector<TetFace> tet_boundary_faces(const Tetrahedra& tets) {
  std::vector<FaceRecord> boundary = sorted_boundary(tets);
  std::sort(boundary.begin(), boundary.end(), [](const FaceRecord& a, const FaceRecord& b) {
    return std::tie(a.face.tet, a.face.face) < std::tie(b.face.tet, b.face.face);
  });
  std::vector<TetFace> faces;
  faces.reserve(boundary.size());
  for (const FaceRecord& record : boundary) faces.push_back(record.face);
  return faces;
}

std::vector<TetFace> boundary_face_tets(const Mesh& mesh) {
  const std::vector<FaceRecord> boundary = sorted_boundary(mesh.tets);
  std::vector<TetFace> faces;
  faces.reserve(mesh.triangles.rows());
  for (int i = 0; i < static_cast<int>(mesh.triangles.rows()); ++i) {
    const FaceRecord wanted{
        sorted_key(mesh.triangles(i, 0), mesh.triangles(i, 1), mesh.triangles(i, 2)), {}};
    const auto found = std::lower_bound(boundary.begin(), boundary.end(), wanted);
    if (found == boundary.end() || found->key != wanted.key) {
      throw std::invalid_argument("surface triangle " + std::to_string(i) +
                                  " is not a boundary face of the tetrahedral mesh");
    }
    faces.push_back(found->face);
  }
  return faces;
}

Triangles boundary_triangles(const Tetrahedra& tets) {
  const std::vector<TetFace> faces = tet_boundary_faces(tets);
  Triangles triangles(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    triangles.row(static_cast<Eigen::Index>(f)) = tet_face_vertices(tets, faces[f]).transpose();
  }
  return triangles;
}

}  // namespace pf
