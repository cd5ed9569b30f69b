#include "tests/baselines/laplacian_deformation.h"

#include "tests/baselines/sparse_rows.h"
#include "tests/baselines/surface_laplacian.h"

#include <Eigen/CholmodSupport>

#include <cmath>
#include <stdexcept>

namespace pf::baselines {

namespace {

Eigen::SparseMatrix<double> smoothness_matrix(const Mesh& surface, Smoothness smoothness) {
  const Eigen::SparseMatrix<double> laplacian =
      cotangent_laplacian(surface.vertices, surface.triangles);
  if (smoothness == Smoothness::harmonic) return laplacian;
  const Eigen::VectorXd areas = vertex_areas(surface.vertices, surface.triangles);
  const double h_squared = areas.mean();
  const Eigen::VectorXd inverse_areas = areas.cwiseInverse();
  const Eigen::SparseMatrix<double> l_over_mass = laplacian * inverse_areas.asDiagonal();
  return h_squared * Eigen::SparseMatrix<double>(l_over_mass * laplacian);
}

double smoothness_energy(const Eigen::SparseMatrix<double>& q, const Vertices& displacement) {
  return (displacement.transpose() * (q * displacement)).trace();
}

}  // namespace

Deformation laplacian_deformation(const Mesh& start, const SurfaceMarkers& markers,
                                  const LaplacianDeformationOptions& options) {
  if (start.triangles.rows() == 0)
    throw std::invalid_argument("a surface deformation needs a surface with triangles");
  if (markers.landmark_points.empty() && markers.icp_targets.empty())
    throw std::invalid_argument("a surface deformation needs markers");
  const Eigen::SparseMatrix<double> q = smoothness_matrix(start, options.smoothness);
  const double w = options.marker_weight;
  const auto energy = [&](const Vertices& x, const MarkerRows& rows) {
    return smoothness_energy(q, x - start.vertices) +
           weighted_squared_distances(rows, x, start.triangles);
  };

  Deformation result;
  result.vertices = start.vertices;
  MarkerRows rows = marker_rows(markers, result.vertices, start.triangles, w, w);
  result.energies.push_back(energy(result.vertices, rows));
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> cholesky;
  for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
    const Eigen::SparseMatrix<double> b =
        barycentric_rows(rows, start.triangles, start.vertices.rows());
    const Eigen::VectorXd weights = Eigen::Map<const Eigen::VectorXd>(
        rows.weights.data(), static_cast<Eigen::Index>(rows.weights.size()));
    const Eigen::SparseMatrix<double> weighted_bt = b.transpose() * weights.asDiagonal();
    cholesky.compute(Eigen::SparseMatrix<double>(q + weighted_bt * b));
    if (cholesky.info() != Eigen::Success)
      throw std::runtime_error("the surface deformation's system is singular");
    const Eigen::MatrixXd rhs = weighted_bt * (target_matrix(rows) - b * start.vertices);
    const Vertices x = start.vertices + Vertices(cholesky.solve(rhs));
    MarkerRows next_rows = marker_rows(markers, x, start.triangles, w, w);
    const double e = energy(x, next_rows);
    const double previous = result.energies.back();
    if (!(e < previous)) break;  // round-off at the minimum: keep the last shape
    result.vertices = x;
    rows = std::move(next_rows);
    result.energies.push_back(e);
    result.iterations = iteration;
    if (previous - e < options.relative_decrease_stop * previous) break;
  }
  return result;
}

}  // namespace pf::baselines
