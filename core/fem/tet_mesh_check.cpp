#include "core/fem/tet_mesh_check.h"

#include "core/fem/tet_element.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pf {

namespace {
TetPositions tet_positions(const Vertices& vertices, const Tetrahedra& tets, int t) {
  TetPositions x;
  for (int a = 0; a < 4; ++a) x.col(a) = vertices.row(tets(t, a)).transpose();
  return x;
}

double longest_edge(const TetPositions& x) {
  double longest = 0.0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) longest = std::max(longest, (x.col(a) - x.col(b)).norm());
  return longest;
}
}  // namespace

std::vector<int> degenerate_or_inverted_tets(const Vertices& vertices, const Tetrahedra& tets,
                                             double relative_tolerance) {
  std::vector<int> bad;
  for (int t = 0; t < tets.rows(); ++t) {
    const TetPositions x = tet_positions(vertices, tets, t);
    const double edge = longest_edge(x);
    const double volume = tet_signed_volume(x);
    if (!(volume > relative_tolerance * edge * edge * edge)) bad.push_back(t);
  }
  return bad;
}

void require_valid_tets(const Vertices& vertices, const Tetrahedra& tets, const std::string& what) {
  if (tets.rows() == 0) throw std::invalid_argument(what + ": the mesh has no tetrahedra");
  Mesh mesh;
  mesh.vertices = vertices;
  mesh.tets = tets;
  validate_mesh(mesh, what);
  const std::vector<int> bad = degenerate_or_inverted_tets(vertices, tets);
  if (bad.empty()) return;
  constexpr std::size_t kListed = 20;
  std::string list;
  for (std::size_t i = 0; i < std::min(bad.size(), kListed); ++i) {
    list += (i ? ", " : "") + std::to_string(bad[i]);
  }
  if (bad.size() > kListed) list += ", ...";
  throw std::invalid_argument(what + ": " + std::to_string(bad.size()) + " of " +
                              std::to_string(tets.rows()) +
                              " tetrahedra have zero or negative volume (inverted or degenerate): "
                              "tets " +
                              list);
}

}  // namespace pf
