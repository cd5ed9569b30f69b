#include "separation_cases.h"

#include "tests/bench/spindle_case.h"

#include <Eigen/Geometry>

#include <cmath>
#include <vector>

namespace pf::test {

Mesh spindle_at(const Eigen::Vector3d& offset, int length_cells, int cross_cells) {
  Mesh mesh = bench::spindle_mesh(length_cells, cross_cells);
  mesh.vertices.rowwise() += offset.transpose();
  return mesh;
}

double overlapping_axis_distance(double overlap) { return 2.0 * bench::kBellyRadius - overlap; }

namespace {

// Moller-Trumbore: does the ray p + t d (t > 0) cross triangle abc?
bool ray_crosses(const Eigen::Vector3d& p, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                 const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-14) return false;
  const Eigen::Vector3d s = p - a;
  const double u = s.dot(h) / det;
  if (u < 0.0 || u > 1.0) return false;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0.0 || u + v > 1.0) return false;
  return e2.dot(q) / det > 0.0;
}

}  // namespace

bool inside_by_ray_parity(const Vertices& vertices, const Triangles& triangles,
                          const Eigen::Vector3d& p) {
  const Eigen::Vector3d directions[3] = {Eigen::Vector3d(0.5377, 1.8339, -2.2588).normalized(),
                                         Eigen::Vector3d(-1.3077, 0.8622, 0.3188).normalized(),
                                         Eigen::Vector3d(0.3426, -0.4336, 3.5784).normalized()};
  int votes = 0;
  for (const Eigen::Vector3d& d : directions) {
    int crossings = 0;
    for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
      crossings += ray_crosses(p, d, vertices.row(triangles(t, 0)), vertices.row(triangles(t, 1)),
                               vertices.row(triangles(t, 2)));
    }
    votes += crossings % 2;
  }
  return votes >= 2;
}

int surface_points_inside(const Mesh& a, const Mesh& b) {
  std::vector<Eigen::Vector3d> points;
  std::vector<char> seen(a.vertices.rows(), 0);
  for (Eigen::Index t = 0; t < a.triangles.rows(); ++t) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const int v = a.triangles(t, k);
      centroid += a.vertices.row(v).transpose() / 3.0;
      if (!seen[v]) seen[v] = 1, points.push_back(a.vertices.row(v).transpose());
    }
    points.push_back(centroid);
  }
  const Eigen::AlignedBox3d box(b.vertices.colwise().minCoeff().transpose(),
                                b.vertices.colwise().maxCoeff().transpose());
  int inside = 0;
  for (const Eigen::Vector3d& p : points)
    if (box.contains(p) && inside_by_ray_parity(b.vertices, b.triangles, p)) ++inside;
  return inside;
}

}  // namespace pf::test
