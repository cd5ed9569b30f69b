#pragma once
// A similarity transform p -> scale * rotation * p + translation and its least-squares fit to
// point correspondences (Umeyama 1991): the initial alignment of a template to a scan.
#include "core/types/mesh.h"

#include <Eigen/Core>

#include <vector>

namespace pf {

struct SimilarityTransform {
  double scale = 1.0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d apply(const Eigen::Vector3d& p) const;
  Vertices apply(const Vertices& vertices) const;
};

// The similarity minimising sum_i |T(from_i) - to_i|^2, with det rotation = +1. Throws
// std::invalid_argument for fewer than 3 points, different counts, non-finite points, points
// that are coincident or collinear (the rotation is undetermined), and when the best fit is a
// reflection (a mirrored scan).
SimilarityTransform fit_similarity(const std::vector<Eigen::Vector3d>& from,
                                   const std::vector<Eigen::Vector3d>& to);

// Whether the points fix a rotation: 3 or more, finite, and not all on one line (to round-off).
bool points_determine_rotation(const std::vector<Eigen::Vector3d>& points);

// The same, but a reflection is replaced by the best proper rotation instead of being an error:
// for the intermediate steps of ICP, whose correspondences can be poor before they converge.
SimilarityTransform fit_proper_similarity(const std::vector<Eigen::Vector3d>& from,
                                          const std::vector<Eigen::Vector3d>& to);

}  // namespace pf
