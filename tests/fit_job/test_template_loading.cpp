// Templates as the commands load them: a surface or a tet file whose tets would be slivers is
// remeshed with a note saying why, and what the fit writes as result.obj is the template's own
// surface (its vertex count, order and triangles) wherever the tets take it.
#include "app/fit_job/fit_outputs.h"
#include "app/fit_job/template_loading.h"
#include "core/geometry/tet_quality.h"
#include "core/meshing/tet_mesher.h"
#include "io/fit_case/fit_case.h"
#include "io/fit_case/fit_report.h"
#include "io/mesh/mesh_io.h"
#include "tests/support/battery_shapes.h"
#include "tests/support/obj_text.h"
#include "tests/support/test_files.h"
#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sstream>
#include <string>

namespace pf {
namespace {

using test::test_folder;

FitInput input_of(SimulationMesh mesh) {
  FitCase fit_case;
  return fit_input(fit_case, std::move(mesh));
}

TEST(TemplateLoading, ASliverSurfaceIsRemeshedAndResultObjIsTheTemplatesSurface) {
  const Mesh capsule = test::lat_long_capsule(4.0, 12.0, 24, 8);
  const std::string path = test::write_obj_text(test_folder() / "capsule.obj", capsule).string();
  std::ostringstream notes;
  const SimulationMesh mesh = load_template(path, {}, notes);
  ASSERT_TRUE(mesh.report.remeshed);
  EXPECT_NE(notes.str().find(path + ": remeshed the surface"), std::string::npos) << notes.str();
  EXPECT_GE(tet_quality(mesh.tets.vertices, mesh.tets.tets).min_dihedral_degrees, 5.0);

  const FitInput input = input_of(mesh);
  EXPECT_TRUE(input.meshing.remeshed);
  const Mesh at_rest = result_surface(input, as_position_vector(input.tet_mesh.vertices));
  EXPECT_TRUE(at_rest.vertices == capsule.vertices);
  EXPECT_TRUE(at_rest.triangles == capsule.triangles);

  // Stretched 1.5 times along z with the tets: the template's vertices go with them.
  Vertices stretched = input.tet_mesh.vertices;
  stretched.col(2) *= 1.5;
  const Mesh moved = result_surface(input, as_position_vector(stretched));
  Vertices expected = capsule.vertices;
  expected.col(2) *= 1.5;
  EXPECT_LT((moved.vertices - expected).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(TemplateLoading, ASliverTetFileGetsItsBoundaryRemeshedAndAGoodOneIsKept) {
  const Mesh capsule = test::lat_long_capsule(4.0, 12.0, 24, 8);
  const std::string slivers = (test_folder() / "capsule.vtu").string();
  write_mesh(slivers, tetrahedralize_surface(capsule.vertices, capsule.triangles));
  std::ostringstream notes;
  const SimulationMesh redone = load_template(slivers, {}, notes);
  EXPECT_TRUE(redone.report.remeshed);
  EXPECT_NE(notes.str().find("remeshed"), std::string::npos) << notes.str();
  const Mesh at_rest = result_surface(input_of(redone), as_position_vector(redone.tets.vertices));
  EXPECT_TRUE(at_rest.triangles == capsule.triangles);
  EXPECT_LT((at_rest.vertices - capsule.vertices).cwiseAbs().maxCoeff(), 1e-12);

  const Mesh sphere = test::icosphere(2, 10.0);
  const std::string good = (test_folder() / "sphere.vtu").string();
  const Mesh tets = tetrahedralize_surface(sphere.vertices, sphere.triangles);
  write_mesh(good, tets);
  std::ostringstream quiet;
  const SimulationMesh kept = load_template(good, {}, quiet);
  EXPECT_FALSE(kept.report.remeshed);
  EXPECT_EQ(quiet.str(), "");
  EXPECT_TRUE(kept.tets.tets == tets.tets);
}

TEST(TemplateLoading, AFitOnARemeshedTemplateWritesItsSurfaceAndSaysSoInTheReport) {
  const Mesh capsule = test::lat_long_capsule(4.0, 12.0, 24, 8);
  const std::string path = test::write_obj_text(test_folder() / "capsule.obj", capsule).string();
  std::ostringstream notes;
  FitCase fit_case;
  fit_case.path = path;
  fit_case.template_path = path;
  const FitInput input = fit_input(fit_case, load_template(path, {}, notes));
  // A result as the fit returns one: the tets stretched 1.2 times along the capsule's axis.
  FitResult result;
  Vertices stretched = input.tet_mesh.vertices;
  stretched.col(2) *= 1.2;
  result.x = as_position_vector(stretched);
  result.s = Eigen::VectorXd::Zero(6 * input.tet_mesh.tets.rows());
  const FitOutputFiles files = prepare_fit_output_dir(test::fresh_folder("out").string());
  write_fit_outputs(files, FitRun{fit_case, input, result, 1.0, nullptr}, nullptr);

  const Mesh written = read_mesh(files.surface);
  ASSERT_EQ(written.vertices.rows(), capsule.vertices.rows());
  EXPECT_TRUE(written.triangles == capsule.triangles);
  Vertices expected = capsule.vertices;
  expected.col(2) *= 1.2;
  EXPECT_LT((written.vertices - expected).cwiseAbs().maxCoeff(), 1e-9);

  const nlohmann::json mesh = nlohmann::json::parse(test::read_text(files.report))["mesh"];
  EXPECT_EQ(mesh["tets"], input.tet_mesh.tets.rows());
  EXPECT_TRUE(mesh["remeshed"].get<bool>());
  EXPECT_LT(mesh["given_min_dihedral"].get<double>(), 5.0);
  EXPECT_GT(mesh["edge_length_mm"].get<double>(), 0.0);
  EXPECT_NEAR(mesh["thinnest_mm"].get<double>(), 8.0, 0.8);
}

TEST(TemplateLoading, ResultSurfaceNeedsTheCarriedSurface) {
  EXPECT_THROW(result_surface(FitInput{}, Eigen::VectorXd::Zero(12)), std::invalid_argument);
}

}  // namespace
}  // namespace pf
