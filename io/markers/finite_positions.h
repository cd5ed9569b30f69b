#pragma once
// Writers refuse NaN or infinite positions before touching the file: no format here can
// store them so that they read back (JSON has no NaN; our readers reject them).
#include "core/types/markers.h"
#include "io/file_error.h"

#include <string>
#include <vector>

namespace pf {

inline void require_finite(const std::string& path, const Eigen::Vector3d& position,
                           const std::string& what, std::size_t index, const std::string& label) {
  if (position.allFinite()) return;
  throw FileError(path, "cannot write " + what + " " + std::to_string(index + 1) + " ('" + label +
                            "'): a coordinate is not a finite number");
}

inline void require_finite_points(const std::string& path, const std::vector<MarkerPoint>& points,
                                  const std::string& what) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    require_finite(path, points[i].position, what, i, points[i].label);
  }
}

inline void require_finite_pairs(const std::string& path, const std::vector<MarkerPair>& pairs,
                                 const std::string& what) {
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    require_finite(path, pairs[i].template_point, what, i, pairs[i].label);
    require_finite(path, pairs[i].target, what, i, pairs[i].label);
  }
}

}  // namespace pf
