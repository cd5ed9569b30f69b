// Isotropic remeshing of a template surface before TetGen: a sphere's thin, uneven triangles
// become triangles of about the edge length asked, the surface stays closed, on the sphere and
// of the same area.
#include "core/meshing/isotropic_remesh.h"

#include "core/geometry/surface_check.h"
#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

namespace pf {
namespace {

constexpr double kRadius = 20.0;

// An icosphere whose vertices are pulled towards the poles along the sphere: uneven triangles
// (long near the equator, thin near the poles), still on the sphere.
Mesh uneven_sphere() {
  Mesh s = test::icosphere(3, kRadius);
  for (Eigen::Index v = 0; v < s.vertices.rows(); ++v) {
    const double z = s.vertices(v, 2) / kRadius;
    s.vertices(v, 0) /= 1.0 + 2.0 * z * z;
    s.vertices(v, 1) /= 1.0 + 2.0 * z * z;
    s.vertices.row(v) = s.vertices.row(v).normalized() * kRadius;
  }
  return s;
}

double mean_edge_length(const Mesh& m) {
  std::set<std::pair<int, int>> edges;
  for (Eigen::Index t = 0; t < m.triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = m.triangles(t, k), b = m.triangles(t, (k + 1) % 3);
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  double sum = 0.0;
  for (const auto& [a, b] : edges) sum += (m.vertices.row(a) - m.vertices.row(b)).norm();
  return sum / static_cast<double>(edges.size());
}

TEST(IsotropicRemesh, TrianglesOfTheAskedEdgeLengthOnTheSameClosedSurface) {
  const Mesh before = uneven_sphere();
  const double edge = 3.0;  // mm
  const Mesh after = remesh_isotropic(before.vertices, before.triangles, edge);
  EXPECT_NO_THROW(check_surface_for_meshing(after.vertices, after.triangles));
  EXPECT_EQ(after.vertices.rows() - after.triangles.rows() / 2, 2);  // a sphere's Euler number
  EXPECT_NEAR(mean_edge_length(after), edge, 0.2 * edge);
  EXPECT_NEAR(surface_area(after.vertices, after.triangles),
              surface_area(before.vertices, before.triangles),
              0.01 * surface_area(before.vertices, before.triangles));
  for (Eigen::Index v = 0; v < after.vertices.rows(); ++v)
    EXPECT_NEAR(after.vertices.row(v).norm(), kRadius, 0.3);
}

TEST(IsotropicRemesh, AreaAndTheEdgeLengthOfAnEquilateralTiling) {
  const Mesh box = test::box_surface(Eigen::Vector3d(10, 20, 30), 4);
  EXPECT_NEAR(surface_area(box.vertices, box.triangles), 2 * (200 + 300 + 600), 1e-9);  // mm²
  // 2 V equilateral triangles of edge e cover the area.
  const double area = 5000.0;
  const double e = edge_length_for_vertex_count(area, 1500);
  EXPECT_NEAR(2 * 1500 * std::sqrt(3.0) / 4 * e * e, area, 1e-9);
}

TEST(IsotropicRemesh, RefusesANonPositiveEdgeLengthAndANonManifoldSurface) {
  Mesh sphere = test::icosphere(2, kRadius);
  EXPECT_THROW(remesh_isotropic(sphere.vertices, sphere.triangles, 0.0), std::invalid_argument);
  sphere.triangles.row(3) = sphere.triangles.row(3).reverse().eval();  // against its neighbours
  EXPECT_THROW(remesh_isotropic(sphere.vertices, sphere.triangles, 3.0), std::invalid_argument);
}

}  // namespace
}  // namespace pf
