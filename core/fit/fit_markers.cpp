#include "core/fit/fit_markers.h"

#include "core/fem/attachment_springs.h"
#include "core/fit/marker_rows.h"
#include "core/geometry/tet_boundary.h"

#include <Eigen/Geometry>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pf {

std::vector<MaterialPoint> embed_fit_pairs(const MaterialPointEmbedder& embedder,
                                           const std::vector<MarkerPair>& pairs,
                                           const std::string& kind, double max_distance) {
  std::vector<MaterialPoint> points;
  points.reserve(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const MarkerPair& pair = pairs[i];
    const std::string name =
        kind + " " + (pair.label.empty() ? "#" + std::to_string(i + 1) : "'" + pair.label + "'");
    if (!pair.template_point.allFinite() || !pair.target.allFinite())
      throw std::invalid_argument("fit: " + name + " has a coordinate that is not finite");
    const Embedding e = embedder.embed(pair.template_point);
    if (e.distance > max_distance) {
      std::ostringstream message;
      message << "fit: " << name << " at (" << pair.template_point.transpose() << ") is "
              << e.distance << " mm outside the template (at most " << max_distance
              << " mm allowed)";
      throw std::invalid_argument(message.str());
    }
    points.push_back(e.point);
  }
  return points;
}

std::vector<MarkerTerm> marker_terms(const std::vector<MaterialPoint>& points,
                                     const std::vector<MarkerPair>& pairs, double weight) {
  std::vector<MarkerTerm> terms;
  terms.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    terms.push_back({points[i], pairs[i].target, weight});
  return terms;
}

std::vector<MarkerTerm> icp_terms(const SurfaceClosestPoints& closest, const Mesh& tet_mesh,
                                  const Eigen::VectorXd& x,
                                  const std::vector<Eigen::Vector3d>& targets, double weight) {
  const std::vector<TetFace> faces =
      tet_mesh.triangles.rows() > 0 ? std::vector<TetFace>{} : tet_boundary_faces(tet_mesh.tets);
  const double on_surface = 1e-9 * bounding_box_diagonal(tet_mesh.vertices);
  std::vector<MarkerTerm> terms;
  terms.reserve(targets.size());
  for (const Eigen::Vector3d& z : targets) {
    const SurfacePoint p = closest.closest(z);
    Eigen::Vector3d normal = p.closest - z;
    if (p.distance <= on_surface) {
      const Eigen::Vector3i v = faces.empty() ? Eigen::Vector3i(tet_mesh.triangles.row(p.face))
                                              : tet_face_vertices(tet_mesh.tets, faces[p.face]);
      normal = (x.segment<3>(3 * v[1]) - x.segment<3>(3 * v[0]))
                   .cross(x.segment<3>(3 * v[2]) - x.segment<3>(3 * v[0]));
    }
    terms.push_back({p.point, z, weight, normal.normalized()});
  }
  return terms;
}

int marker_row_count(const std::vector<MarkerTerm>& terms) {
  int rows = 0;
  for (const MarkerTerm& t : terms) rows += t.row_count();
  return rows;
}

double marker_energy(const std::vector<MarkerTerm>& terms, const Tetrahedra& tets,
                     const Eigen::VectorXd& x) {
  double e = 0.0;
  for (const MarkerTerm& t : terms) {
    const Eigen::Vector3d d = material_point_position(t.point, tets, x) - t.target;
    e += 0.5 * t.weight * (t.along_normal() ? std::pow(t.normal.dot(d), 2) : d.squaredNorm());
  }
  return e;
}

Eigen::VectorXd scaled_marker_residuals(const std::vector<MarkerTerm>& terms,
                                        const Tetrahedra& tets, const Eigen::VectorXd& x) {
  Eigen::VectorXd r(marker_row_count(terms));
  Eigen::Index row = 0;
  for (const MarkerTerm& t : terms) {
    const Eigen::Vector3d d =
        std::sqrt(t.weight) * (material_point_position(t.point, tets, x) - t.target);
    if (t.along_normal()) {
      r(row++) = t.normal.dot(d);
    } else {
      r.segment<3>(row) = d;
      row += 3;
    }
  }
  return r;
}

SparseMatrixd scaled_marker_rows(const std::vector<MarkerTerm>& terms, const Tetrahedra& tets,
                                 int vertex_count) {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(12 * terms.size());
  int row = 0;
  for (const MarkerTerm& t : terms) {
    if (t.along_normal()) {
      std::vector<Eigen::Triplet<double>> three;
      append_marker_row_triplets(t.point, tets, std::sqrt(t.weight), 0, three);
      for (const Eigen::Triplet<double>& e : three)
        triplets.emplace_back(row, e.col(), t.normal[e.row()] * e.value());
    } else {
      append_marker_row_triplets(t.point, tets, std::sqrt(t.weight), row, triplets);
    }
    row += t.row_count();
  }
  SparseMatrixd rows(row, 3 * vertex_count);
  rows.setFromTriplets(triplets.begin(), triplets.end());
  return rows;
}

std::vector<double> marker_distances(const std::vector<MaterialPoint>& points,
                                     const std::vector<MarkerPair>& pairs, const Tetrahedra& tets,
                                     const Eigen::VectorXd& x) {
  std::vector<double> d;
  d.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    d.push_back((material_point_position(points[i], tets, x) - pairs[i].target).norm());
  return d;
}

}  // namespace pf
