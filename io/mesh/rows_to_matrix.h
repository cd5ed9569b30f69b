#pragma once
// Rows gathered while parsing (std::vector of std::array) as a fixed-width Eigen matrix.
#include <Eigen/Core>

#include <cstddef>

namespace pf::mesh_formats {

template <typename Matrix, typename Rows>
Matrix rows_to_matrix(const Rows& rows) {
  Matrix matrix(static_cast<Eigen::Index>(rows.size()), Matrix::ColsAtCompileTime);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (int c = 0; c < Matrix::ColsAtCompileTime; ++c) {
      matrix(static_cast<Eigen::Index>(r), c) = rows[r][static_cast<std::size_t>(c)];
    }
  }
  return matrix;
}

}  // namespace pf::mesh_formats
