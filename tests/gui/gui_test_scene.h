#pragma once
// Synthetic scans and meshes for the GUI tests, and checks of rendered pixels.
#include "core/types/mesh.h"
#include "core/types/volume.h"

#include <QColor>
#include <QImage>

namespace pf::test {

// 60 x 50 x 40 voxels of 1 x 1.2 x 2 mm stored L, S, A (like the demo scan), with a smooth
// gradient and a bright ball at the centre.
Volume synthetic_lsa_volume();

// A closed UV sphere (LPS mm).
Mesh sphere_mesh(const Eigen::Vector3d& centre, double radius);

// The fraction of pixels brighter than black, and the number of distinct grey levels.
struct ImageContent {
  double lit_fraction = 0;
  int grey_levels = 0;
};
ImageContent image_content(const QImage& image);

// Pixels within `tolerance` (per channel) of `color`.
int pixels_of_color(const QImage& image, const QColor& color, int tolerance = 40);

}  // namespace pf::test
