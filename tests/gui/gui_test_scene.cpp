#include "tests/gui/gui_test_scene.h"

#include <cmath>
#include <cstdlib>
#include <set>

namespace pf::test {

Volume synthetic_lsa_volume() {
  Volume volume;
  volume.size = {60, 50, 40};
  Eigen::Matrix3d direction;
  direction << 1, 0, 0,  //
      0, 0, -1,          //
      0, 1, 0;
  volume.voxel_to_lps =
      voxel_to_lps_matrix(Eigen::Vector3d(-30, 35, -25), Eigen::Vector3d(1.0, 1.2, 2.0), direction);
  volume.voxels.resize(60 * 50 * 40);
  const Eigen::Vector3d centre(29.5, 24.5, 19.5);
  for (int k = 0; k < 40; ++k)
    for (int j = 0; j < 50; ++j)
      for (int i = 0; i < 60; ++i) {
        const double r = (Eigen::Vector3d(i, j, k) - centre).norm();
        volume.voxels[volume.linear_index(i, j, k)] =
            static_cast<float>(100 + 2 * i + j + k + (r < 8 ? 300 : 0));
      }
  volume.source = "synthetic";
  return volume;
}

Mesh sphere_mesh(const Eigen::Vector3d& centre, double radius) {
  const int rings = 16, segments = 24;
  Mesh mesh;
  mesh.vertices.resize(2 + (rings - 1) * segments, 3);
  mesh.vertices.row(0) = (centre + Eigen::Vector3d(0, 0, radius)).transpose();
  mesh.vertices.row(1) = (centre - Eigen::Vector3d(0, 0, radius)).transpose();
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double theta = M_PI * r / rings, phi = 2 * M_PI * s / segments;
      const Eigen::Vector3d p(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      mesh.vertices.row(2 + (r - 1) * segments + s) = (centre + radius * p).transpose();
    }
  const auto ring_vertex = [&](int r, int s) { return 2 + (r - 1) * segments + (s % segments); };
  std::vector<Eigen::Vector3i> triangles;
  for (int s = 0; s < segments; ++s) {
    triangles.emplace_back(0, ring_vertex(1, s), ring_vertex(1, s + 1));
    triangles.emplace_back(1, ring_vertex(rings - 1, s + 1), ring_vertex(rings - 1, s));
    for (int r = 1; r < rings - 1; ++r) {
      triangles.emplace_back(ring_vertex(r, s), ring_vertex(r + 1, s), ring_vertex(r + 1, s + 1));
      triangles.emplace_back(ring_vertex(r, s), ring_vertex(r + 1, s + 1), ring_vertex(r, s + 1));
    }
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    mesh.triangles.row(static_cast<Eigen::Index>(t)) = triangles[t].transpose();
  return mesh;
}

ImageContent image_content(const QImage& image) {
  ImageContent content;
  std::set<int> greys;
  long lit = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const int grey = qGray(image.pixel(x, y));
      if (grey > 8) ++lit;
      greys.insert(grey);
    }
  content.lit_fraction = double(lit) / std::max(1, image.width() * image.height());
  content.grey_levels = static_cast<int>(greys.size());
  return content;
}

int pixels_of_color(const QImage& image, const QColor& color, int tolerance) {
  int count = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QRgb p = image.pixel(x, y);
      if (std::abs(qRed(p) - color.red()) <= tolerance &&
          std::abs(qGreen(p) - color.green()) <= tolerance &&
          std::abs(qBlue(p) - color.blue()) <= tolerance)
        ++count;
    }
  return count;
}

}  // namespace pf::test
