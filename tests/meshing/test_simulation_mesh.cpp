// Tets fit for simulation from any closed surface (issue 15): every battery shape gets a min
// dihedral angle of at least 5 degrees, a good mesh is kept as TetGen made it, and the given
// surface rides on the tets: exactly itself at rest, moved by the tets' deformation otherwise.
#include "core/geometry/embedded_surface.h"
#include "core/geometry/mesh_topology.h"
#include "core/geometry/tet_quality.h"
#include "core/meshing/isotropic_remesh.h"
#include "core/meshing/simulation_mesh.h"
#include "core/meshing/tet_mesher.h"
#include "tests/support/battery_shapes.h"
#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pf {
namespace {

using test::BatteryShape;

Mesh moved_affinely(const Vertices& vertices) {
  Eigen::Matrix3d A;
  A << 1.2, 0.15, -0.1,  //
      0.05, 0.9, 0.25,   //
      -0.2, 0.1, 1.4;
  const Eigen::Vector3d b(-3, 8.5, 11);
  Mesh moved;
  moved.vertices = ((vertices * A.transpose()).rowwise() + b.transpose()).eval();
  return moved;
}

TEST(SimulationMesh, EveryBatteryShapeGetsTetsOfAtLeastFiveDegrees) {
  for (const BatteryShape& shape : test::meshing_battery(false)) {
    SCOPED_TRACE(shape.name);
    const SimulationMesh mesh = simulation_mesh(shape.surface);
    const TetQuality quality = tet_quality(mesh.tets.vertices, mesh.tets.tets);
    EXPECT_GE(quality.min_dihedral_degrees, 5.0) << mesh.report.describe();
    EXPECT_EQ(mesh.report.min_dihedral, quality.min_dihedral_degrees);
    EXPECT_EQ(quality.inverted, 0);
    // A remeshed surface lies on the given one: the volume stays within a few per cent.
    const double enclosed = enclosed_volume(shape.surface.vertices, shape.surface.triangles);
    EXPECT_NEAR(quality.total_volume, enclosed, 0.04 * enclosed);
    // The carried surface is the given one, bit for bit, at rest.
    const Mesh at_rest = deformed_surface(mesh.surface, mesh.tets, mesh.tets.vertices);
    EXPECT_TRUE(at_rest.vertices == shape.surface.vertices);
    EXPECT_TRUE(at_rest.triangles == shape.surface.triangles);
  }
}

TEST(SimulationMesh, ASliverCapsuleIsRemeshedAndTheReportSaysWhy) {
  const Mesh capsule = test::lat_long_capsule(4.0, 12.0, 24, 8);
  const SimulationMesh mesh = simulation_mesh(capsule);
  const MeshingReport& report = mesh.report;
  ASSERT_TRUE(report.remeshed);
  EXPECT_LT(report.given_min_dihedral, 5.0);
  EXPECT_GE(report.min_dihedral, 5.0);
  EXPECT_GE(report.tries, 1);
  EXPECT_GT(report.edge_length_mm, 0.0);
  // The capsule is 8 mm across: the ray through it from most vertices.
  EXPECT_NEAR(report.thinnest_mm, 8.0, 0.8);
  const std::string text = report.describe();
  EXPECT_NE(text.find("remeshed the surface"), std::string::npos) << text;
  EXPECT_NE(text.find("< 5"), std::string::npos) << text;

  // --keep-surface: TetGen's slivers as they are.
  SimulationMeshOptions keep;
  keep.keep_surface = true;
  const SimulationMesh kept = simulation_mesh(capsule, keep);
  EXPECT_FALSE(kept.report.remeshed);
  EXPECT_EQ(kept.report.min_dihedral, report.given_min_dihedral);
}

TEST(SimulationMesh, AGoodMeshIsKeptAsTetGenMadeIt) {
  const Mesh sphere = test::icosphere(3, 20.0);
  const SimulationMesh mesh = simulation_mesh(sphere);
  EXPECT_FALSE(mesh.report.remeshed);
  EXPECT_EQ(mesh.report.tries, 0);
  EXPECT_EQ(mesh.report.edge_length_mm, 0.0);
  EXPECT_EQ(mesh.report.describe().rfind("kept the surface", 0), 0u) << mesh.report.describe();
  const Mesh tetgen = tetrahedralize_surface(sphere.vertices, sphere.triangles);
  EXPECT_TRUE(mesh.tets.vertices == tetgen.vertices);
  EXPECT_TRUE(mesh.tets.tets == tetgen.tets);
  EXPECT_TRUE(mesh.tets.triangles == sphere.triangles);
  // Every surface vertex is the tet vertex of the same number.
  for (int v = 0; v < static_cast<int>(sphere.vertices.rows()); ++v) {
    ASSERT_EQ(mesh.surface.tet_vertices[v], v);
  }
}

TEST(SimulationMesh, TheThinnestSheetDecidesTheEdgeLength) {
  // One remeshing forced (a bound no mesh reaches, one try) shows the edge length chosen:
  // 30 x 20 mm sheets of ~1 000 vertices ask for 1.18 mm edges by their vertex count; a 2 mm
  // sheet allows 1.6 mm, a 1.2 mm one only 0.96 mm.
  SimulationMeshOptions forced;
  forced.min_dihedral_degrees = 60.0;
  forced.max_tries = 1;
  for (const double half_thickness : {1.0, 0.6}) {
    SCOPED_TRACE(half_thickness);
    const Mesh sheet = test::sdf_rounded_box({15.0, 10.0, half_thickness}, 0.9 * half_thickness, 3);
    const SimulationMesh mesh = simulation_mesh(sheet, forced);
    ASSERT_TRUE(mesh.report.remeshed);
    EXPECT_EQ(mesh.report.tries, 1);
    EXPECT_NEAR(mesh.report.thinnest_mm, 2.0 * half_thickness, 0.2 * half_thickness);
    const double by_count =
        edge_length_for_vertex_count(surface_area(sheet.vertices, sheet.triangles), 1000);
    EXPECT_DOUBLE_EQ(mesh.report.edge_length_mm, std::min(by_count, 0.8 * mesh.report.thinnest_mm));
    if (half_thickness < 0.7) {
      EXPECT_LT(0.8 * mesh.report.thinnest_mm, by_count);
    }
  }
}

TEST(SimulationMesh, TheCarriedSurfaceFollowsAnAffineDeformationOfTheTets) {
  const Mesh capsule = test::lat_long_capsule(4.0, 12.0, 24, 8);
  const SimulationMesh mesh = simulation_mesh(capsule);
  ASSERT_TRUE(mesh.report.remeshed);
  // The remeshed surface cuts corners of the lat-long one: some given vertices lie outside the
  // tets and are carried by their offset.
  long outside = 0;
  for (Eigen::Index v = 0; v < mesh.surface.offsets.rows(); ++v) {
    outside += mesh.surface.offsets.row(v).isZero() ? 0 : 1;
  }
  ASSERT_GT(outside, 0);
  EXPECT_GT(mesh.surface.max_snap_distance, 0.0);

  const Mesh moved =
      deformed_surface(mesh.surface, mesh.tets, moved_affinely(mesh.tets.vertices).vertices);
  const Vertices expected = moved_affinely(capsule.vertices).vertices;
  EXPECT_LT((moved.vertices - expected).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_TRUE(moved.triangles == capsule.triangles);
}

TEST(SimulationMesh, VerticesWhoseTetsDidNotMoveStayBitForBit) {
  const Mesh capsule = test::lat_long_capsule(4.0, 12.0, 24, 8);
  const SimulationMesh mesh = simulation_mesh(capsule);
  ASSERT_TRUE(mesh.report.remeshed);
  // Only the upper end of the tets moves (a local step such as the overlap removal).
  Vertices x = mesh.tets.vertices;
  for (Eigen::Index v = 0; v < x.rows(); ++v) {
    if (x(v, 2) > 6.0) x(v, 0) += 0.5;
  }
  const Mesh moved = deformed_surface(mesh.surface, mesh.tets, x);
  long unmoved = 0, changed = 0;
  for (Eigen::Index v = 0; v < capsule.vertices.rows(); ++v) {
    if (capsule.vertices(v, 2) < 0.0) {
      ++unmoved;
      EXPECT_TRUE(moved.vertices.row(v) == capsule.vertices.row(v)) << "vertex " << v;
    } else if (capsule.vertices(v, 2) > 8.0) {
      changed += moved.vertices(v, 0) != capsule.vertices(v, 0) ? 1 : 0;
    }
  }
  EXPECT_GT(unmoved, 100);
  EXPECT_GT(changed, 10);
}

TEST(SimulationMesh, AGoodTetMeshIsKeptAndABadOneGetsARemeshedBoundary) {
  const Mesh capsule = test::lat_long_capsule(4.0, 12.0, 24, 8);
  const Mesh slivers = tetrahedralize_surface(capsule.vertices, capsule.triangles);
  ASSERT_LT(tet_quality(slivers.vertices, slivers.tets).min_dihedral_degrees, 5.0);

  const SimulationMesh redone = simulation_mesh_of_tets(slivers);
  EXPECT_TRUE(redone.report.remeshed);
  EXPECT_GE(redone.report.min_dihedral, 5.0) << redone.report.describe();
  EXPECT_TRUE(redone.surface.surface.vertices == capsule.vertices);
  EXPECT_TRUE(deformed_surface(redone.surface, redone.tets, redone.tets.vertices).vertices ==
              capsule.vertices);

  const Mesh sphere = test::icosphere(2, 10.0);
  const Mesh good = tetrahedralize_surface(sphere.vertices, sphere.triangles);
  const SimulationMesh kept = simulation_mesh_of_tets(good);
  EXPECT_FALSE(kept.report.remeshed);
  EXPECT_TRUE(kept.tets.tets == good.tets);
  EXPECT_TRUE(kept.surface.surface.vertices == sphere.vertices);
}

TEST(SimulationMesh, AnOpenSurfaceIsRefusedSayingWhy) {
  Mesh open = test::lat_long_capsule(4.0, 12.0, 24, 8);
  open.triangles.conservativeResize(open.triangles.rows() - 3, 3);
  try {
    simulation_mesh(open);
    FAIL() << "an open surface was meshed";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("boundary edges (holes)"), std::string::npos) << e.what();
  }
  Mesh flat = test::icosphere(1, 5.0);
  flat.vertices.col(2).setZero();
  EXPECT_THROW(simulation_mesh(flat), std::invalid_argument);
}

}  // namespace
}  // namespace pf
