#include "core/geometry/mesh_topology.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <map>
#include <numeric>
#include <sstream>
#include <utility>
#include <vector>

namespace pf {

namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

}  // namespace

SurfaceTopology analyze_surface(const Vertices& vertices, const Triangles& triangles) {
  SurfaceTopology topo;
  const int n_vertices = static_cast<int>(vertices.rows());
  const int n_triangles = static_cast<int>(triangles.rows());

  // Undirected edge -> (count, count of the direction low->high).
  std::map<std::pair<int, int>, std::pair<int, int>> edges;
  std::map<std::pair<int, int>, std::vector<int>> edge_triangles;
  std::vector<std::vector<int>> vertex_triangles(n_vertices);
  UnionFind shells(n_triangles);

  for (int t = 0; t < n_triangles; ++t) {
    const int a = triangles(t, 0), b = triangles(t, 1), c = triangles(t, 2);
    const Eigen::Vector3d pa = vertices.row(a), pb = vertices.row(b), pc = vertices.row(c);
    if (a == b || b == c || a == c || (pb - pa).cross(pc - pa).norm() == 0.0) {
      ++topo.degenerate_triangles;
    }
    for (int k = 0; k < 3; ++k) {
      const int u = triangles(t, k), v = triangles(t, (k + 1) % 3);
      vertex_triangles[u].push_back(t);
      const auto key = std::minmax(u, v);
      auto& e = edges[key];
      ++e.first;
      if (u < v) ++e.second;
      auto& incident = edge_triangles[key];
      if (!incident.empty()) shells.unite(t, incident.front());
      incident.push_back(t);
    }
  }

  for (const auto& [key, e] : edges) {
    if (e.first == 1) ++topo.boundary_edges;
    if (e.first > 2) ++topo.non_manifold_edges;
    if (e.first == 2 && e.second != 1) ++topo.inconsistent_edges;
  }

  // A manifold vertex's triangles form one fan: connected through edges at that vertex.
  for (int v = 0; v < n_vertices; ++v) {
    const auto& fan = vertex_triangles[v];
    if (fan.empty()) {
      ++topo.unused_vertices;
      continue;
    }
    std::map<int, int> local;
    for (int t : fan) local.emplace(t, static_cast<int>(local.size()));
    UnionFind pieces(static_cast<int>(local.size()));
    for (int t : fan) {
      for (int k = 0; k < 3; ++k) {
        const int other = triangles(t, k);
        if (other == v) continue;
        for (int s : edge_triangles[std::minmax(v, other)]) {
          if (local.count(s)) pieces.unite(local[t], local[s]);
        }
      }
    }
    int roots = 0;
    for (int i = 0; i < static_cast<int>(local.size()); ++i) roots += pieces.find(i) == i;
    if (roots > 1) ++topo.non_manifold_vertices;
  }

  for (int t = 0; t < n_triangles; ++t) topo.components += shells.find(t) == t;
  const long used_vertices = n_vertices - topo.unused_vertices;
  topo.euler_characteristic =
      static_cast<int>(used_vertices - static_cast<long>(edges.size()) + n_triangles);
  return topo;
}

std::string SurfaceTopology::describe() const {
  std::ostringstream out;
  if (closed_manifold()) {
    out << "closed manifold surface, " << components << (components == 1 ? " shell" : " shells");
    if (components == 1) out << " of genus " << (2 - euler_characteristic) / 2;
    return out.str();
  }
  const char* sep = "";
  auto item = [&](long count, const char* what) {
    if (count == 0) return;
    out << sep << count << ' ' << what;
    sep = ", ";
  };
  item(boundary_edges, "boundary edges (holes)");
  item(non_manifold_edges, "non-manifold edges");
  item(inconsistent_edges, "edges with inconsistent triangle orientation");
  item(non_manifold_vertices, "non-manifold vertices");
  item(degenerate_triangles, "degenerate triangles");
  return out.str();
}

double enclosed_volume(const Vertices& vertices, const Triangles& triangles) {
  double six_volume = 0.0;
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    const Eigen::Vector3d a = vertices.row(triangles(t, 0));
    const Eigen::Vector3d b = vertices.row(triangles(t, 1));
    const Eigen::Vector3d c = vertices.row(triangles(t, 2));
    six_volume += a.dot(b.cross(c));
  }
  return six_volume / 6.0;
}

}  // namespace pf
