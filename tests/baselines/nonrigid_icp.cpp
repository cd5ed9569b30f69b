#include "tests/baselines/nonrigid_icp.h"

#include "tests/baselines/sparse_rows.h"

#include <Eigen/CholmodSupport>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

namespace pf::baselines {

namespace {

using Sparse = Eigen::SparseMatrix<double>;

// alpha^2 (M^T M kron G^2): M the edge-vertex incidence matrix of the surface's edges.
Sparse stiffness_term(const Triangles& triangles, Eigen::Index vertex_count, double gamma) {
  std::set<std::pair<int, int>> edges;
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    for (int c = 0; c < 3; ++c) {
      const int i = triangles(t, c), j = triangles(t, (c + 1) % 3);
      edges.emplace(std::min(i, j), std::max(i, j));
    }
  }
  const double g2[4] = {1.0, 1.0, 1.0, gamma * gamma};
  std::vector<Eigen::Triplet<double>> entries;
  for (const auto& [i, j] : edges) {
    for (int r = 0; r < 4; ++r) {
      entries.emplace_back(4 * i + r, 4 * i + r, g2[r]);
      entries.emplace_back(4 * j + r, 4 * j + r, g2[r]);
      entries.emplace_back(4 * i + r, 4 * j + r, -g2[r]);
      entries.emplace_back(4 * j + r, 4 * i + r, -g2[r]);
    }
  }
  Sparse k(4 * vertex_count, 4 * vertex_count);
  k.setFromTriplets(entries.begin(), entries.end());
  return k;
}

// D: one row per marker, b_c (v_c, 1)^T in the four columns of each corner c of its face.
Sparse data_rows(const MarkerRows& rows, const Vertices& rest, const Triangles& triangles) {
  std::vector<Eigen::Triplet<double>> entries;
  for (std::size_t k = 0; k < rows.points.size(); ++k) {
    for (int c = 0; c < 3; ++c) {
      const int v = triangles(rows.points[k].face, c);
      const double b = rows.points[k].barycentric[c];
      for (int r = 0; r < 3; ++r)
        entries.emplace_back(static_cast<int>(k), 4 * v + r, b * rest(v, r));
      entries.emplace_back(static_cast<int>(k), 4 * v + 3, b);
    }
  }
  Sparse d(static_cast<Eigen::Index>(rows.points.size()), 4 * rest.rows());
  d.setFromTriplets(entries.begin(), entries.end());
  return d;
}

// The mapped vertices X_i^T (v_i, 1).
Vertices mapped_vertices(const Eigen::MatrixXd& x, const Vertices& rest) {
  Vertices out(rest.rows(), 3);
  for (Eigen::Index i = 0; i < rest.rows(); ++i) {
    out.row(i) = rest.row(i) * x.middleRows<3>(4 * i) + x.row(4 * i + 3);
  }
  return out;
}

}  // namespace

Deformation nonrigid_icp(const Mesh& start, const SurfaceMarkers& markers,
                         const NonrigidIcpOptions& options) {
  if (start.triangles.rows() == 0)
    throw std::invalid_argument("non-rigid ICP needs a surface with triangles");
  if (markers.landmark_points.size() + markers.icp_targets.size() < 4)
    throw std::invalid_argument("non-rigid ICP needs at least 4 markers");
  const Eigen::Index n = start.vertices.rows();
  const Eigen::RowVector3d centroid = start.vertices.colwise().mean();
  const double radius =
      std::sqrt((start.vertices.rowwise() - centroid).rowwise().squaredNorm().mean());
  const auto normalized = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d((p - centroid.transpose()) / radius);
  };
  const Vertices rest = (start.vertices.rowwise() - centroid) / radius;
  SurfaceMarkers scaled = markers;
  for (Eigen::Vector3d& z : scaled.landmark_targets) z = normalized(z);
  for (Eigen::Vector3d& z : scaled.icp_targets) z = normalized(z);
  const double icp_weight =
      scaled.icp_targets.empty() ? 1.0 : static_cast<double>(n) / scaled.icp_targets.size();
  const double landmark_weight = options.landmark_weight * icp_weight;

  const Sparse stiffness = stiffness_term(start.triangles, n, options.gamma);
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(4 * n, 3);
  for (Eigen::Index i = 0; i < n; ++i) x.middleRows<3>(4 * i).setIdentity();
  Vertices shape = rest;

  Deformation result;
  MarkerRows rows = marker_rows(scaled, shape, start.triangles, landmark_weight, icp_weight);
  result.energies.push_back(weighted_squared_distances(rows, shape, start.triangles));
  Eigen::CholmodSupernodalLLT<Sparse> cholesky;
  for (const double alpha : options.stiffness) {
    for (int iteration = 0; iteration < options.max_iterations_per_stiffness; ++iteration) {
      const Sparse d = data_rows(rows, rest, start.triangles);
      const Eigen::VectorXd weights = Eigen::Map<const Eigen::VectorXd>(
          rows.weights.data(), static_cast<Eigen::Index>(rows.weights.size()));
      const Sparse weighted_dt = d.transpose() * weights.asDiagonal();
      cholesky.compute(Sparse(alpha * alpha * stiffness + weighted_dt * d));
      if (cholesky.info() != Eigen::Success)
        throw std::runtime_error("non-rigid ICP: the system is singular (markers on one plane?)");
      x = cholesky.solve(Eigen::MatrixXd(weighted_dt * target_matrix(rows)));
      const Vertices next = mapped_vertices(x, rest);
      const double change = (next - shape).rowwise().norm().maxCoeff();
      shape = next;
      rows = marker_rows(scaled, shape, start.triangles, landmark_weight, icp_weight);
      result.energies.push_back(weighted_squared_distances(rows, shape, start.triangles) +
                                alpha * alpha * (x.transpose() * (stiffness * x)).trace());
      ++result.iterations;
      if (change < options.change_stop) break;
    }
  }
  result.vertices = (shape * radius).rowwise() + centroid;
  return result;
}

}  // namespace pf::baselines
