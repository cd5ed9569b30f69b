#include "app/fit_job/marker_embedding.h"

#include <sstream>
#include <stdexcept>

namespace pf {

std::vector<MaterialPoint> embed_template_points(const std::vector<MarkerPair>& pairs,
                                                 const MaterialPointEmbedder& embedder,
                                                 double tolerance, const std::string& source) {
  std::vector<MaterialPoint> points;
  points.reserve(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Embedding embedding = embedder.embed(pairs[k].template_point);
    if (embedding.distance > tolerance) {
      const Eigen::Vector3d& p = pairs[k].template_point;
      std::ostringstream message;
      message << source << ": point " << k + 1;
      if (!pairs[k].label.empty()) message << " ('" << pairs[k].label << "')";
      message << ": the template point (" << p.x() << ", " << p.y() << ", " << p.z() << ") is "
              << embedding.distance << " mm outside the template mesh (tolerance " << tolerance
              << " mm)";
      throw std::invalid_argument(message.str());
    }
    points.push_back(embedding.point);
  }
  return points;
}

}  // namespace pf
