#include "core/geometry/surface_check.h"

#include "core/geometry/mesh_topology.h"
#include "core/geometry/self_intersections.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pf {

namespace {

constexpr std::size_t kListedOffenders = 5;

// "3 (first: 4, 17, 20)".
std::string count_and_first(const std::set<int>& indices) {
  std::ostringstream out;
  out << indices.size() << " (first: ";
  std::size_t listed = 0;
  for (int i : indices) {
    if (listed == kListedOffenders) break;
    out << (listed++ ? ", " : "") << i;
  }
  out << (indices.size() > kListedOffenders ? ", ...)" : ")");
  return out.str();
}

// The triangles (or vertices) behind each problem analyze_surface counts.
struct Offenders {
  std::set<int> open_triangles;          // on an edge with one triangle
  std::set<int> non_manifold_triangles;  // on an edge with three or more
  std::set<int> misoriented_triangles;   // on an edge traversed twice in one direction
  std::set<int> degenerate_triangles;
  std::set<int> non_manifold_vertices;
  std::set<int> unused_vertices;
};

Offenders find_offenders(const Vertices& vertices, const Triangles& triangles) {
  Offenders found;
  const int n_vertices = static_cast<int>(vertices.rows());
  const int n_triangles = static_cast<int>(triangles.rows());
  // Directed edges per undirected edge: (triangle, 1 if traversed low -> high).
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> edges;
  std::vector<int> valence(n_vertices, 0);
  for (int t = 0; t < n_triangles; ++t) {
    const Eigen::Vector3d a = vertices.row(triangles(t, 0)), b = vertices.row(triangles(t, 1)),
                          c = vertices.row(triangles(t, 2));
    if (triangles(t, 0) == triangles(t, 1) || triangles(t, 1) == triangles(t, 2) ||
        triangles(t, 0) == triangles(t, 2) || (b - a).cross(c - a).norm() == 0.0) {
      found.degenerate_triangles.insert(t);
    }
    for (int k = 0; k < 3; ++k) {
      const int u = triangles(t, k), v = triangles(t, (k + 1) % 3);
      ++valence[u];
      edges[std::minmax(u, v)].emplace_back(t, u < v ? 1 : 0);
    }
  }
  for (int v = 0; v < n_vertices; ++v) {
    if (valence[v] == 0) found.unused_vertices.insert(v);
  }
  for (const auto& edge_uses : edges) {
    // Not a structured binding: C++17 lambdas cannot capture those (clang refuses).
    const auto& uses = edge_uses.second;
    auto mark_all = [&](std::set<int>& into) {
      for (const auto& use : uses) into.insert(use.first);
    };
    if (uses.size() == 1) mark_all(found.open_triangles);
    if (uses.size() > 2) mark_all(found.non_manifold_triangles);
    if (uses.size() == 2 && uses[0].second == uses[1].second) mark_all(found.misoriented_triangles);
  }
  if (!found.open_triangles.empty() || !found.non_manifold_triangles.empty()) return found;

  // On a closed edge-manifold surface the link of a vertex (the edges opposite it) is a union of
  // cycles; the vertex is manifold when it is a single cycle.
  std::vector<std::vector<std::pair<int, int>>> links(n_vertices);
  for (int t = 0; t < n_triangles; ++t) {
    for (int k = 0; k < 3; ++k) {
      links[triangles(t, k)].emplace_back(triangles(t, (k + 1) % 3), triangles(t, (k + 2) % 3));
    }
  }
  for (int v = 0; v < n_vertices; ++v) {
    const auto& link = links[v];
    if (link.empty()) continue;
    std::multimap<int, int> next;
    std::set<int> link_vertices;
    for (const auto& [a, b] : link) {
      next.emplace(a, b);
      next.emplace(b, a);
      link_vertices.insert({a, b});
    }
    std::set<int> reached{link.front().first};
    std::vector<int> stack{link.front().first};
    while (!stack.empty()) {
      const int a = stack.back();
      stack.pop_back();
      const auto [lo, hi] = next.equal_range(a);
      for (auto it = lo; it != hi; ++it) {
        if (reached.insert(it->second).second) stack.push_back(it->second);
      }
    }
    if (reached.size() < link_vertices.size()) {
      found.non_manifold_vertices.insert(v);
    }
  }
  return found;
}

void throw_problems(const SurfaceTopology& topology, const Offenders& offenders) {
  std::ostringstream out;
  out << "the surface cannot be tetrahedralized: " << topology.describe() << ".";
  auto detail = [&](const std::set<int>& indices, const char* what) {
    if (!indices.empty()) out << " " << what << ": " << count_and_first(indices) << ".";
  };
  detail(offenders.open_triangles, "Triangles on a hole");
  detail(offenders.non_manifold_triangles, "Triangles on a non-manifold edge");
  detail(offenders.misoriented_triangles, "Triangles oriented against a neighbour");
  detail(offenders.degenerate_triangles, "Degenerate triangles");
  detail(offenders.non_manifold_vertices, "Non-manifold vertices");
  throw std::invalid_argument(out.str());
}

}  // namespace

void check_surface_for_meshing(const Vertices& vertices, const Triangles& triangles) {
  if (triangles.rows() == 0) {
    throw std::invalid_argument("the surface cannot be tetrahedralized: it has no triangles");
  }
  Mesh surface;
  surface.vertices = vertices;
  surface.triangles = triangles;
  validate_mesh(surface, "surface to tetrahedralize");

  const SurfaceTopology topology = analyze_surface(vertices, triangles);
  if (!topology.closed_manifold()) throw_problems(topology, find_offenders(vertices, triangles));
  if (topology.unused_vertices > 0) {
    // TetGen would keep them as interior points or drop them, breaking the vertex order.
    throw std::invalid_argument(
        "the surface cannot be tetrahedralized: vertices used by no triangle: " +
        count_and_first(find_offenders(vertices, triangles).unused_vertices) +
        "; remove them first");
  }

  const auto pairs = self_intersecting_triangle_pairs(vertices, triangles);
  if (!pairs.empty()) {
    std::set<int> involved;
    for (const auto& [a, b] : pairs) involved.insert({a, b});
    std::ostringstream out;
    out << "the surface cannot be tetrahedralized: it intersects itself: " << pairs.size()
        << " intersecting triangle pairs (first:";
    for (std::size_t i = 0; i < std::min(pairs.size(), kListedOffenders); ++i) {
      out << (i ? ", " : " ") << pairs[i].first << " x " << pairs[i].second;
    }
    out << (pairs.size() > kListedOffenders ? ", ...)" : ")") << " involving " << involved.size()
        << " triangles";
    throw std::invalid_argument(out.str());
  }

  const double volume = enclosed_volume(vertices, triangles);
  if (!(volume > 0.0)) {
    std::ostringstream out;
    out << "the surface cannot be tetrahedralized: its triangles face inwards (enclosed volume "
        << volume << "); flip their orientation";
    throw std::invalid_argument(out.str());
  }
}

Triangles flipped_orientation(const Triangles& triangles) {
  Triangles flipped = triangles;
  flipped.col(1) = triangles.col(2);
  flipped.col(2) = triangles.col(1);
  return flipped;
}

}  // namespace pf
