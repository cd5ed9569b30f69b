// The bundled demo case must be what the app and the engine expect: a real scan and one closed,
// manifold brain shell with good triangles lying over that scan's brain.
#include "core/geometry/mesh_topology.h"
#include "core/geometry/surface_check.h"
#include "core/geometry/tet_quality.h"
#include "core/imaging/binary_mask.h"
#include "core/meshing/tet_mesher.h"
#include "io/mesh/mesh_io.h"
#include "io/volume/volume_reader.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

const std::string demo_dir = std::string(PLASTICFIT_SOURCE_DIR) + "/resources/demo/";

double smallest_angle_degrees(const pf::Mesh& mesh, Eigen::Index t) {
  double smallest = 180;
  for (int c = 0; c < 3; ++c) {
    const Eigen::Vector3d p = mesh.vertices.row(mesh.triangles(t, c));
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, (c + 1) % 3)).transpose() - p;
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, (c + 2) % 3)).transpose() - p;
    smallest = std::min(smallest, std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / M_PI);
  }
  return smallest;
}

TEST(DemoTemplate, IsOneClosedManifoldGenusZeroShellOfAFewThousandGoodTriangles) {
  const pf::Mesh mesh = pf::read_mesh(demo_dir + "brain_template.obj");
  const auto topology = pf::analyze_surface(mesh.vertices, mesh.triangles);
  ASSERT_TRUE(topology.closed_manifold()) << topology.describe();
  EXPECT_EQ(topology.components, 1);
  EXPECT_EQ(topology.euler_characteristic, 2) << "holes and ventricles must be filled";
  EXPECT_EQ(topology.unused_vertices, 0);
  EXPECT_GE(mesh.vertices.rows(), 2000);
  EXPECT_LE(mesh.vertices.rows(), 6000);
  EXPECT_GT(pf::enclosed_volume(mesh.vertices, mesh.triangles), 0) << "triangles must face out";

  std::vector<double> angles(mesh.triangles.rows());
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    angles[t] = smallest_angle_degrees(mesh, t);
  std::sort(angles.begin(), angles.end());
  EXPECT_GT(angles.front(), 5.0) << "no sliver triangles";
  EXPECT_GT(angles[angles.size() / 100], 15.0)
      << "99% of triangles have all angles above 15 degrees";
}

TEST(DemoTemplate, TetGenMeshesItKeepingTheSurface) {
  const pf::Mesh surface = pf::read_mesh(demo_dir + "brain_template.obj");
  ASSERT_NO_THROW(pf::check_surface_for_meshing(surface.vertices, surface.triangles));
  const pf::Mesh tets = pf::tetrahedralize_surface(surface.vertices, surface.triangles);
  EXPECT_TRUE(tets.vertices.topRows(surface.vertices.rows()) == surface.vertices);
  EXPECT_TRUE(tets.triangles == surface.triangles);
  const pf::TetQuality quality = pf::tet_quality(tets.vertices, tets.tets);
  EXPECT_EQ(quality.inverted, 0);
  EXPECT_GT(quality.min_dihedral_degrees, 8.0) << "no slivers: the surface is remeshed";
  EXPECT_NEAR(quality.total_volume, pf::enclosed_volume(surface.vertices, surface.triangles),
              1e-9 * quality.total_volume);
}

TEST(DemoTemplate, LiesOverTheSubjectsBrainInTheDemoScan) {
  const pf::Mesh mesh = pf::read_mesh(demo_dir + "brain_template.obj");
  const pf::Volume scan = pf::read_volume(demo_dir + "scan.nii.gz");
  const pf::Volume brain = pf::read_volume(std::string(PLASTICFIT_TEST_DATA) +
                                           "/volumes/kmeans-t1/KmeansTest_T1RawSkullStrip.nii.gz");
  ASSERT_TRUE(brain.voxel_to_lps.isApprox(scan.voxel_to_lps, 1e-9)) << "same subject, same grid";

  // Every template vertex lies inside the scan's field of view.
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
    const Eigen::Vector3d ijk = scan.voxel_of_lps(mesh.vertices.row(v).transpose());
    for (int axis = 0; axis < 3; ++axis) {
      ASSERT_GE(ijk[axis], -0.5) << "vertex " << v;
      ASSERT_LE(ijk[axis], scan.size[axis] - 0.5) << "vertex " << v;
    }
  }
  // It was placed by the brain mask's centroid and volume: check both independently.
  const pf::BinaryMask mask =
      pf::fill_cavities(pf::largest_component(pf::threshold_above(brain, 0)));
  const double mask_volume = mask.count() * mask.voxel_volume();
  EXPECT_NEAR(pf::enclosed_volume(mesh.vertices, mesh.triangles) / mask_volume, 1.0, 0.05);
  const Eigen::Vector3d mesh_centre = mesh.vertices.colwise().mean();
  EXPECT_LT((mesh_centre - mask.centroid_lps()).norm(), 10.0);
}

}  // namespace
