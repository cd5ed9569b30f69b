#include "core/fem/elastic_model.h"

#include "core/fem/tet_mesh_check.h"

#include <Eigen/LU>
#include <tbb/parallel_for.h>

#include <atomic>
#include <stdexcept>

namespace pf {

namespace {
template <typename Body>
void for_each_tet(int tet_count, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<int>(0, tet_count, 256),
                    [&](const tbb::blocked_range<int>& range) {
                      for (int t = range.begin(); t != range.end(); ++t) body(t);
                    });
}
}  // namespace

ElasticModel::ElasticModel(const Vertices& rest_vertices, const Tetrahedra& tets,
                           const StableNeoHookean& material, const std::string& what)
    : rest_vertices_(rest_vertices), tets_(tets), material_(material) {
  require_valid_tets(rest_vertices_, tets_, what);
  size_ = bounding_box_diagonal(rest_vertices_);
  const Eigen::VectorXd rest = rest_positions();
  rest_shapes_.resize(tets_.rows());
  for (int t = 0; t < tet_count(); ++t) rest_shapes_[t] = tet_rest_shape(positions(rest, t));
  stiffness_ = stiffness_pattern(tets_, vertex_count());
  plastic_ = pf::plastic_derivative_pattern(tets_, vertex_count());
}

Eigen::VectorXd ElasticModel::rest_positions() const {
  return Eigen::Map<const Eigen::VectorXd>(rest_vertices_.data(), rest_vertices_.size());
}

TetPositions ElasticModel::positions(const Eigen::VectorXd& x, int t) const {
  TetPositions p;
  for (int a = 0; a < 4; ++a) p.col(a) = x.segment<3>(3 * tets_(t, a));
  return p;
}

Vector6d ElasticModel::strain(const Eigen::VectorXd& s, int t) const { return s.segment<6>(6 * t); }

void ElasticModel::check_sizes(const Eigen::VectorXd& x, const Eigen::VectorXd& s) const {
  if (x.size() != 3 * vertex_count() || s.size() != 6 * tet_count()) {
    throw std::invalid_argument("elastic model: expected " + std::to_string(3 * vertex_count()) +
                                " coordinates and " + std::to_string(6 * tet_count()) +
                                " plastic strain values, got " + std::to_string(x.size()) +
                                " and " + std::to_string(s.size()));
  }
}

double ElasticModel::energy(const Eigen::VectorXd& x, const Eigen::VectorXd& s) const {
  check_sizes(x, s);
  // Per-tet values summed in a fixed order keep the energy bit-reproducible across runs,
  // which the line search relies on near convergence.
  std::vector<double> per_tet(tet_count());
  for_each_tet(tet_count(), [&](int t) {
    per_tet[t] = tet_energy(material_, rest_shapes_[t], positions(x, t), strain(s, t));
  });
  double total = 0.0;
  for (const double e : per_tet) total += e;
  return total;
}

Eigen::VectorXd ElasticModel::gradient(const Eigen::VectorXd& x, const Eigen::VectorXd& s) const {
  check_sizes(x, s);
  std::vector<Vector12d> per_tet(tet_count());
  for_each_tet(tet_count(), [&](int t) {
    per_tet[t] = tet_energy_gradient(material_, rest_shapes_[t], positions(x, t), strain(s, t));
  });
  Eigen::VectorXd g = Eigen::VectorXd::Zero(3 * vertex_count());
  for (int t = 0; t < tet_count(); ++t)
    for (int a = 0; a < 4; ++a) g.segment<3>(3 * tets_(t, a)) += per_tet[t].segment<3>(3 * a);
  return g;
}

void ElasticModel::assemble_hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& s,
                                    HessianKind kind, SparseMatrixd& K) const {
  check_sizes(x, s);
  if (K.nonZeros() != stiffness_.matrix.nonZeros() || K.rows() != 3 * vertex_count()) {
    throw std::invalid_argument("elastic model: the Hessian matrix has not the model's pattern");
  }
  std::vector<double> blocks(144 * static_cast<std::size_t>(tet_count()));
  for_each_tet(tet_count(), [&](int t) {
    const Matrix12d Ke =
        tet_energy_hessian(material_, rest_shapes_[t], positions(x, t), strain(s, t), kind);
    Eigen::Map<Matrix12d>(blocks.data() + 144 * static_cast<std::size_t>(t)) = Ke;
  });
  scatter_tet_blocks(stiffness_, blocks, K);
}

SparseMatrixd ElasticModel::hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& s,
                                    HessianKind kind) const {
  SparseMatrixd K = stiffness_.matrix;
  assemble_hessian(x, s, kind, K);
  return K;
}

void ElasticModel::assemble_gradient_plastic_derivative(const Eigen::VectorXd& x,
                                                        const Eigen::VectorXd& s,
                                                        SparseMatrixd& D) const {
  check_sizes(x, s);
  if (D.nonZeros() != plastic_.matrix.nonZeros() || D.cols() != 6 * tet_count()) {
    throw std::invalid_argument(
        "elastic model: the plastic derivative matrix has not the model's pattern");
  }
  std::vector<double> blocks(72 * static_cast<std::size_t>(tet_count()));
  for_each_tet(tet_count(), [&](int t) {
    Eigen::Map<Matrix12x6d>(blocks.data() + 72 * static_cast<std::size_t>(t)) =
        tet_gradient_plastic_derivative(material_, rest_shapes_[t], positions(x, t), strain(s, t));
  });
  scatter_tet_blocks(plastic_, blocks, D);
}

SparseMatrixd ElasticModel::gradient_plastic_derivative(const Eigen::VectorXd& x,
                                                        const Eigen::VectorXd& s) const {
  SparseMatrixd D = plastic_.matrix;
  assemble_gradient_plastic_derivative(x, s, D);
  return D;
}

std::vector<int> ElasticModel::inverted_tets(const Eigen::VectorXd& x) const {
  if (x.size() != 3 * vertex_count()) throw std::invalid_argument("elastic model: wrong x size");
  std::vector<int> inverted;
  for (int t = 0; t < tet_count(); ++t)
    if (!(tet_signed_volume(positions(x, t)) > 0.0)) inverted.push_back(t);
  return inverted;
}

bool ElasticModel::has_inverted_tet(const Eigen::VectorXd& x) const {
  if (x.size() != 3 * vertex_count()) throw std::invalid_argument("elastic model: wrong x size");
  std::atomic<bool> inverted{false};
  for_each_tet(tet_count(), [&](int t) {
    if (!(tet_signed_volume(positions(x, t)) > 0.0)) inverted = true;
  });
  return inverted;
}

std::vector<int> ElasticModel::non_positive_plastic_strains(const Eigen::VectorXd& s) const {
  if (s.size() != 6 * tet_count()) throw std::invalid_argument("elastic model: wrong s size");
  std::vector<int> bad;
  for (int t = 0; t < tet_count(); ++t)
    if (!(plastic_strain_matrix(strain(s, t)).determinant() > 0.0)) bad.push_back(t);
  return bad;
}

}  // namespace pf
