#include "tests/support/battery_shapes.h"

#include "core/geometry/mesh_topology.h"
#include "core/geometry/surface_check.h"
#include "tests/support/test_surfaces.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>

namespace pf::test {

namespace {

constexpr double kPi = 3.14159265358979323846;

// A closed tube: rings of `around` vertices at `centres` in the planes spanned by the columns
// of `frames`, with `radii`, closed by one vertex at each end (`first_tip`, `last_tip`).
Mesh tube_surface(const std::vector<Eigen::Vector3d>& centres,
                  const std::vector<Eigen::Matrix<double, 3, 2>>& frames,
                  const std::vector<double>& radii, const Eigen::Vector3d& first_tip,
                  const Eigen::Vector3d& last_tip, int around) {
  const int rings = static_cast<int>(centres.size());
  Mesh mesh;
  mesh.vertices.resize(2 + rings * around, 3);
  mesh.vertices.row(0) = first_tip.transpose();
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < around; ++j) {
      const double a = 2.0 * kPi * j / around;
      mesh.vertices.row(1 + i * around + j) =
          (centres[i] + radii[i] * frames[i] * Eigen::Vector2d(std::cos(a), std::sin(a)))
              .transpose();
    }
  }
  const int last = 1 + rings * around;
  mesh.vertices.row(last) = last_tip.transpose();
  const auto ring = [&](int i, int j) { return 1 + i * around + (j % around); };
  std::vector<Eigen::Vector3i> faces;
  for (int j = 0; j < around; ++j) {
    faces.emplace_back(0, ring(0, j + 1), ring(0, j));
    for (int i = 0; i + 1 < rings; ++i) {
      faces.emplace_back(ring(i, j), ring(i, j + 1), ring(i + 1, j + 1));
      faces.emplace_back(ring(i, j), ring(i + 1, j + 1), ring(i + 1, j));
    }
    faces.emplace_back(last, ring(rings - 1, j), ring(rings - 1, j + 1));
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) mesh.triangles.row(f) = faces[f].transpose();
  if (enclosed_volume(mesh.vertices, mesh.triangles) < 0.0) {
    mesh.triangles = flipped_orientation(mesh.triangles);
  }
  return mesh;
}

// Rings around the z axis at heights `z` with `radii`, tips on the axis.
Mesh revolution_surface(const std::vector<double>& z, const std::vector<double>& radii,
                        double first_tip, double last_tip, int around) {
  std::vector<Eigen::Vector3d> centres;
  for (const double h : z) centres.emplace_back(0.0, 0.0, h);
  Eigen::Matrix<double, 3, 2> xy;
  xy << 1, 0, 0, 1, 0, 0;
  return tube_surface(centres, std::vector<Eigen::Matrix<double, 3, 2>>(z.size(), xy), radii,
                      {0, 0, first_tip}, {0, 0, last_tip}, around);
}

}  // namespace

Mesh lat_long_capsule(double radius, double length, int around, int rings_per_cap) {
  std::vector<double> z, r;
  for (int k = 1; k <= rings_per_cap; ++k) {
    const double polar = 0.5 * kPi * k / rings_per_cap;
    z.push_back(length / 2 + radius * std::cos(polar));
    r.push_back(radius * std::sin(polar));
  }
  for (int k = rings_per_cap; k >= 1; --k) {
    const double polar = 0.5 * kPi * k / rings_per_cap;
    z.push_back(-length / 2 - radius * std::cos(polar));
    r.push_back(radius * std::sin(polar));
  }
  return revolution_surface(z, r, length / 2 + radius, -length / 2 - radius, around);
}

Mesh lat_long_spindle(double radius, double length, int around, int rings) {
  std::vector<double> z, r;
  for (int i = 1; i <= rings; ++i) {
    const double t = static_cast<double>(i) / (rings + 1);
    z.push_back(length / 2 - length * t);
    r.push_back(radius * std::sin(kPi * t));
  }
  return revolution_surface(z, r, length / 2, -length / 2, around);
}

Mesh swept_tube(double tube_radius, double bend_radius, double angle, int around, int along) {
  std::vector<Eigen::Vector3d> centres;
  std::vector<Eigen::Matrix<double, 3, 2>> frames;
  std::vector<double> radii;
  for (int i = 0; i < along; ++i) {
    const double t = static_cast<double>(i) / (along - 1);
    const double phi = angle * t;
    const Eigen::Vector3d outward(std::cos(phi), std::sin(phi), 0.0);
    centres.push_back(bend_radius * outward);
    Eigen::Matrix<double, 3, 2> frame;
    frame.col(0) = outward;
    frame.col(1) = Eigen::Vector3d::UnitZ();
    frames.push_back(frame);
    radii.push_back(tube_radius * (1.0 + 0.2 * std::sin(3.0 * kPi * t)));
  }
  const Eigen::Vector3d start_tangent(0.0, -1.0, 0.0);
  const Eigen::Vector3d end_tangent(-std::sin(angle), std::cos(angle), 0.0);
  return tube_surface(centres, frames, radii, centres.front() + 0.3 * radii.front() * start_tangent,
                      centres.back() + 0.3 * radii.back() * end_tangent, around);
}

