#pragma once
// The outlines of a 2-D binary image (one slice of a mask), as a person would trace them.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace pf {

// A closed polyline in pixel coordinates (x along the row, y across rows; pixel centres at
// integers); the last point connects back to the first.
using Contour2d = std::vector<Eigen::Vector2d>;

// Every closed contour between inside (non-zero) and outside pixels, at the mid-points between
// an inside pixel and its outside neighbour (marching squares on the 0.5 level; beyond the
// image is outside). Diagonal neighbours are separate: inside is 4-connected. Contours come in
// a fixed order (by where they are first met scanning the image), each starting at its first
// point in that scan. Throws std::invalid_argument when pixels.size() != width * height.
std::vector<Contour2d> binary_contours(const std::vector<std::uint8_t>& pixels, int width,
                                       int height);

}  // namespace pf
