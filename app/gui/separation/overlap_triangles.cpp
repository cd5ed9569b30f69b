#include "app/gui/separation/overlap_triangles.h"

#include "core/contact/penetration_detection.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pf {

std::vector<std::vector<int>> overlapping_triangles(const SeparationInput& input,
                                                    const std::vector<Vertices>& shapes) {
  if (shapes.size() != input.muscles.size()) {
    throw std::invalid_argument("overlapping_triangles: " + std::to_string(shapes.size()) +
                                " shapes for " + std::to_string(input.muscles.size()) + " muscles");
  }
  std::vector<ClosedSurface> organs;
  for (std::size_t i = 0; i < shapes.size(); ++i)
    organs.emplace_back(shapes[i], input.muscles[i].mesh.triangles);
  for (const SeparationBone& bone : input.bones)
    organs.emplace_back(bone.surface.vertices, bone.surface.triangles);

  std::vector<std::vector<int>> overlapping(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    std::vector<int>& rows = overlapping[i];
    for (std::size_t j = 0; j < organs.size(); ++j) {
      if (j == i) continue;
      const Penetration p = penetration_into(shapes[i], input.muscles[i].mesh.triangles, organs[j]);
      rows.insert(rows.end(), p.triangles.begin(), p.triangles.end());
    }
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  }
  return overlapping;
}

}  // namespace pf