Mesh star_surface(double radius, int subdivisions, unsigned seed) {
  Mesh mesh = icosphere(subdivisions, 1.0);
  std::mt19937 random(seed);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * kPi);
  constexpr int kWaves = 6;
  std::vector<Eigen::Vector3d> directions;
  std::vector<double> phases;
  for (int k = 0; k < kWaves; ++k) {
    directions.emplace_back(gaussian(random), gaussian(random), gaussian(random));
    directions.back() *= 2.5 / directions.back().norm();
    phases.push_back(phase(random));
  }
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
    const Eigen::Vector3d d = mesh.vertices.row(v).transpose();
    double scale = 1.0;
    for (int k = 0; k < kWaves; ++k) scale += 0.08 * std::sin(directions[k].dot(d) + phases[k]);
    mesh.vertices.row(v) *= radius * scale;
  }
  return mesh;
}

Mesh radially_projected_surface(const std::function<bool(const Eigen::Vector3d&)>& inside,
                                double reach, int subdivisions) {
  Mesh mesh = icosphere(subdivisions, 1.0);
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
    const Eigen::Vector3d d = mesh.vertices.row(v).transpose();
    double in = 0.0, out = reach;
    for (int step = 0; step < 60; ++step) {
      const double mid = 0.5 * (in + out);
      (inside(mid * d) ? in : out) = mid;
    }
    mesh.vertices.row(v) = (0.5 * (in + out) * d).transpose();
  }
  return mesh;
}

Mesh sdf_capsule(double radius, double length, int subdivisions) {
  const auto inside = [=](const Eigen::Vector3d& p) {
    const double z = std::clamp(p.z(), -length / 2, length / 2);
    return (p - Eigen::Vector3d(0, 0, z)).norm() < radius;
  };
  return radially_projected_surface(inside, length + 2 * radius, subdivisions);
}

Mesh sdf_rounded_box(const Eigen::Vector3d& half_extents, double rounding, int subdivisions) {
  const Eigen::Vector3d core = (half_extents.array() - rounding).matrix();
  const auto inside = [=](const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = p.cwiseAbs() - core;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0) < rounding;
  };
  return radially_projected_surface(inside, 2.0 * half_extents.norm(), subdivisions);
}

Mesh sdf_ellipsoid(const Eigen::Vector3d& semi_axes, int subdivisions) {
  const auto inside = [=](const Eigen::Vector3d& p) {
    return p.cwiseQuotient(semi_axes).squaredNorm() < 1.0;
  };
  return radially_projected_surface(inside, 2.0 * semi_axes.maxCoeff(), subdivisions);
}

std::vector<BatteryShape> meshing_battery(bool large) {
  const int level = large ? 5 : 3;
  std::vector<BatteryShape> shapes;
  if (large) {
    shapes.push_back({"trimesh-like capsule", lat_long_capsule(8.0, 44.0, 64, 18)});
    shapes.push_back({"fine spindle", lat_long_spindle(9.0, 120.0, 64, 80)});
  } else {
    shapes.push_back({"small capsule", lat_long_capsule(4.0, 12.0, 24, 8)});
    shapes.push_back({"spindle", lat_long_spindle(5.0, 50.0, 24, 24)});
  }
  shapes.push_back({"swept tube", swept_tube(4.0, 25.0, 2.0, large ? 48 : 16, large ? 120 : 30)});
  shapes.push_back({"star", star_surface(15.0, level, 15)});
  shapes.push_back({"sdf capsule", sdf_capsule(5.0, 30.0, level)});
  shapes.push_back(
      {"2 mm sheet", sdf_rounded_box({large ? 30.0 : 15.0, large ? 20.0 : 10.0, 1.0}, 0.9, level)});
  shapes.push_back({"rounded box", sdf_rounded_box({20.0, 15.0, 10.0}, 3.0, level)});
  shapes.push_back({"ellipsoid", sdf_ellipsoid({25.0, 12.0, 6.0}, level)});
  return shapes;
}

}  // namespace pf::test
