#include "core/contact/contact_region.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pf {

TetNeighbourhoods::TetNeighbourhoods(const Tetrahedra& tets, int vertex_count)
    : tets_(tets), offsets_(vertex_count + 1, 0) {
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
    for (int a = 0; a < 4; ++a) ++offsets_[tets(t, a) + 1];
  for (int v = 0; v < vertex_count; ++v) offsets_[v + 1] += offsets_[v];
  tet_ids_.resize(offsets_.back());
  std::vector<int> next(offsets_.begin(), offsets_.end() - 1);
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
    for (int a = 0; a < 4; ++a) tet_ids_[next[tets(t, a)]++] = static_cast<int>(t);
}

std::vector<int> TetNeighbourhoods::grown_region(const std::vector<int>& seed_vertices,
                                                 int rings) const {
  if (rings < 0) throw std::invalid_argument("contact region: rings must be >= 0");
  std::vector<char> in_region(tets_.rows(), 0), reached(vertex_count(), 0);
  std::vector<int> region, frontier;
  for (const int v : seed_vertices) {
    if (v < 0 || v >= vertex_count()) {
      throw std::invalid_argument("contact region: vertex " + std::to_string(v) +
                                  " is not in the mesh");
    }
    if (!reached[v]) reached[v] = 1, frontier.push_back(v);
  }
  for (int ring = 0; ring <= rings && !frontier.empty(); ++ring) {
    std::vector<int> added;
    for (const int v : frontier)
      for (const int* t = tets_begin(v); t != tets_end(v); ++t)
        if (!in_region[*t]) in_region[*t] = 1, added.push_back(*t), region.push_back(*t);
    frontier.clear();
    for (const int t : added)
      for (int a = 0; a < 4; ++a)
        if (!reached[tets_(t, a)]) reached[tets_(t, a)] = 1, frontier.push_back(tets_(t, a));
  }
  std::sort(region.begin(), region.end());
  return region;
}

std::vector<int> TetNeighbourhoods::free_vertices(const std::vector<int>& region_tets) const {
  std::vector<char> in_region(tets_.rows(), 0);
  for (const int t : region_tets) in_region[t] = 1;
  std::vector<int> corners;
  for (const int t : region_tets)
    for (int a = 0; a < 4; ++a) corners.push_back(tets_(t, a));
  std::sort(corners.begin(), corners.end());
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  std::vector<int> free;
  for (const int v : corners)
    if (std::all_of(tets_begin(v), tets_end(v), [&](int t) { return in_region[t] != 0; }))
      free.push_back(v);
  return free;
}

std::vector<int> triangle_vertices(const Triangles& triangles, const std::vector<int>& rows) {
  std::vector<int> vertices;
  vertices.reserve(3 * rows.size());
  for (const int r : rows)
    for (int k = 0; k < 3; ++k) vertices.push_back(triangles(r, k));
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  return vertices;
}

}  // namespace pf
