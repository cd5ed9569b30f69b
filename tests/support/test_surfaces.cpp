#include "tests/support/test_surfaces.h"

#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace pf::test {

namespace {

constexpr double kPi = 3.14159265358979323846;

Mesh from_lists(const std::vector<Eigen::Vector3d>& points,
                const std::vector<Eigen::Vector3i>& faces) {
  Mesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) mesh.vertices.row(i) = points[i].transpose();
  mesh.triangles.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i) mesh.triangles.row(i) = faces[i].transpose();
  return mesh;
}

}  // namespace

Mesh icosphere(int subdivisions, double radius) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                         {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                         {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> faces = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (auto& p : points) p.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoints.find(key);
      if (found != midpoints.end()) return found->second;
      points.push_back((points[a] + points[b]).normalized());
      return midpoints[key] = static_cast<int>(points.size()) - 1;
    };
    std::vector<Eigen::Vector3i> finer;
    for (const auto& f : faces) {
      const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({f[1], bc, ab});
      finer.push_back({f[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    faces = std::move(finer);
  }
  for (auto& p : points) p *= radius;
  return from_lists(points, faces);
}

Mesh box_surface(const Eigen::Vector3d& size, const Eigen::Vector3i& cells) {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3i> faces;
  std::map<std::array<int, 3>, int> index;  // lattice coordinates -> vertex
  auto vertex = [&](const std::array<int, 3>& ijk) {
    const auto found = index.find(ijk);
    if (found != index.end()) return found->second;
    points.emplace_back(size[0] * ijk[0] / cells[0], size[1] * ijk[1] / cells[1],
                        size[2] * ijk[2] / cells[2]);
    return index[ijk] = static_cast<int>(points.size()) - 1;
  };
  // For each axis and side, the face spans the two other axes (u, v) with u x v outward.
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      int u = (axis + 1) % 3, v = (axis + 2) % 3;
      if (side == 0) std::swap(u, v);
      for (int i = 0; i < cells[u]; ++i) {
        for (int j = 0; j < cells[v]; ++j) {
          auto at = [&](int di, int dj) {
            std::array<int, 3> ijk{};
            ijk[axis] = side * cells[axis];
            ijk[u] = i + di;
            ijk[v] = j + dj;
            return vertex(ijk);
          };
          faces.push_back({at(0, 0), at(1, 0), at(1, 1)});
          faces.push_back({at(0, 0), at(1, 1), at(0, 1)});
        }
      }
    }
  }
  return from_lists(points, faces);
}

Mesh box_surface(const Eigen::Vector3d& size, int n) {
  return box_surface(size, Eigen::Vector3i(n, n, n));
}

Mesh torus(double major_radius, double minor_radius, int ring, int tube) {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3i> faces;
  for (int i = 0; i < ring; ++i) {
    const double phi = 2.0 * kPi * i / ring;
    for (int j = 0; j < tube; ++j) {
      const double theta = 2.0 * kPi * j / tube;
      const double r = major_radius + minor_radius * std::cos(theta);
      points.emplace_back(r * std::cos(phi), r * std::sin(phi), minor_radius * std::sin(theta));
    }
  }
  auto at = [&](int i, int j) { return (i % ring) * tube + (j % tube); };
  for (int i = 0; i < ring; ++i) {
    for (int j = 0; j < tube; ++j) {
      faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      faces.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return from_lists(points, faces);
}

}  // namespace pf::test
