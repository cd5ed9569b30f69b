#include "tests/support/stretched_box.h"

#include "io/markers/marker_io.h"
#include "io/mesh/mesh_io.h"
#include "tests/support/test_files.h"
#include "tests/support/test_surfaces.h"

#include <string>

namespace pf::test {

Eigen::Vector3d StretchedBox::target(const Eigen::Vector3d& p) const {
  return {x0 + stretch * (p.x() - x0), p.y(), p.z()};
}

Mesh StretchedBox::surface(double spacing) const {
  const Eigen::Vector3d size(length, 10, 10);
  Mesh box = box_surface(size, (size / spacing).array().round().cast<int>());
  box.vertices.col(0).array() += x0;
  return box;
}

MarkerSet StretchedBox::markers(int sections) const {
  MarkerSet markers;
  for (const double x : {x0, x0 + length}) {
    for (const double y : {2.5, 7.5}) {
      for (const double z : {2.5, 7.5}) {
        const Eigen::Vector3d p(x, y, z);
        markers.attachments.push_back(
            {"end " + std::to_string(markers.attachments.size() + 1), p, target(p), false});
      }
    }
  }
  for (int i = 1; i <= sections; ++i) {
    const double x = x0 + stretch * length * i / (sections + 1.0);
    for (const double t : {3.0, 7.0}) {
      for (const Eigen::Vector3d& p : {Eigen::Vector3d(x, 0, t), Eigen::Vector3d(x, 10, t),
                                       Eigen::Vector3d(x, t, 0), Eigen::Vector3d(x, t, 10)}) {
        markers.icp.push_back({"icp " + std::to_string(markers.icp.size() + 1), p, false});
      }
    }
  }
  return markers;
}

double StretchedBox::mean_error(const Mesh& result, const Mesh& rest) const {
  double sum = 0.0;
  for (Eigen::Index v = 0; v < rest.vertices.rows(); ++v) {
    sum += (result.vertices.row(v).transpose() - target(rest.vertices.row(v).transpose())).norm();
  }
  return sum / static_cast<double>(rest.vertices.rows());
}

void StretchedBox::write_case(const std::filesystem::path& dir, double spacing, int sections,
                              int max_iterations_per_stage) const {
  std::filesystem::create_directories(dir);
  write_mesh((dir / "template.obj").string(), surface(spacing));
  const MarkerSet set = markers(sections);
  write_pair_csv((dir / "attachments.csv").string(), set.attachments);
  write_point_csv((dir / "icp.csv").string(), set.icp);
  if (max_iterations_per_stage > 0) {
    write_text(dir / "plasticfit.json", "{\"max_iterations_per_stage\": " +
                                            std::to_string(max_iterations_per_stage) + "}\n");
  }
}

}  // namespace pf::test
