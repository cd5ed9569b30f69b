#include "core/fem/rigid_pin.h"

#include <Eigen/Dense>

#include <algorithm>
#include <stdexcept>

namespace pf {

std::vector<int> three_two_one_pinned_coordinates(const Vertices& vertices) {
  const Eigen::Index n = vertices.rows();
  if (n < 3) throw std::invalid_argument("3-2-1 pin: need at least three vertices");
  Eigen::Index a = 0;
  vertices.col(0).minCoeff(&a);
  Eigen::Index b = 0;
  (vertices.rowwise() - vertices.row(a)).rowwise().squaredNorm().maxCoeff(&b);
  const Eigen::Vector3d ab = (vertices.row(b) - vertices.row(a)).transpose();
  Eigen::Index c = 0;
  double farthest = -1.0;
  for (Eigen::Index v = 0; v < n; ++v) {
    const double d = ab.cross((vertices.row(v) - vertices.row(a)).transpose()).squaredNorm();
    if (d > farthest) {
      farthest = d;
      c = v;
    }
  }
  const Eigen::Vector3d normal = ab.cross((vertices.row(c) - vertices.row(a)).transpose());
  if (!(normal.norm() > 1e-9 * ab.squaredNorm())) {
    throw std::invalid_argument("3-2-1 pin: the vertices are collinear");
  }
  // b keeps its coordinate along ab's dominant axis free (it may slide along the line),
  // c keeps all but the dominant axis of the plane's normal free.
  Eigen::Index along = 0;
  ab.cwiseAbs().maxCoeff(&along);
  Eigen::Index across = 0;
  normal.cwiseAbs().maxCoeff(&across);
  std::vector<int> pinned;
  for (int i = 0; i < 3; ++i) pinned.push_back(static_cast<int>(3 * a + i));
  for (int i = 0; i < 3; ++i)
    if (i != along) pinned.push_back(static_cast<int>(3 * b + i));
  pinned.push_back(static_cast<int>(3 * c + across));
  std::sort(pinned.begin(), pinned.end());
  return pinned;
}

}  // namespace pf
