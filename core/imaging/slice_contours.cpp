#include "core/imaging/slice_contours.h"

#include <array>
#include <map>
#include <stdexcept>

namespace pf {

namespace {

// A crossed grid edge: between pixels (x, y) and (x + 1, y) when horizontal, else between
// (x, y) and (x, y + 1). Ordered by row, then column, then direction: the scan order.
struct EdgeKey {
  int y = 0, x = 0;
  bool vertical = false;
  bool operator<(const EdgeKey& o) const {
    if (y != o.y) return y < o.y;
    if (x != o.x) return x < o.x;
    return vertical < o.vertical;
  }
  Eigen::Vector2d point() const {
    return vertical ? Eigen::Vector2d(x, y + 0.5) : Eigen::Vector2d(x + 0.5, y);
  }
};

}  // namespace

std::vector<Contour2d> binary_contours(const std::vector<std::uint8_t>& pixels, int width,
                                       int height) {
  if (width < 0 || height < 0 ||
      pixels.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw std::invalid_argument("binary_contours: the pixel count is not width x height");
  const auto inside = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < width && y < height &&
           pixels[static_cast<std::size_t>(y) * width + x] != 0;
  };
  // Each crossed edge touches two cells, and each cell links it to one other crossed edge.
  std::map<EdgeKey, std::array<EdgeKey, 2>> links;
  std::map<EdgeKey, int> degree;
  const auto link = [&](const EdgeKey& a, const EdgeKey& b) {
    links[a][degree[a]++] = b;
    links[b][degree[b]++] = a;
  };
  for (int y = -1; y < height; ++y) {
    for (int x = -1; x < width; ++x) {
      // Corners c0..c3 counter-clockwise; edge m joins corner m and corner m + 1.
      const bool corner[4] = {inside(x, y), inside(x + 1, y), inside(x + 1, y + 1),
                              inside(x, y + 1)};
      const EdgeKey edge[4] = {{y, x, false}, {y, x + 1, true}, {y + 1, x, false}, {y, x, true}};
      int crossed[4], count = 0;
      for (int m = 0; m < 4; ++m)
        if (corner[m] != corner[(m + 1) % 4]) crossed[count++] = m;
      if (count == 2) {
        link(edge[crossed[0]], edge[crossed[1]]);
      } else if (count == 4) {
        // A saddle: cut off each inside corner on its own (4-connected inside).
        for (int m = 0; m < 4; ++m)
          if (corner[m]) link(edge[(m + 3) % 4], edge[m]);
      }
    }
  }
  std::vector<Contour2d> contours;
  std::map<EdgeKey, bool> visited;
  for (const auto& [start, neighbours] : links) {
    if (visited[start]) continue;
    Contour2d contour;
    EdgeKey previous = start, current = start;
    do {
      visited[current] = true;
      contour.push_back(current.point());
      const std::array<EdgeKey, 2>& next = links.at(current);
      const EdgeKey following =
          (contour.size() == 1 || !(next[0] < previous || previous < next[0])) ? next[1] : next[0];
      previous = current;
      current = following;
    } while (!visited[current]);
    contours.push_back(std::move(contour));
  }
  return contours;
}

}  // namespace pf
