#include "core/geometry/similarity_transform.h"

#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pf {

Eigen::Vector3d SimilarityTransform::apply(const Eigen::Vector3d& p) const {
  return scale * (rotation * p) + translation;
}

Vertices SimilarityTransform::apply(const Vertices& vertices) const {
  Vertices moved = (vertices * (scale * rotation).transpose()).rowwise() + translation.transpose();
  return moved;
}

namespace {

// Below this ratio of the second to the first principal variance the points lie on a line (to
// round-off and noise far below the spread), and the rotation about that line is undetermined.
constexpr double kCollinearVarianceRatio = 1e-10;
// A reflection is a genuine mirror image (not the sign ambiguity of a planar point set) when
// the flipped singular value carries this fraction of the largest.
constexpr double kReflectionSingularRatio = 1e-3;

Eigen::Vector3d centroid(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) sum += p;
  return sum / static_cast<double>(points.size());
}

// Descending principal variances (times n) about the centroid.
Eigen::Vector3d principal_variances(const std::vector<Eigen::Vector3d>& points) {
  const Eigen::Vector3d mean = centroid(points);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) covariance += (p - mean) * (p - mean).transpose();
  return Eigen::JacobiSVD<Eigen::Matrix3d>(covariance).singularValues();
}

// Coincident when the spread is round-off of the coordinates' magnitude.
bool coincident(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& variances) {
  double magnitude = 0.0;
  for (const Eigen::Vector3d& p : points) magnitude = std::max(magnitude, p.squaredNorm());
  return variances(0) == 0.0 || variances(0) <= 1e-24 * magnitude * points.size();
}

void require_spread(const std::vector<Eigen::Vector3d>& points, const char* which) {
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite()) {
      throw std::invalid_argument(std::string("fit_similarity: a '") + which +
                                  "' point is not finite");
    }
  }
  const Eigen::Vector3d variances = principal_variances(points);
  const std::string count = std::to_string(points.size());
  if (coincident(points, variances)) {
    throw std::invalid_argument("fit_similarity: the " + count + " '" + which +
                                "' points coincide: the scale and rotation are undetermined");
  }
  if (variances(1) <= kCollinearVarianceRatio * variances(0)) {
    throw std::invalid_argument("fit_similarity: the " + count + " '" + which +
                                "' points are collinear: the rotation about their line is "
                                "undetermined (need 3 or more points not on one line)");
  }
}

SimilarityTransform umeyama(const std::vector<Eigen::Vector3d>& from,
                            const std::vector<Eigen::Vector3d>& to, bool reject_reflection) {
  if (from.size() != to.size()) {
    throw std::invalid_argument("fit_similarity: " + std::to_string(from.size()) +
                                " points to map onto " + std::to_string(to.size()));
  }
  if (from.size() < 3) {
    throw std::invalid_argument("fit_similarity: " + std::to_string(from.size()) +
                                " point pairs are too few to determine a rotation (need 3 or more "
                                "points not on one line)");
  }
  const Eigen::Vector3d mean_from = centroid(from);
  const Eigen::Vector3d mean_to = centroid(to);
  require_spread(from, "from");
  require_spread(to, "to");

  const double n = static_cast<double>(from.size());
  Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();
  double variance_from = 0.0;
  for (std::size_t i = 0; i < from.size(); ++i) {
    cross += (to[i] - mean_to) * (from[i] - mean_from).transpose();
    variance_from += (from[i] - mean_from).squaredNorm();
  }
  cross /= n;
  variance_from /= n;

  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cross, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d sigma = svd.singularValues();
  Eigen::Vector3d signs = Eigen::Vector3d::Ones();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) {
    if (reject_reflection && sigma(2) > kReflectionSingularRatio * sigma(0)) {
      throw std::invalid_argument(
          "fit_similarity: the best fit of the points is a reflection, not a rotation (a "
          "mirrored scan? check the left/right or the axis orientation of the data)");
    }
    signs(2) = -1.0;
  }
  SimilarityTransform transform;
  transform.rotation = svd.matrixU() * signs.asDiagonal() * svd.matrixV().transpose();
  transform.scale = sigma.dot(signs) / variance_from;
  transform.translation = mean_to - transform.scale * (transform.rotation * mean_from);
  return transform;
}

}  // namespace

bool points_determine_rotation(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 3) return false;
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite()) return false;
  }
  const Eigen::Vector3d variances = principal_variances(points);
  return !coincident(points, variances) && variances(1) > kCollinearVarianceRatio * variances(0);
}

SimilarityTransform fit_similarity(const std::vector<Eigen::Vector3d>& from,
                                   const std::vector<Eigen::Vector3d>& to) {
  return umeyama(from, to, true);
}

SimilarityTransform fit_proper_similarity(const std::vector<Eigen::Vector3d>& from,
                                          const std::vector<Eigen::Vector3d>& to) {
  return umeyama(from, to, false);
}

}  // namespace pf
