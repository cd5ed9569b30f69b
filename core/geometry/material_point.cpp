#include "core/geometry/material_point.h"

#include "core/geometry/aabb_tree.h"
#include "core/geometry/tet_boundary.h"
#include "core/geometry/triangle_closest_point.h"

#include <Eigen/LU>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace pf {

namespace {

// Weights within this of [0, 1] still count as inside: a point on a face shared by two tets
// may come out a round-off below zero in both.
constexpr double kInsideTolerance = 1e-10;

Eigen::AlignedBox3d box_of(const Vertices& vertices, const int* indices, int count) {
  Eigen::AlignedBox3d box;
  for (int k = 0; k < count; ++k) box.extend(vertices.row(indices[k]).transpose());
  return box;
}

}  // namespace

Eigen::Vector3d material_point_position(const MaterialPoint& point, const Tetrahedra& tets,
                                        Eigen::Ref<const Eigen::VectorXd> x) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int a = 0; a < 4; ++a) p += point.weights(a) * x.segment<3>(3 * tets(point.tet, a));
  return p;
}

struct MaterialPointEmbedder::Impl {
  Vertices vertices;
  Tetrahedra tets;
  std::vector<Eigen::Matrix3d> inverse_edges;     // per tet: [x1-x0, x2-x0, x3-x0]^-1
  std::vector<TetFace> boundary;                  // tet face of each boundary triangle
  std::vector<Eigen::Vector3i> triangle_corners;  // boundary triangle corners as local tet corners
  AabbTree tet_tree;
  AabbTree triangle_tree;

  Impl(Vertices v, Tetrahedra t, std::vector<TetFace> faces, std::vector<Eigen::AlignedBox3d> tb,
       std::vector<Eigen::AlignedBox3d> fb)
      : vertices(std::move(v)),
        tets(std::move(t)),
        boundary(std::move(faces)),
        tet_tree(std::move(tb)),
        triangle_tree(std::move(fb)) {}

  Eigen::Vector3d corner(int tet, int k) const { return vertices.row(tets(tet, k)).transpose(); }

  Eigen::Vector4d barycentric(int tet, const Eigen::Vector3d& p) const {
    const Eigen::Vector3d w = inverse_edges[tet] * (p - corner(tet, 0));
    return {1.0 - w.sum(), w[0], w[1], w[2]};
  }

  Eigen::Vector3d triangle_point(int i, int k) const {
    return corner(boundary[i].tet, triangle_corners[i][k]);
  }
};

MaterialPointEmbedder::MaterialPointEmbedder(const Mesh& tet_mesh) {
  if (!tet_mesh.has_tets()) {
    throw std::invalid_argument("material points: the mesh has no tetrahedra to embed points in");
  }
  validate_mesh(tet_mesh, "mesh for material points");
  std::vector<TetFace> faces = tet_mesh.triangles.rows() > 0 ? boundary_face_tets(tet_mesh)
                                                             : tet_boundary_faces(tet_mesh.tets);
  std::vector<Eigen::AlignedBox3d> tet_boxes(tet_mesh.tets.rows());
  for (Eigen::Index t = 0; t < tet_mesh.tets.rows(); ++t) {
    tet_boxes[t] = box_of(tet_mesh.vertices, tet_mesh.tets.row(t).data(), 4);
  }
  std::vector<Eigen::AlignedBox3d> face_boxes(faces.size());
  std::vector<Eigen::Vector3i> triangle_corners(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Eigen::Vector3i face = tet_mesh.triangles.rows() > 0
                                     ? Eigen::Vector3i(tet_mesh.triangles.row(i).transpose())
                                     : tet_face_vertices(tet_mesh.tets, faces[i]);
    face_boxes[i] = box_of(tet_mesh.vertices, face.data(), 3);
    for (int k = 0; k < 3; ++k) {
      int local = 0;
      while (tet_mesh.tets(faces[i].tet, local) != face[k]) ++local;
      triangle_corners[i][k] = local;
    }
  }
  impl_ = std::make_unique<Impl>(tet_mesh.vertices, tet_mesh.tets, std::move(faces),
                                 std::move(tet_boxes), std::move(face_boxes));
  impl_->triangle_corners = std::move(triangle_corners);
  impl_->inverse_edges.resize(impl_->tets.rows());
  for (int t = 0; t < static_cast<int>(impl_->tets.rows()); ++t) {
    Eigen::Matrix3d edges;
    for (int k = 0; k < 3; ++k) edges.col(k) = impl_->corner(t, k + 1) - impl_->corner(t, 0);
    // A flat tet contains no point of its own; its neighbours cover its box.
    impl_->inverse_edges[t] =
        edges.determinant() != 0.0 ? Eigen::Matrix3d(edges.inverse()) : Eigen::Matrix3d::Zero();
  }
}

MaterialPointEmbedder::~MaterialPointEmbedder() = default;
MaterialPointEmbedder::MaterialPointEmbedder(MaterialPointEmbedder&&) noexcept = default;
MaterialPointEmbedder& MaterialPointEmbedder::operator=(MaterialPointEmbedder&&) noexcept = default;

Embedding MaterialPointEmbedder::embed(const Eigen::Vector3d& p) const {
  Embedding best;
  double best_min_weight = -std::numeric_limits<double>::infinity();
  impl_->tet_tree.for_each_containing(p, [&](int tet) {
    if (impl_->inverse_edges[tet].isZero()) return;
    const Eigen::Vector4d weights = impl_->barycentric(tet, p);
    if (weights.minCoeff() > best_min_weight) {
      best_min_weight = weights.minCoeff();
      best.point = {tet, weights};
    }
  });
  if (best_min_weight >= -kInsideTolerance) return best;
  return snap_to_boundary(p);
}

Embedding MaterialPointEmbedder::snap_to_boundary(const Eigen::Vector3d& p) const {
  const Impl& m = *impl_;
  const auto [triangle, squared_distance] = m.triangle_tree.nearest(p, [&](int i) {
    const Eigen::Vector3d a = m.triangle_point(i, 0), b = m.triangle_point(i, 1),
                          c = m.triangle_point(i, 2);
    return (closest_point_on_triangle(p, a, b, c).point - p).squaredNorm();
  });
  const Eigen::Vector3d w =
      closest_point_on_triangle(p, m.triangle_point(triangle, 0), m.triangle_point(triangle, 1),
                                m.triangle_point(triangle, 2))
          .barycentric;
  Embedding result;
  result.point.tet = m.boundary[triangle].tet;
  for (int k = 0; k < 3; ++k) result.point.weights[m.triangle_corners[triangle][k]] = w[k];
  result.distance = std::sqrt(squared_distance);
  return result;
}

}  // namespace pf
