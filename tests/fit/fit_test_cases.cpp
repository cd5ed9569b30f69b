#include "fit_test_cases.h"

#include "core/geometry/surface_closest_point.h"
#include "core/meshing/box_tet_mesh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

namespace pf::test {

Mesh mapped_mesh(const Mesh& mesh, const PointMap& map) {
  Mesh out = mesh;
  for (Eigen::Index v = 0; v < out.vertices.rows(); ++v)
    out.vertices.row(v) = map(mesh.vertices.row(v).transpose()).transpose();
  return out;
}

std::vector<Eigen::Vector3d> surface_samples(const Mesh& mesh, int count, unsigned seed) {
  std::vector<double> area(mesh.triangles.rows());
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2));
    area[f] = 0.5 * (b - a).cross(c - a).norm();
  }
  std::mt19937 random(seed);
  std::discrete_distribution<int> face(area.begin(), area.end());
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) {
    const int f = face(random);
    double u = unit(random), w = unit(random);
    if (u + w > 1) u = 1 - u, w = 1 - w;
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2));
    points.push_back(a + u * (b - a) + w * (c - a));
  }
  return points;
}

Distances distances_to_surface(const std::vector<Eigen::Vector3d>& points,
                               const Mesh& surface_mesh) {
  SurfaceClosestPoints closest(surface_mesh);
  closest.update(Eigen::Map<const Eigen::VectorXd>(surface_mesh.vertices.data(),
                                                   surface_mesh.vertices.size()));
  Distances d;
  for (const Eigen::Vector3d& p : points) {
    const double e = closest.closest(p).distance;
    d.mean += e / points.size();
    d.max = std::max(d.max, e);
  }
  return d;
}

std::vector<int> boundary_vertices(const Mesh& mesh) {
  std::set<int> v(mesh.triangles.data(), mesh.triangles.data() + mesh.triangles.size());
  return {v.begin(), v.end()};
}

std::vector<Eigen::Vector3d> points_of(const Eigen::VectorXd& x, const std::vector<int>& vertices) {
  std::vector<Eigen::Vector3d> p;
  for (const int v : vertices) p.push_back(x.segment<3>(3 * v));
  return p;
}

BeamCase bent_stretched_beam(const Eigen::Vector3i& cells, int icp_markers, double scale) {
  BeamCase c;
  c.length = 100.0 * scale;
  const double half = 10.0 * scale;
  const double length = c.length;
  c.mesh =
      box_tet_mesh(cells, Eigen::Vector3d(0, -half, -half), Eigen::Vector3d(length, half, half));
  // Bend along an arc of radius 1.5 L about the beam's middle, after stretching y by
  // 1 + sin²(π x / L) (1 at the ends, 2 in the middle).
  const double radius = 1.5 * length;
  c.truth = [length, radius](const Eigen::Vector3d& p) {
    const double stretch = 1.0 + std::pow(std::sin(M_PI * p.x() / length), 2);
    const double theta = (p.x() - 0.5 * length) / radius;
    return Eigen::Vector3d(0.5 * length + (radius - p.z()) * std::sin(theta), stretch * p.y(),
                           radius - (radius - p.z()) * std::cos(theta));
  };
  c.input.tet_mesh = c.mesh;
  for (Eigen::Index v = 0; v < c.mesh.vertices.rows(); ++v) {
    const Eigen::Vector3d p = c.mesh.vertices.row(v);
    if (p.x() > 1e-9 * length && p.x() < (1 - 1e-9) * length) continue;
    c.input.attachments.push_back({"end", p, c.truth(p)});
  }
  const std::vector<Eigen::Vector3d> landmarks = {
      {0.5 * length, half, 0},  {0.5 * length, -half, 0}, {0.5 * length, 0, half},
      {0.5 * length, 0, -half}, {0.25 * length, half, 0}, {0.75 * length, -half, 0}};
  for (const Eigen::Vector3d& p : landmarks) c.input.landmarks.push_back({"", p, c.truth(p)});
  for (const Eigen::Vector3d& p : surface_samples(c.mesh, icp_markers, 7))
    c.input.icp_targets.push_back(c.truth(p));
  return c;
}

double max_dihedral_bend_degrees(const Triangles& triangles, const Eigen::VectorXd& x) {
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  std::vector<Eigen::Vector3d> normals(triangles.rows());
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    const Eigen::Vector3d a = x.segment<3>(3 * triangles(f, 0));
    const Eigen::Vector3d b = x.segment<3>(3 * triangles(f, 1));
    const Eigen::Vector3d c = x.segment<3>(3 * triangles(f, 2));
    normals[f] = (b - a).cross(c - a).normalized();
    for (int k = 0; k < 3; ++k)
      edge_faces[std::minmax(triangles(f, k), triangles(f, (k + 1) % 3))].push_back(
          static_cast<int>(f));
  }
  double worst = 0.0;
  for (const auto& [edge, faces] : edge_faces) {
    if (faces.size() != 2) continue;
    const double cosine = std::clamp(normals[faces[0]].dot(normals[faces[1]]), -1.0, 1.0);
    worst = std::max(worst, std::acos(cosine) * 180.0 / M_PI);
  }
  return worst;
}

}  // namespace pf::test
