// plasticfit-cli mesh, run as a user would: an OBJ in, a VTU out, a summary or one error line.
#include "core/geometry/mesh_topology.h"
#include "core/geometry/tet_boundary.h"
#include "core/geometry/tet_quality.h"
#include "io/mesh/mesh_io.h"
#include "tests/support/battery_shapes.h"
#include "tests/support/cli_run.h"
#include "tests/support/obj_text.h"
#include "tests/support/test_files.h"
#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace pf {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using test::run_cli;
using test::test_folder;
using test::write_obj_text;

TEST(MeshCommand, WritesATetMeshThatKeepsTheSurface) {
  const Mesh sphere = test::icosphere(2, 30.0);
  const fs::path input = write_obj_text(test_folder() / "sphere.obj", sphere);
  const fs::path output = test_folder() / "sphere.vtu";
  fs::remove(output);
  const CliRun run = run_cli(
      {"mesh", input.string(), "-o", output.string(), "--max-volume", "500", "--min-ratio", "1.4"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("162 on the surface"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("min dihedral angle"), std::string::npos) << run.out;

  const Mesh mesh = read_mesh(output.string());
  ASSERT_GT(mesh.tets.rows(), 0);
  ASSERT_GE(mesh.vertices.rows(), sphere.vertices.rows());
  // OBJ and VTU both hold doubles: the surface vertices come back in order, to round-off.
  EXPECT_LT((mesh.vertices.topRows(sphere.vertices.rows()) - sphere.vertices).cwiseAbs().maxCoeff(),
            1e-12);
  const TetQuality quality = tet_quality(mesh.vertices, mesh.tets);
  EXPECT_EQ(quality.inverted, 0);
  const double enclosed = enclosed_volume(sphere.vertices, sphere.triangles);
  EXPECT_NEAR(quality.total_volume, enclosed, 1e-9 * enclosed);
  EXPECT_EQ(tet_boundary_faces(mesh.tets).size(),
            static_cast<std::size_t>(sphere.triangles.rows()));
  EXPECT_NE(run.out.find(std::to_string(mesh.tets.rows()) + " tets"), std::string::npos) << run.out;
}

TEST(MeshCommand, RemeshesASliverSurfaceSayingWhyUnlessToldToKeepIt) {
  const Mesh capsule = test::lat_long_capsule(4.0, 12.0, 24, 8);
  const fs::path input = write_obj_text(test_folder() / "capsule.obj", capsule);
  const fs::path output = test_folder() / "capsule.vtu";
  const CliRun run = run_cli({"mesh", input.string(), "-o", output.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find(input.string() + ": remeshed the surface (TetGen's tets of it had a min "
                                          "dihedral angle of "),
            std::string::npos)
      << run.out;
  const Mesh remeshed = read_mesh(output.string());
  EXPECT_GE(tet_quality(remeshed.vertices, remeshed.tets).min_dihedral_degrees, 5.0);

  const CliRun kept = run_cli({"mesh", input.string(), "-o", output.string(), "--keep-surface"});
  ASSERT_EQ(kept.exit_code, 0) << kept.err;
  EXPECT_EQ(kept.out.find("remeshed"), std::string::npos) << kept.out;
  EXPECT_NE(kept.out.find(std::to_string(capsule.vertices.rows()) + " on the surface"),
            std::string::npos)
      << kept.out;
  const Mesh slivers = read_mesh(output.string());
  EXPECT_LT(tet_quality(slivers.vertices, slivers.tets).min_dihedral_degrees, 5.0);
}

TEST(MeshCommand, InwardSurfaceIsFlippedWithANote) {
  Mesh sphere = test::icosphere(1, 10.0);
  sphere.triangles.col(1).swap(sphere.triangles.col(2));
  const fs::path input = write_obj_text(test_folder() / "inward.obj", sphere);
  const fs::path output = test_folder() / "inward.vtu";
  const CliRun run = run_cli({"mesh", input.string(), "-o", output.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("faced inwards; flipped"), std::string::npos) << run.out;
  const Mesh mesh = read_mesh(output.string());
  EXPECT_EQ(tet_quality(mesh.vertices, mesh.tets).inverted, 0);
  EXPECT_NEAR(tet_quality(mesh.vertices, mesh.tets).total_volume,
              -enclosed_volume(sphere.vertices, sphere.triangles), 1e-9);
}

TEST(MeshCommand, OpenSurfaceFailsWithOneLineNamingTheFile) {
  Mesh sphere = test::icosphere(1, 10.0);
  sphere.triangles.conservativeResize(sphere.triangles.rows() - 1, 3);
  const fs::path input = write_obj_text(test_folder() / "open.obj", sphere);
  const fs::path output = test_folder() / "open.vtu";
  fs::remove(output);
  const CliRun run = run_cli({"mesh", input.string(), "-o", output.string()});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(input.string() + ": "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("boundary edges (holes)"), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_FALSE(fs::exists(output));
}

TEST(MeshCommand, MissingFileIsNamed) {
  const std::string missing = (test_folder() / "no-such-surface.obj").string();
  const CliRun run = run_cli({"mesh", missing, "-o", (test_folder() / "x.vtu").string()});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(missing), std::string::npos) << run.err;
}

}  // namespace
}  // namespace pf
