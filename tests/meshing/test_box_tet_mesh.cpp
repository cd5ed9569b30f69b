// The structured box tet mesh: positively oriented tets filling the box exactly, and a closed,
// outward-facing boundary surface.
#include "core/fem/tet_mesh_check.h"
#include "core/meshing/box_tet_mesh.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <stdexcept>

namespace pf {
namespace {

TEST(BoxTetMesh, TetsFillTheBoxWithPositiveVolumes) {
  const Eigen::Vector3d lower(-1.0, 2.0, 0.5);
  const Eigen::Vector3d upper(3.0, 4.0, 3.5);
  const Mesh mesh = box_tet_mesh({4, 2, 3}, lower, upper);
  EXPECT_EQ(mesh.vertices.rows(), 5 * 3 * 4);
  EXPECT_EQ(mesh.tets.rows(), 6 * 4 * 2 * 3);
  EXPECT_TRUE(degenerate_or_inverted_tets(mesh.vertices, mesh.tets).empty());
  double volume = 0.0;
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t) {
    Eigen::Matrix3d edges;
    for (int e = 0; e < 3; ++e)
      edges.col(e) =
          (mesh.vertices.row(mesh.tets(t, e + 1)) - mesh.vertices.row(mesh.tets(t, 0))).transpose();
    volume += edges.determinant() / 6.0;
  }
  const double box_volume = (upper - lower).prod();
  EXPECT_NEAR(volume, box_volume, 1e-12 * box_volume);
  // Divergence theorem: the outward boundary encloses the same volume.
  double enclosed = 0.0;
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2)).transpose();
    enclosed += a.dot(b.cross(c)) / 6.0;
  }
  EXPECT_NEAR(enclosed, box_volume, 1e-12 * box_volume);
  EXPECT_EQ(mesh.triangles.rows(), 4 * (4 * 2 + 2 * 3 + 4 * 3));
}

TEST(BoxTetMesh, RejectsEmptyBoxes) {
  EXPECT_THROW(box_tet_mesh({0, 1, 1}, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()),
               std::invalid_argument);
  EXPECT_THROW(box_tet_mesh({1, 1, 1}, Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones()),
               std::invalid_argument);
}

}  // namespace
}  // namespace pf
