#pragma once
// Fixed sparsity patterns of the assembled FEM matrices, computed once per mesh, with the
// position of every element-block entry in the compressed value array, so that re-assembly
// only writes values (and CHOLMOD's symbolic analysis stays valid).
#include "core/types/mesh.h"

#include <Eigen/SparseCore>

#include <vector>

namespace pf {

using SparseMatrixd = Eigen::SparseMatrix<double>;  // column-major (CSC), as CHOLMOD wants

struct TetBlockPattern {
  SparseMatrixd matrix;        // compressed, all values zero
  std::vector<int> positions;  // per tet, entry (row r, column c) of its block at
                               // positions[t * block_size + c * block_rows + r]
  int block_rows = 0;
  int block_size = 0;
};

// 3n x 3n, both triangles stored: every coordinate of a tet's vertices couples with every other
// one. Blocks are 12 x 12 in the tet's vertex-major order (3 a + i).
TetBlockPattern stiffness_pattern(const Tetrahedra& tets, int vertex_count);

// 3n x 6m for d(gradient)/ds: column 6 t + k holds the 12 coordinates of tet t's vertices.
// Blocks are 12 x 6.
TetBlockPattern plastic_derivative_pattern(const Tetrahedra& tets, int vertex_count);

// Adds the tet blocks (block_size values per tet, column-major) into pattern-shaped `matrix`.
void scatter_tet_blocks(const TetBlockPattern& pattern, const std::vector<double>& blocks,
                        SparseMatrixd& matrix);

}  // namespace pf
