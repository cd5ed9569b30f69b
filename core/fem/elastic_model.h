#pragma once
// The whole-mesh elastic energy of a plastically deformed tet mesh, E(s, x) = sum_t E_t, with
// its gradient dE/dx (the paper's f_e), Hessian K = d^2E/dx^2 and mixed derivative
// d(dE/dx)/ds (the paper's df/ds), assembled in parallel into fixed sparsity patterns.
// x is vertex-major (x[3 v + i], i.e. the row-major data of pf::Vertices); s is tet-major
// (s[6 t + k], see plastic_strain.h).
#include "core/fem/stable_neo_hookean.h"
#include "core/fem/tet_block_pattern.h"
#include "core/fem/tet_element.h"
#include "core/types/mesh.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pf {

class ElasticModel {
 public:
  // Throws std::invalid_argument (naming `what` and the tets) for degenerate or inverted tets.
  ElasticModel(const Vertices& rest_vertices, const Tetrahedra& tets,
               const StableNeoHookean& material, const std::string& what = "template tet mesh");

  int vertex_count() const { return static_cast<int>(rest_vertices_.rows()); }
  int tet_count() const { return static_cast<int>(tets_.rows()); }
  const Vertices& rest_vertices() const { return rest_vertices_; }
  const Tetrahedra& tets() const { return tets_; }
  const StableNeoHookean& material() const { return material_; }
  // The template positions as a 3n vector.
  Eigen::VectorXd rest_positions() const;
  // Bounding-box diagonal of the template (mm): the length scale of tolerances.
  double size() const { return size_; }

  double energy(const Eigen::VectorXd& x, const Eigen::VectorXd& s) const;
  Eigen::VectorXd gradient(const Eigen::VectorXd& x, const Eigen::VectorXd& s) const;

  // Writes K's values into `K`, which must have hessian_pattern()'s structure.
  void assemble_hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& s, HessianKind kind,
                        SparseMatrixd& K) const;
  SparseMatrixd hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& s,
                        HessianKind kind = HessianKind::exact) const;
  const SparseMatrixd& hessian_pattern() const { return stiffness_.matrix; }

  // Writes d(dE/dx)/ds (3n x 6m) into `D`, which must have plastic_derivative_pattern()'s
  // structure.
  void assemble_gradient_plastic_derivative(const Eigen::VectorXd& x, const Eigen::VectorXd& s,
                                            SparseMatrixd& D) const;
  SparseMatrixd gradient_plastic_derivative(const Eigen::VectorXd& x,
                                            const Eigen::VectorXd& s) const;
  const SparseMatrixd& plastic_derivative_pattern() const { return plastic_.matrix; }

  // Tets whose deformed volume is <= 0 (det F <= 0): such shapes are not admissible.
  std::vector<int> inverted_tets(const Eigen::VectorXd& x) const;
  bool has_inverted_tet(const Eigen::VectorXd& x) const;
  // Tets whose plastic strain has det Fp <= 0.
  std::vector<int> non_positive_plastic_strains(const Eigen::VectorXd& s) const;

 private:
  TetPositions positions(const Eigen::VectorXd& x, int t) const;
  Vector6d strain(const Eigen::VectorXd& s, int t) const;
  void check_sizes(const Eigen::VectorXd& x, const Eigen::VectorXd& s) const;

  Vertices rest_vertices_;
  Tetrahedra tets_;
  StableNeoHookean material_;
  double size_ = 0.0;
  std::vector<TetRestShape> rest_shapes_;
  TetBlockPattern stiffness_;
  TetBlockPattern plastic_;
};

}  // namespace pf
