#include "core/fem/tet_block_pattern.h"

#include <algorithm>

namespace pf {

TetBlockPattern stiffness_pattern(const Tetrahedra& tets, int vertex_count) {
  std::vector<std::vector<int>> neighbours(vertex_count);
  for (int t = 0; t < tets.rows(); ++t)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) neighbours[tets(t, a)].push_back(tets(t, b));
  for (auto& list : neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  const int dofs = 3 * vertex_count;
  std::vector<int> outer(dofs + 1, 0);
  for (int v = 0; v < vertex_count; ++v)
    for (int i = 0; i < 3; ++i)
      outer[3 * v + i + 1] = outer[3 * v + i] + 3 * static_cast<int>(neighbours[v].size());
  std::vector<int> inner(outer.back());
  for (int v = 0; v < vertex_count; ++v)
    for (int i = 0; i < 3; ++i) {
      int p = outer[3 * v + i];
      for (const int u : neighbours[v])
        for (int j = 0; j < 3; ++j) inner[p++] = 3 * u + j;
    }
  TetBlockPattern pattern;
  pattern.block_rows = 12;
  pattern.block_size = 144;
  const std::vector<double> zeros(inner.size(), 0.0);
  pattern.matrix = Eigen::Map<const SparseMatrixd>(dofs, dofs, outer.back(), outer.data(),
                                                   inner.data(), zeros.data());
  pattern.positions.resize(144 * static_cast<std::size_t>(tets.rows()));
  for (int t = 0; t < tets.rows(); ++t)
    for (int a = 0; a < 4; ++a) {
      const auto& list = neighbours[tets(t, a)];
      for (int b = 0; b < 4; ++b) {
        const int rank =
            static_cast<int>(std::lower_bound(list.begin(), list.end(), tets(t, b)) - list.begin());
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) {
            const int column = 3 * a + i;
            const int row = 3 * b + j;
            pattern.positions[144 * t + 12 * column + row] =
                outer[3 * tets(t, a) + i] + 3 * rank + j;
          }
      }
    }
  return pattern;
}

TetBlockPattern plastic_derivative_pattern(const Tetrahedra& tets, int vertex_count) {
  const int columns = 6 * static_cast<int>(tets.rows());
  std::vector<int> outer(columns + 1);
  for (int c = 0; c <= columns; ++c) outer[c] = 12 * c;
  std::vector<int> inner(outer.back());
  TetBlockPattern pattern;
  pattern.block_rows = 12;
  pattern.block_size = 72;
  pattern.positions.resize(72 * static_cast<std::size_t>(tets.rows()));
  for (int t = 0; t < tets.rows(); ++t) {
    int order[4] = {0, 1, 2, 3};
    std::sort(order, order + 4, [&](int a, int b) { return tets(t, a) < tets(t, b); });
    for (int k = 0; k < 6; ++k) {
      const int column = 6 * t + k;
      for (int rank = 0; rank < 4; ++rank)
        for (int i = 0; i < 3; ++i) {
          const int position = outer[column] + 3 * rank + i;
          inner[position] = 3 * tets(t, order[rank]) + i;
          pattern.positions[72 * t + 12 * k + 3 * order[rank] + i] = position;
        }
    }
  }
  const std::vector<double> zeros(inner.size(), 0.0);
  pattern.matrix = Eigen::Map<const SparseMatrixd>(3 * vertex_count, columns, outer.back(),
                                                   outer.data(), inner.data(), zeros.data());
  return pattern;
}

void scatter_tet_blocks(const TetBlockPattern& pattern, const std::vector<double>& blocks,
                        SparseMatrixd& matrix) {
  double* values = matrix.valuePtr();
  std::fill(values, values + matrix.nonZeros(), 0.0);
  for (std::size_t e = 0; e < pattern.positions.size(); ++e) {
    values[pattern.positions[e]] += blocks[e];
  }
}

}  // namespace pf
