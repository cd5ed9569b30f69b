#include "viewers/mesh_coloring.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pf {

MeshColoring mesh_coloring(const QString& title, Eigen::VectorXd values, bool per_triangle) {
  MeshColoring coloring;
  coloring.title = title;
  coloring.per_triangle = per_triangle;
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    low = std::min(low, v);
    high = std::max(high, v);
  }
  if (!(low <= high)) low = high = 0.0;
  if (high - low < 1e-12 * std::max(1.0, std::abs(high))) {
    low -= 0.5;
    high += 0.5;
  }
  coloring.minimum = low;
  coloring.maximum = high;
  coloring.values = std::move(values);
  return coloring;
}

}  // namespace pf
