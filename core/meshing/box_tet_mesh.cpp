#include "core/meshing/box_tet_mesh.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <map>
#include <stdexcept>
#include <vector>

namespace pf {

Mesh box_tet_mesh(const Eigen::Vector3i& cells, const Eigen::Vector3d& lower,
                  const Eigen::Vector3d& upper) {
  if ((cells.array() < 1).any() || (upper.array() <= lower.array()).any()) {
    throw std::invalid_argument("box tet mesh: need at least one cell per axis and upper > lower");
  }
  const Eigen::Vector3i points = cells.array() + 1;
  const auto index = [&](int i, int j, int k) { return i + points.x() * (j + points.y() * k); };
  Mesh mesh;
  mesh.vertices.resize(points.prod(), 3);
  for (int k = 0; k < points.z(); ++k)
    for (int j = 0; j < points.y(); ++j)
      for (int i = 0; i < points.x(); ++i) {
        const Eigen::Vector3d t(double(i) / cells.x(), double(j) / cells.y(),
                                double(k) / cells.z());
        mesh.vertices.row(index(i, j, k)) = (lower + t.cwiseProduct(upper - lower)).transpose();
      }
  // The 6 monotone lattice paths from corner (0,0,0) to (1,1,1), one per axis permutation.
  constexpr int kPermutations[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                       {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  mesh.tets.resize(6 * cells.prod(), 4);
  int t = 0;
  for (int k = 0; k < cells.z(); ++k)
    for (int j = 0; j < cells.y(); ++j)
      for (int i = 0; i < cells.x(); ++i)
        for (const auto& permutation : kPermutations) {
          int corner[3] = {0, 0, 0};
          std::array<int, 4> tet;
          tet[0] = index(i, j, k);
          for (int step = 0; step < 3; ++step) {
            corner[permutation[step]] = 1;
            tet[step + 1] = index(i + corner[0], j + corner[1], k + corner[2]);
          }
          Eigen::Matrix3d edges;
          for (int e = 0; e < 3; ++e)
            edges.col(e) = (mesh.vertices.row(tet[e + 1]) - mesh.vertices.row(tet[0])).transpose();
          if (edges.determinant() < 0.0) std::swap(tet[2], tet[3]);
          for (int a = 0; a < 4; ++a) mesh.tets(t, a) = tet[a];
          ++t;
        }
  // Boundary faces belong to exactly one tet; orient them away from the tet's fourth vertex.
  std::map<std::array<int, 3>, std::vector<std::array<int, 4>>> faces;
  for (int e = 0; e < mesh.tets.rows(); ++e)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 4> face_and_opposite;
      int n = 0;
      for (int a = 0; a < 4; ++a)
        if (a != skip) face_and_opposite[n++] = mesh.tets(e, a);
      face_and_opposite[3] = mesh.tets(e, skip);
      std::array<int, 3> key = {face_and_opposite[0], face_and_opposite[1], face_and_opposite[2]};
      std::sort(key.begin(), key.end());
      faces[key].push_back(face_and_opposite);
    }
  std::vector<std::array<int, 3>> boundary;
  for (const auto& [key, list] : faces) {
    if (list.size() != 1) continue;
    std::array<int, 4> f = list.front();
    const Eigen::Vector3d a = mesh.vertices.row(f[0]).transpose();
    const Eigen::Vector3d n =
        (mesh.vertices.row(f[1]).transpose() - a).cross(mesh.vertices.row(f[2]).transpose() - a);
    if (n.dot(mesh.vertices.row(f[3]).transpose() - a) > 0.0) std::swap(f[1], f[2]);
    boundary.push_back({f[0], f[1], f[2]});
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(boundary.size()), 3);
  for (std::size_t b = 0; b < boundary.size(); ++b)
    for (int c = 0; c < 3; ++c) mesh.triangles(static_cast<Eigen::Index>(b), c) = boundary[b][c];
  return mesh;
}

}  // namespace pf
