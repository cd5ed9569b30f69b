#include "core/fit/similarity_alignment.h"

#include "core/geometry/surface_closest_point.h"
#include "core/geometry/tet_boundary.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace pf {
namespace {

// ICP iterations each start of the principal-axes initialisation gets before the best one is
// kept and run to convergence: enough to leave the basin of a wrong flip.
constexpr int kScreeningIterations = 15;

struct Moments {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

Moments point_moments(const std::vector<Eigen::Vector3d>& points) {
  Moments m;
  for (const Eigen::Vector3d& p : points) m.mean += p;
  m.mean /= static_cast<double>(points.size());
  for (const Eigen::Vector3d& p : points) m.covariance += (p - m.mean) * (p - m.mean).transpose();
  m.covariance /= static_cast<double>(points.size());
  return m;
}

// Area moments of the template's boundary surface (markers sample a surface, so its area, not
// its vertices, is what their moments estimate): the exact integrals over each triangle.
Moments surface_moments(const Mesh& mesh) {
  std::vector<Eigen::Vector3i> faces;
  if (mesh.triangles.rows() > 0) {
    for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
      faces.push_back(mesh.triangles.row(f).transpose());
    }
  } else {
    for (const TetFace& face : tet_boundary_faces(mesh.tets)) {
      faces.push_back(tet_face_vertices(mesh.tets, face));
    }
  }
  double area = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3i& f : faces) {
    const Eigen::Vector3d a = mesh.vertices.row(f(0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(f(1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(f(2)).transpose();
    const double face_area = 0.5 * (b - a).cross(c - a).norm();
    const Eigen::Vector3d sum = a + b + c;
    area += face_area;
    first += face_area / 3.0 * sum;
    second += face_area / 12.0 *
              (a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose());
  }
  if (!(area > 0.0)) {
    throw std::invalid_argument("align_template_to_markers: the template's surface has no area");
  }
  Moments m;
  m.mean = first / area;
  m.covariance = second / area - m.mean * m.mean.transpose();
  return m;
}

// The candidate starts from matching centroids, RMS radii and principal axes: each principal
// axis of the template goes to the target's axis of the same rank, with the 4 sign choices that
// make a proper rotation (the moments cannot tell the directions apart).
std::vector<SimilarityTransform> principal_axes_starts(const Moments& from, const Moments& to) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> from_axes(from.covariance);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> to_axes(to.covariance);
  const double scale = std::sqrt(to.covariance.trace() / from.covariance.trace());
  std::vector<SimilarityTransform> starts;
  for (int flips = 0; flips < 4; ++flips) {
    Eigen::Vector3d signs(flips & 1 ? -1.0 : 1.0, flips & 2 ? -1.0 : 1.0, 1.0);
    Eigen::Matrix3d rotation =
        to_axes.eigenvectors() * signs.asDiagonal() * from_axes.eigenvectors().transpose();
    if (rotation.determinant() < 0.0) {
      signs(2) = -1.0;
      rotation = to_axes.eigenvectors() * signs.asDiagonal() * from_axes.eigenvectors().transpose();
    }
    SimilarityTransform start;
    start.scale = scale;
    start.rotation = rotation;
    start.translation = to.mean - scale * (rotation * from.mean);
    starts.push_back(start);
  }
  return starts;
}

SimilarityTransform inverse(const SimilarityTransform& t) {
  SimilarityTransform inv;
  inv.scale = 1.0 / t.scale;
  inv.rotation = t.rotation.transpose();
  inv.translation = -inv.scale * (inv.rotation * t.translation);
  return inv;
}

// Similarity ICP. A similarity maps closest points to closest points (it scales all distances
// alike), so the closest point on the transformed surface to z is the image of the closest
// point on the template to T^-1 z: one search tree on the template serves every iteration.
class SimilarityIcp {
 public:
  SimilarityIcp(const Mesh& template_tets, const std::vector<MarkerPair>& landmarks,
                const std::vector<Eigen::Vector3d>& targets)
      : surface_(template_tets), landmarks_(landmarks), targets_(targets) {
    surface_.update(as_position_vector(template_tets.vertices));
  }

  struct Result {
    SimilarityTransform transform;
    double rms = 0.0;
  };

  Result run(SimilarityTransform transform, int max_iterations, double rms_change) const {
    double rms = std::numeric_limits<double>::infinity();
    for (int iteration = 0; iteration < max_iterations; ++iteration) {
      std::vector<Eigen::Vector3d> from;
      std::vector<Eigen::Vector3d> to;
      const SimilarityTransform to_template = inverse(transform);
      for (const Eigen::Vector3d& z : targets_) {
        from.push_back(surface_.closest(to_template.apply(z)).closest);
        to.push_back(z);
      }
      for (const MarkerPair& pair : landmarks_) {
        from.push_back(pair.template_point);
        to.push_back(pair.target);
      }
      transform = fit_proper_similarity(from, to);
      double squared = 0.0;
      for (std::size_t i = 0; i < from.size(); ++i) {
        squared += (transform.apply(from[i]) - to[i]).squaredNorm();
      }
      const double new_rms = std::sqrt(squared / static_cast<double>(from.size()));
      const bool converged = std::abs(rms - new_rms) <= rms_change;
      rms = new_rms;
      if (converged) break;
    }
    return {transform, rms};
  }

 private:
  SurfaceClosestPoints surface_;
  const std::vector<MarkerPair>& landmarks_;
  const std::vector<Eigen::Vector3d>& targets_;
};

std::vector<Eigen::Vector3d> landmark_side(const std::vector<MarkerPair>& landmarks, bool target) {
  std::vector<Eigen::Vector3d> points;
  for (const MarkerPair& pair : landmarks) {
    points.push_back(target ? pair.target : pair.template_point);
  }
  return points;
}

}  // namespace

SimilarityTransform align_template_to_markers(const Mesh& template_tets,
                                              const std::vector<MarkerPair>& landmarks,
                                              const std::vector<Eigen::Vector3d>& icp_targets,
                                              const SimilarityAlignmentOptions& options) {
  if (!template_tets.has_tets()) {
    throw std::invalid_argument("align_template_to_markers: the template has no tetrahedra");
  }
  const std::vector<Eigen::Vector3d> landmark_points = landmark_side(landmarks, false);
  const std::vector<Eigen::Vector3d> landmark_targets = landmark_side(landmarks, true);
  const bool from_landmarks =
      points_determine_rotation(landmark_points) && points_determine_rotation(landmark_targets);
  const bool from_markers = points_determine_rotation(icp_targets);
  if (!from_landmarks && !from_markers) {
    throw std::invalid_argument(
        "align_template_to_markers: " + std::to_string(landmarks.size()) + " landmarks and " +
        std::to_string(icp_targets.size()) +
        " ICP markers cannot fix the template's rotation: give 3 or more landmarks, or ICP "
        "markers, that are not all on one line");
  }
  const double size =
      std::sqrt(point_moments(from_markers ? icp_targets : landmark_targets).covariance.trace());
  const double rms_change = options.relative_rms_change * size;

  if (from_landmarks) {
    const SimilarityTransform landmark_fit = fit_similarity(landmark_points, landmark_targets);
    if (!options.refine_with_icp || icp_targets.empty()) return landmark_fit;
    const SimilarityIcp icp(template_tets, landmarks, icp_targets);
    return icp.run(landmark_fit, options.max_icp_iterations, rms_change).transform;
  }

  const SimilarityIcp icp(template_tets, landmarks, icp_targets);
  SimilarityIcp::Result best;
  best.rms = std::numeric_limits<double>::infinity();
  for (const SimilarityTransform& start :
       principal_axes_starts(surface_moments(template_tets), point_moments(icp_targets))) {
    const SimilarityIcp::Result screened = icp.run(start, kScreeningIterations, rms_change);
    if (screened.rms < best.rms) best = screened;
  }
  return icp.run(best.transform, options.max_icp_iterations, rms_change).transform;
}

}  // namespace pf
