#include "core/geometry/surface_closest_point.h"

#include "core/geometry/tet_boundary.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace pf {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Eigen::Vector3d to_eigen(const Point& p) { return {p.x(), p.y(), p.z()}; }

// Barycentric coordinates of p, a point of triangle abc (CGAL's closest point), clamped to the
// triangle against round-off. A degenerate (needle or flat) triangle is treated as its longest
// edge, which is where its closest points lie.
Eigen::Vector3d barycentric_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                        const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a, ap = p - a;
  const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2);
  const double det = d11 * d22 - d12 * d12;
  Eigen::Vector3d w;
  if (det > 1e-12 * d11 * d22) {
    const double u = (d22 * e1.dot(ap) - d12 * e2.dot(ap)) / det;
    const double v = (d11 * e2.dot(ap) - d12 * e1.dot(ap)) / det;
    w = {1.0 - u - v, u, v};
  } else {
    const Eigen::Vector3d corners[3] = {a, b, c};
    int longest = 0;
    double longest_sq = -1.0;
    for (int i = 0; i < 3; ++i) {
      const double sq = (corners[(i + 1) % 3] - corners[i]).squaredNorm();
      if (sq > longest_sq) longest_sq = sq, longest = i;
    }
    const int j = (longest + 1) % 3;
    const double t = longest_sq > 0.0
                         ? (p - corners[longest]).dot(corners[j] - corners[longest]) / longest_sq
                         : 0.0;
    w.setZero();
    w[longest] = 1.0 - t;
    w[j] = t;
  }
  w = w.cwiseMax(0.0);
  return w / w.sum();
}

}  // namespace

struct SurfaceClosestPoints::Impl {
  Tetrahedra tets;
  std::vector<TetFace> faces;
  Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor> face_vertices;
  Vertices x;
  std::vector<Triangle> triangles;
  Tree tree;
};

SurfaceClosestPoints::SurfaceClosestPoints(const Mesh& tet_mesh) : impl_(std::make_unique<Impl>()) {
  if (!tet_mesh.has_tets())
    throw std::invalid_argument("closest surface points need a tetrahedral mesh");
  Impl& d = *impl_;
  d.tets = tet_mesh.tets;
  d.faces = tet_mesh.triangles.rows() > 0 ? boundary_face_tets(tet_mesh)
                                          : tet_boundary_faces(tet_mesh.tets);
  if (d.faces.empty()) throw std::invalid_argument("the tetrahedral mesh has no boundary faces");
  d.face_vertices.resize(static_cast<Eigen::Index>(d.faces.size()), 3);
  for (std::size_t f = 0; f < d.faces.size(); ++f)
    d.face_vertices.row(f) = tet_face_vertices(d.tets, d.faces[f]).transpose();
  update(Eigen::Map<const Eigen::VectorXd>(tet_mesh.vertices.data(), tet_mesh.vertices.size()));
}

SurfaceClosestPoints::~SurfaceClosestPoints() = default;
SurfaceClosestPoints::SurfaceClosestPoints(SurfaceClosestPoints&&) noexcept = default;
SurfaceClosestPoints& SurfaceClosestPoints::operator=(SurfaceClosestPoints&&) noexcept = default;

int SurfaceClosestPoints::face_count() const { return static_cast<int>(impl_->faces.size()); }

void SurfaceClosestPoints::update(const Eigen::VectorXd& positions) {
  Impl& d = *impl_;
  if (positions.size() % 3 != 0 || positions.size() / 3 <= d.tets.maxCoeff()) {
    throw std::invalid_argument("vertex positions: " + std::to_string(positions.size()) +
                                " coordinates, but the tets use " +
                                std::to_string(d.tets.maxCoeff() + 1) + " vertices");
  }
  if (!positions.allFinite()) throw std::invalid_argument("vertex positions are not finite");
  d.x = Eigen::Map<const Vertices>(positions.data(), positions.size() / 3, 3);
  const Vertices& x = d.x;
  const auto point = [&](int v) { return Point(x(v, 0), x(v, 1), x(v, 2)); };
  d.triangles.clear();
  d.triangles.reserve(d.faces.size());
  for (Eigen::Index f = 0; f < d.face_vertices.rows(); ++f) {
    d.triangles.emplace_back(point(d.face_vertices(f, 0)), point(d.face_vertices(f, 1)),
                             point(d.face_vertices(f, 2)));
  }
  d.tree.rebuild(d.triangles.cbegin(), d.triangles.cend());
  d.tree.accelerate_distance_queries();
}

SurfacePoint SurfaceClosestPoints::closest(const Eigen::Vector3d& target) const {
  const Impl& d = *impl_;
  if (!target.allFinite())
    throw std::invalid_argument("closest surface point: target is not finite");
  const auto [point, primitive] =
      d.tree.closest_point_and_primitive(Point(target.x(), target.y(), target.z()));
  SurfacePoint out;
  out.face = static_cast<int>(primitive - d.triangles.cbegin());
  const TetFace& face = d.faces[out.face];
  const Eigen::Vector3i v = d.face_vertices.row(out.face).transpose();
  const Eigen::Vector3d w =
      barycentric_on_triangle(to_eigen(point), d.x.row(v[0]).transpose(), d.x.row(v[1]).transpose(),
                              d.x.row(v[2]).transpose());
  out.point.tet = face.tet;
  out.point.weights.setZero();
  for (int j = 0; j < 3; ++j) out.point.weights[kTetFaceCorners[face.face][j]] = w[j];
  for (int j = 0; j < 3; ++j) out.closest += w[j] * d.x.row(v[j]).transpose();
  out.distance = (out.closest - target).norm();
  return out;
}

}  // namespace pf
