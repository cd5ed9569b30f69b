#include "core/geometry/mesh_topology.h"
#include "core/geometry/tet_boundary.h"
#include "core/geometry/tet_quality.h"
#include "core/meshing/tet_mesher.h"
#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

namespace pf {
namespace {

// What every tet mesh of a closed surface must satisfy, whatever the options.
void expect_valid_tet_mesh_of(const Mesh& surface, const Mesh& mesh) {
  ASSERT_GT(mesh.tets.rows(), 0);
  ASSERT_GE(mesh.vertices.rows(), surface.vertices.rows());
  // The surface's vertices come first, bit-identical and in input order.
  EXPECT_TRUE(
      (mesh.vertices.topRows(surface.vertices.rows()).array() == surface.vertices.array()).all());
  // The boundary is exactly the input triangles, same order and orientation.
  EXPECT_TRUE((mesh.triangles.array() == surface.triangles.array()).all());
  EXPECT_EQ(tet_boundary_faces(mesh.tets).size(),
            static_cast<std::size_t>(surface.triangles.rows()));
  const std::vector<TetFace> faces = boundary_face_tets(mesh);
  ASSERT_EQ(faces.size(), static_cast<std::size_t>(surface.triangles.rows()));
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Eigen::Vector3i f = tet_face_vertices(mesh.tets, faces[i]);
    const std::set<int> face_set{f[0], f[1], f[2]};
    const std::set<int> triangle{surface.triangles(i, 0), surface.triangles(i, 1),
                                 surface.triangles(i, 2)};
    EXPECT_EQ(face_set, triangle) << "triangle " << i;
  }
  // Every tet is positive and together they fill the enclosed volume.
  const TetQuality quality = tet_quality(mesh.vertices, mesh.tets);
  EXPECT_EQ(quality.inverted, 0);
  EXPECT_GT(quality.min_volume, 0.0);
  const double enclosed = enclosed_volume(surface.vertices, surface.triangles);
  EXPECT_NEAR(quality.total_volume, enclosed, 1e-12 * enclosed);
}

TEST(TetMesher, IcosphereIsFilledWithPositiveTetsKeepingTheSurface) {
  const Mesh sphere = test::icosphere(2, 40.0);  // 320 triangles, radius 40 mm
  const Mesh mesh = tetrahedralize_surface(sphere.vertices, sphere.triangles);
  expect_valid_tet_mesh_of(sphere, mesh);
  EXPECT_GT(min_dihedral_angles_degrees(mesh.vertices, mesh.tets).minCoeff(), 1.0);
}

TEST(TetMesher, BoxAndTorusAreFilledExactly) {
  const Mesh box = test::box_surface({30.0, 20.0, 10.0}, 4);
  const Mesh box_tets = tetrahedralize_surface(box.vertices, box.triangles);
  expect_valid_tet_mesh_of(box, box_tets);
  EXPECT_NEAR(tet_quality(box_tets.vertices, box_tets.tets).total_volume, 6000.0, 1e-9);

  const Mesh ring = test::torus(30.0, 10.0, 32, 12);
  expect_valid_tet_mesh_of(ring, tetrahedralize_surface(ring.vertices, ring.triangles));
}

TEST(TetMesher, MaxVolumeBoundsTheInteriorTets) {
  const Mesh sphere = test::icosphere(2, 40.0);
  const Mesh coarse = tetrahedralize_surface(sphere.vertices, sphere.triangles);
  const double coarse_max = tet_quality(coarse.vertices, coarse.tets).max_volume;

  TetMeshOptions options;
  options.max_volume = coarse_max / 8.0;
  const Mesh fine = tetrahedralize_surface(sphere.vertices, sphere.triangles, options);
  expect_valid_tet_mesh_of(sphere, fine);
  EXPECT_GT(fine.tets.rows(), 2 * coarse.tets.rows());
  const Eigen::VectorXd volumes = signed_volumes(fine.vertices, fine.tets);
  EXPECT_LT(volumes.maxCoeff(), coarse_max / 4.0);
  // Keeping the surface unsplit (-Y) stops TetGen from refining some tets at the surface; all
  // others meet the bound.
  long oversized = 0;
  for (Eigen::Index t = 0; t < fine.tets.rows(); ++t) {
    if (volumes[t] <= options.max_volume) continue;
    ++oversized;
    EXPECT_LT(fine.tets.row(t).minCoeff(), sphere.vertices.rows()) << "interior tet " << t;
  }
  EXPECT_LT(oversized, fine.tets.rows() / 20);
}

TEST(TetMesher, QualityRefinementRaisesTheWorstDihedralAngle) {
  const Mesh sphere = test::icosphere(2, 40.0);
  TetMeshOptions no_refinement;
  no_refinement.min_ratio = 0.0;
  const Mesh raw = tetrahedralize_surface(sphere.vertices, sphere.triangles, no_refinement);
  expect_valid_tet_mesh_of(sphere, raw);
  EXPECT_EQ(raw.vertices.rows(), sphere.vertices.rows());  // no Steiner points without -q/-a

  TetMeshOptions refined;
  refined.min_ratio = 1.2;
  refined.min_dihedral_degrees = 10.0;
  const Mesh good = tetrahedralize_surface(sphere.vertices, sphere.triangles, refined);
  expect_valid_tet_mesh_of(sphere, good);
  EXPECT_GT(min_dihedral_angles_degrees(good.vertices, good.tets).minCoeff(),
            min_dihedral_angles_degrees(raw.vertices, raw.tets).minCoeff());
}

TEST(TetMesher, RefusesBadOptionsWithAClearMessage) {
  const Mesh sphere = test::icosphere(1, 10.0);
  TetMeshOptions options;
  options.max_volume = -1.0;
  try {
    tetrahedralize_surface(sphere.vertices, sphere.triangles, options);
    FAIL() << "negative max volume accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("maximum tet volume"), std::string::npos) << e.what();
  }
  options = {};
  options.min_ratio = 0.5;
  EXPECT_THROW(tetrahedralize_surface(sphere.vertices, sphere.triangles, options),
               std::invalid_argument);
}

}  // namespace
}  // namespace pf
