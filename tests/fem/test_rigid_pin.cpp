// The 3-2-1 pin of an un-attached object: six coordinates on three distinct vertices (3, 2 and
// 1) that no rigid motion leaves unchanged, so pinning them removes exactly the six rigid modes
// (the Nullspace Lemma's psi_i) and nothing of the shape.
#include "core/fem/rigid_pin.h"

#include "core/meshing/box_tet_mesh.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace pf {
namespace {

// The six rigid modes of the vertices: translations e_i and infinitesimal rotations e_i x x_v.
Eigen::MatrixXd rigid_modes(const Vertices& v) {
  Eigen::MatrixXd modes = Eigen::MatrixXd::Zero(3 * v.rows(), 6);
  for (Eigen::Index k = 0; k < v.rows(); ++k)
    for (int i = 0; i < 3; ++i) {
      modes(3 * k + i, i) = 1.0;
      modes.block<3, 1>(3 * k, 3 + i) =
          Eigen::Vector3d::Unit(i).cross(Eigen::Vector3d(v.row(k).transpose()));
    }
  return modes;
}

void expect_pin_removes_rigid_modes(const Vertices& vertices) {
  const std::vector<int> pinned = three_two_one_pinned_coordinates(vertices);
  ASSERT_EQ(pinned.size(), 6u);
  EXPECT_TRUE(std::is_sorted(pinned.begin(), pinned.end()));
  std::map<int, int> per_vertex;
  for (const int c : pinned) ++per_vertex[c / 3];
  ASSERT_EQ(per_vertex.size(), 3u);
  std::vector<int> counts;
  for (const auto& [vertex, count] : per_vertex) counts.push_back(count);
  std::sort(counts.begin(), counts.end());
  EXPECT_EQ(counts, (std::vector<int>{1, 2, 3}));
  // The pinned rows of the rigid modes are invertible: a rigid motion that keeps the pinned
  // coordinates is none.
  const Eigen::MatrixXd modes = rigid_modes(vertices);
  Eigen::Matrix<double, 6, 6> rows;
  for (int r = 0; r < 6; ++r) rows.row(r) = modes.row(pinned[r]);
  const double scale = vertices.cwiseAbs().maxCoeff();
  EXPECT_GT(std::abs(rows.determinant()), 1e-6 * std::pow(scale, 3));
}

TEST(RigidPin, RemovesTheSixRigidModesOfABox) {
  expect_pin_removes_rigid_modes(box_tet_mesh({3, 2, 2}, {0, 0, 0}, {60, 30, 20}).vertices);
}

TEST(RigidPin, RemovesThemForAnyPoseOfTheBox) {
  Vertices v = box_tet_mesh({2, 2, 2}, {-10, -10, -10}, {10, 10, 10}).vertices;
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, 1, 0.2).normalized()).toRotationMatrix();
  v = (v * r.transpose()).rowwise() + Eigen::RowVector3d(100, -50, 30);
  expect_pin_removes_rigid_modes(v);
}

TEST(RigidPin, RefusesTooFewOrCollinearVertices) {
  Vertices two(2, 3);
  two << 0, 0, 0, 1, 0, 0;
  EXPECT_THROW(three_two_one_pinned_coordinates(two), std::invalid_argument);
  Vertices line(4, 3);
  line << 0, 0, 0, 1, 1, 1, 2, 2, 2, 5, 5, 5;
  EXPECT_THROW(three_two_one_pinned_coordinates(line), std::invalid_argument);
}

}  // namespace
}  // namespace pf
