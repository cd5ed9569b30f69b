#include "core/imaging/surface_voxelization.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pf {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;

// The edges whose two directions are not used equally often: holes, flipped triangles.
void require_closed(const Triangles& triangles) {
  std::map<std::pair<int, int>, int> balance;  // (low, high) -> uses low->high minus high->low
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    for (int c = 0; c < 3; ++c) {
      const int a = triangles(t, c), b = triangles(t, (c + 1) % 3);
      if (a < b) {
        ++balance[{a, b}];
      } else {
        --balance[{b, a}];
      }
    }
  }
  long open = 0;
  std::pair<int, int> example{-1, -1};
  for (const auto& [edge, count] : balance) {
    if (count != 0) {
      if (open++ == 0) example = edge;
    }
  }
  if (open > 0) {
    throw std::invalid_argument(
        "the surface is not closed and consistently oriented: " + std::to_string(open) +
        " edges are on a hole or between flipped triangles (e.g. the edge between vertices " +
        std::to_string(example.first) + " and " + std::to_string(example.second) +
        "); a label map needs a closed surface");
  }
}

// The side of the ray point p (perturbed to p + (e, e^2) in (u, v), e -> 0) relative to the
// directed edge a -> b: +1 left, -1 right, never 0 for a != b. Antisymmetric in (a, b), so the
// two triangles of an edge disagree and the ray crosses exactly one of them.
int side_of_edge(const Point2& a, const Point2& b, const Point2& p) {
  const CGAL::Orientation exact = CGAL::orientation(a, b, p);
  if (exact != CGAL::COLLINEAR) return exact == CGAL::LEFT_TURN ? 1 : -1;
  // cross(b - a, delta) = (b - a)_u e^2 - (b - a)_v e: the e term decides unless it vanishes.
  if (b.y() != a.y()) return b.y() > a.y() ? -1 : 1;
  return b.x() > a.x() ? 1 : -1;
}

struct Crossing {
  double i = 0.0;  // where the ray crosses the triangle, in continuous voxel index
  int sign = 0;    // +1 or -1 by the triangle's orientation seen along the ray
  bool operator<(const Crossing& other) const { return i < other.i; }
};

}  // namespace

BinaryMask voxelize_surface(const Vertices& vertices, const Triangles& triangles,
                            const std::array<int, 3>& size, const Eigen::Matrix4d& voxel_to_lps) {
  Mesh surface;
  surface.vertices = vertices;
  surface.triangles = triangles;
  validate_mesh(surface, "the surface to voxelize");
  if (triangles.rows() == 0)
    throw std::invalid_argument("the surface to voxelize has no triangles");
  if (size[0] < 0 || size[1] < 0 || size[2] < 0)
    throw std::invalid_argument("the voxel grid has a negative size");
  const double determinant = voxel_to_lps.topLeftCorner<3, 3>().determinant();
  if (!std::isfinite(determinant) || std::abs(determinant) < 1e-12)
    throw std::invalid_argument("the voxel grid's matrix is singular");
  require_closed(triangles);

  const Eigen::Matrix4d lps_to_voxel = voxel_to_lps.inverse();
  const Eigen::Index n = vertices.rows();
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> ijk(n, 3);
  for (Eigen::Index v = 0; v < n; ++v) {
    ijk.row(v) = (lps_to_voxel.topLeftCorner<3, 3>() * vertices.row(v).transpose() +
                  lps_to_voxel.topRightCorner<3, 1>())
                     .transpose();
  }
  // Rays run along i through the centres (j, k) of each voxel row.
  std::vector<Point2> projected(static_cast<std::size_t>(n));
  for (Eigen::Index v = 0; v < n; ++v) projected[v] = Point2(ijk(v, 1), ijk(v, 2));

  std::vector<std::vector<Crossing>> rows(static_cast<std::size_t>(size[1]) * size[2]);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    const int a = triangles(t, 0), b = triangles(t, 1), c = triangles(t, 2);
    const Point2 &pa = projected[a], &pb = projected[b], &pc = projected[c];
    const CGAL::Orientation orientation = CGAL::orientation(pa, pb, pc);
    if (orientation == CGAL::COLLINEAR) continue;  // seen edge-on: no ray crosses its inside
    const int sign = orientation == CGAL::LEFT_TURN ? 1 : -1;
    const double j_low = std::min({pa.x(), pb.x(), pc.x()});
    const double j_high = std::max({pa.x(), pb.x(), pc.x()});
    const double k_low = std::min({pa.y(), pb.y(), pc.y()});
    const double k_high = std::max({pa.y(), pb.y(), pc.y()});
    const int j_begin = std::max(0, static_cast<int>(std::ceil(j_low)));
    const int j_end = std::min(size[1] - 1, static_cast<int>(std::floor(j_high)));
    const int k_begin = std::max(0, static_cast<int>(std::ceil(k_low)));
    const int k_end = std::min(size[2] - 1, static_cast<int>(std::floor(k_high)));
    const double area =
        (pb.x() - pa.x()) * (pc.y() - pa.y()) - (pc.x() - pa.x()) * (pb.y() - pa.y());
    for (int k = k_begin; k <= k_end; ++k) {
      for (int j = j_begin; j <= j_end; ++j) {
        const Point2 p(j, k);
        if (side_of_edge(pa, pb, p) != sign || side_of_edge(pb, pc, p) != sign ||
            side_of_edge(pc, pa, p) != sign)
          continue;
        // Barycentric weights of p in the projected triangle give i on the 3-D triangle.
        const double wa = ((pb.x() - j) * (pc.y() - k) - (pc.x() - j) * (pb.y() - k)) / area;
        const double wb = ((pc.x() - j) * (pa.y() - k) - (pa.x() - j) * (pc.y() - k)) / area;
        const double wc = 1.0 - wa - wb;
        rows[static_cast<std::size_t>(j) + static_cast<std::size_t>(size[1]) * k].push_back(
            {wa * ijk(a, 0) + wb * ijk(b, 0) + wc * ijk(c, 0), sign});
      }
    }
  }

  BinaryMask mask;
  mask.size = size;
  mask.voxel_to_lps = voxel_to_lps;
  mask.inside.assign(static_cast<std::size_t>(size[0]) * size[1] * size[2], 0);
  for (int k = 0; k < size[2]; ++k) {
    for (int j = 0; j < size[1]; ++j) {
      const std::size_t row = static_cast<std::size_t>(j) + static_cast<std::size_t>(size[1]) * k;
      std::vector<Crossing>& crossings = rows[row];
      if (crossings.empty()) continue;
      std::sort(crossings.begin(), crossings.end());
      int winding = 0;
      std::size_t next = 0;
      for (int i = 0; i < size[0]; ++i) {
        while (next < crossings.size() && crossings[next].i < i) winding += crossings[next++].sign;
        if (winding != 0) mask.inside[row * size[0] + i] = 1;
      }
    }
  }
  return mask;
}

BinaryMask voxelize_surface(const Mesh& surface, const Volume& grid) {
  return voxelize_surface(surface.vertices, surface.triangles, grid.size, grid.voxel_to_lps);
}

}  // namespace pf
