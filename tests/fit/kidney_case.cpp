#include "kidney_case.h"

#include "core/meshing/tet_mesher.h"
#include "tests/support/test_surfaces.h"

#include <Eigen/Geometry>

#include <cmath>
#include <string>

namespace pf::test {

Eigen::Vector3d kidney_map(const Eigen::Vector3d& p) {
  Eigen::Vector3d q(2.2 * p.x(), 1.3 * p.y(), 0.9 * p.z());
  const double dent = 9.0 * std::exp(-(q.x() * q.x() + q.z() * q.z()) / (14.0 * 14.0));
  q.y() -= dent * 0.5 * (1.0 + std::tanh(q.y() / 6.0));
  const double bend_radius = 70.0;
  const double theta = q.x() / bend_radius;
  const double r = bend_radius - q.y();
  const Eigen::Vector3d bent(r * std::sin(theta), bend_radius - r * std::cos(theta), q.z());
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(35.0 * M_PI / 180.0, Eigen::Vector3d(1, -2, 0.5).normalized())
          .toRotationMatrix();
  return turn * bent + Eigen::Vector3d(120, -40, 60);
}

std::vector<MarkerPair> extreme_landmarks(const Vertices& surface, const PointMap& truth) {
  std::vector<MarkerPair> landmarks;
  const std::vector<Eigen::Vector3d> directions = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                                   {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  for (const Eigen::Vector3d& d : directions) {
    Eigen::Index best = 0;
    (surface * d).maxCoeff(&best);
    const Eigen::Vector3d p = surface.row(best).transpose();
    landmarks.push_back({"landmark " + std::to_string(landmarks.size() + 1), p, truth(p)});
  }
  return landmarks;
}

KidneyCase kidney_case(int levels, double max_volume, int icp_markers, unsigned seed,
                       double scale) {
  KidneyCase c;
  const Mesh sphere = test::icosphere(levels, 25.0 * scale);
  TetMeshOptions options;
  options.max_volume = max_volume;
  c.template_mesh = tetrahedralize_surface(sphere.vertices, sphere.triangles, options);
  // The return type is spelled out: deduced, it would be an Eigen expression that refers to
  // kidney_map's temporary result after the lambda returns.
  c.map = [scale](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    return scale * kidney_map(p / scale);
  };
  c.truth = mapped_mesh(c.template_mesh, c.map);
  c.input.tet_mesh = c.template_mesh;
  c.input.landmarks = extreme_landmarks(sphere.vertices, c.map);
  c.input.icp_targets = surface_samples(c.truth, icp_markers, seed);
  return c;
}

}  // namespace pf::test
