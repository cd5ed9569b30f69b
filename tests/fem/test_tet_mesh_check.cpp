// Degenerate or inverted template tets are reported with their indices, never used silently.
#include "core/fem/elastic_model.h"
#include "core/fem/tet_mesh_check.h"
#include "core/meshing/box_tet_mesh.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace pf {
namespace {

const StableNeoHookean kMaterial = StableNeoHookean::from_youngs_modulus(1.0, 0.45);

std::string construction_error(const Vertices& vertices, const Tetrahedra& tets) {
  try {
    ElasticModel model(vertices, tets, kMaterial, "muscle.vtu");
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(TetMeshCheck, GoodBoxMeshPasses) {
  const Mesh mesh = box_tet_mesh({3, 2, 2}, Eigen::Vector3d::Zero(), Eigen::Vector3d(3, 2, 2));
  EXPECT_TRUE(degenerate_or_inverted_tets(mesh.vertices, mesh.tets).empty());
  EXPECT_NO_THROW(require_valid_tets(mesh.vertices, mesh.tets, "box"));
}

TEST(TetMeshCheck, InvertedTetIsReportedByIndex) {
  Mesh mesh = box_tet_mesh({2, 2, 2}, Eigen::Vector3d::Zero(), Eigen::Vector3d(2, 2, 2));
  mesh.tets.row(13) = mesh.tets.row(13)(Eigen::Vector4i(1, 0, 2, 3)).eval();
  EXPECT_EQ(degenerate_or_inverted_tets(mesh.vertices, mesh.tets), std::vector<int>{13});
  const std::string message = construction_error(mesh.vertices, mesh.tets);
  EXPECT_NE(message.find("muscle.vtu"), std::string::npos) << message;
  EXPECT_NE(message.find("1 of 48"), std::string::npos) << message;
  EXPECT_NE(message.find("tets 13"), std::string::npos) << message;
}

TEST(TetMeshCheck, FlatTetIsReportedByIndex) {
  Vertices vertices(5, 3);
  vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0;
  Tetrahedra tets(2, 4);
  tets << 0, 1, 2, 3, 0, 1, 4, 2;  // the second lies in the plane z = 0
  const std::string message = construction_error(vertices, tets);
  EXPECT_NE(message.find("tets 1"), std::string::npos) << message;
  EXPECT_NE(message.find("zero or negative volume"), std::string::npos) << message;
}

TEST(TetMeshCheck, OutOfRangeIndexAndEmptyMeshAreRejected) {
  Vertices vertices(4, 3);
  vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  Tetrahedra tets(1, 4);
  tets << 0, 1, 2, 7;
  EXPECT_NE(construction_error(vertices, tets).find("muscle.vtu"), std::string::npos);
  EXPECT_NE(construction_error(vertices, Tetrahedra(0, 4)).find("no tetrahedra"),
            std::string::npos);
}

}  // namespace
}  // namespace pf
