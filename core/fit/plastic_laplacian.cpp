#include "core/fit/plastic_laplacian.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace pf {

namespace {
using Face = std::array<int, 3>;

// Pairs of tets that share a face: sort all (face, tet) records, equal neighbours match.
std::vector<std::pair<int, int>> face_adjacent_tets(const Tetrahedra& tets) {
  std::vector<std::pair<Face, int>> faces;
  faces.reserve(4 * tets.rows());
  for (int t = 0; t < tets.rows(); ++t)
    for (int skip = 0; skip < 4; ++skip) {
      Face face;
      int n = 0;
      for (int a = 0; a < 4; ++a)
        if (a != skip) face[n++] = tets(t, a);
      std::sort(face.begin(), face.end());
      faces.emplace_back(face, t);
    }
  std::sort(faces.begin(), faces.end());
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i + 1 < faces.size(); ++i)
    if (faces[i].first == faces[i + 1].first) {
      pairs.emplace_back(faces[i].second, faces[i + 1].second);
    }
  return pairs;
}
}  // namespace

std::array<double, 6> plastic_laplacian_weights() {
  const double r = std::sqrt(2.0);
  return {1.0, r, r, 1.0, r, 1.0};
}

Eigen::SparseMatrix<double> tet_adjacency_laplacian(const Tetrahedra& tets) {
  const int m = static_cast<int>(tets.rows());
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<double> degree(m, 0.0);
  for (const auto& [a, b] : face_adjacent_tets(tets)) {
    entries.emplace_back(a, b, -1.0);
    entries.emplace_back(b, a, -1.0);
    degree[a] += 1.0;
    degree[b] += 1.0;
  }
  for (int t = 0; t < m; ++t) entries.emplace_back(t, t, degree[t]);
  Eigen::SparseMatrix<double> L(m, m);
  L.setFromTriplets(entries.begin(), entries.end());
  return L;
}

Eigen::SparseMatrix<double> plastic_strain_laplacian(const Eigen::SparseMatrix<double>& scalar) {
  const std::array<double, 6> w = plastic_laplacian_weights();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(6 * scalar.nonZeros());
  for (int col = 0; col < scalar.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(scalar, col); it; ++it)
      for (int k = 0; k < 6; ++k)
        entries.emplace_back(6 * it.row() + k, 6 * col + k, w[k] * it.value());
  Eigen::SparseMatrix<double> L(6 * scalar.rows(), 6 * scalar.cols());
  L.setFromTriplets(entries.begin(), entries.end());
  return L;
}

Eigen::SparseMatrix<double> plastic_strain_laplacian(const Tetrahedra& tets) {
  return plastic_strain_laplacian(tet_adjacency_laplacian(tets));
}

Eigen::MatrixXd plastic_laplacian_nullspace(int tet_count) {
  Eigen::MatrixXd psi = Eigen::MatrixXd::Zero(6 * static_cast<Eigen::Index>(tet_count), 6);
  const double value = 1.0 / std::sqrt(static_cast<double>(tet_count));
  for (int t = 0; t < tet_count; ++t)
    for (int k = 0; k < 6; ++k) psi(6 * t + k, k) = value;
  return psi;
}

int tet_connected_components(const Tetrahedra& tets) {
  std::vector<int> parent(tets.rows());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int t) {
    while (parent[t] != t) t = parent[t] = parent[parent[t]];
    return t;
  };
  int components = static_cast<int>(tets.rows());
  for (const auto& [a, b] : face_adjacent_tets(tets)) {
    const int ra = root(a);
    const int rb = root(b);
    if (ra != rb) {
      parent[ra] = rb;
      --components;
    }
  }
  return components;
}

}  // namespace pf
