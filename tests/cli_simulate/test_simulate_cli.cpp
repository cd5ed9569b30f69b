// plasticfit-cli simulate, run as a user would on a 20 x 10 x 10 mm box: shapes checked against
// the analytic equilibrium of a uniform plastic strain, errors checked for one clear line.
#include "core/meshing/box_tet_mesh.h"
#include "io/mesh/mesh_io.h"
#include "tests/support/cli_run.h"
#include "tests/support/obj_text.h"
#include "tests/support/test_files.h"
#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <string>
#include <vector>

namespace pf {
namespace {

namespace fs = std::filesystem;
using test::absent_path;
using test::CliRun;
using test::run_cli;
using test::test_folder;
using test::write_obj_text;

const Eigen::Vector3d kLower(0.0, 0.0, 0.0), kUpper(20.0, 10.0, 10.0);
const Eigen::Vector3d kCentre = 0.5 * (kLower + kUpper);
const double kSize = (kUpper - kLower).norm();

bool has_result_files(const fs::path& dir) {
  return fs::exists(dir / "result.vtu") || fs::exists(dir / "result.obj") ||
         fs::exists(dir / "report.json");
}

// The boundary of the 8 x 4 x 4 tet box, without its interior points (a template surface has
// none).
Mesh box_surface() { return test::box_surface(kUpper - kLower, Eigen::Vector3i(8, 4, 4)); }

struct Attachment {
  Eigen::Vector3d point, target;
};

// CSV text written by hand, so the test does not depend on the writers it runs.
fs::path write_attachments(const std::string& name, const std::vector<Attachment>& attachments) {
  const fs::path path = test_folder() / name;
  std::ofstream out(path);
  out << std::setprecision(17) << "template_x,template_y,template_z,target_x,target_y,target_z,"
      << "label\n";
  for (std::size_t k = 0; k < attachments.size(); ++k) {
    const Attachment& a = attachments[k];
    out << a.point.x() << ',' << a.point.y() << ',' << a.point.z() << ',' << a.target.x() << ','
        << a.target.y() << ',' << a.target.z() << ",end" << k << '\n';
  }
  return path;
}

const Eigen::Matrix3d kStretch = Eigen::Vector3d(1.5, 1.0, 1.0).asDiagonal();
const std::string kStretchFp = "1.5 0 0 1 0 1";

// The stress-free shape of a uniform Fp, fixed at the box's centre.
Vertices stretched(const Vertices& vertices) {
  Vertices result = vertices;
  for (Eigen::Index v = 0; v < vertices.rows(); ++v)
    result.row(v) = (kCentre + kStretch * (vertices.row(v).transpose() - kCentre)).transpose();
  return result;
}

// Every vertex on the two end faces (x = 0 and x = 20), pulled to where `deform` puts it.
template <typename Deform>
std::vector<Attachment> end_attachments(const Vertices& vertices, Deform deform) {
  std::vector<Attachment> attachments;
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    const Eigen::Vector3d p = vertices.row(v).transpose();
    if (p.x() == kLower.x() || p.x() == kUpper.x()) attachments.push_back({p, deform(p)});
  }
  return attachments;
}

std::vector<Attachment> stretched_ends(const Vertices& vertices) {
  return end_attachments(vertices, [](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    return kCentre + kStretch * (p - kCentre);
  });
}

double max_difference(const Vertices& a, const Vertices& b) {
  EXPECT_EQ(a.rows(), b.rows());
  if (a.rows() != b.rows()) return 1e300;
  return (a - b).cwiseAbs().maxCoeff();
}

nlohmann::json read_report(const fs::path& dir) {
  return nlohmann::json::parse(test::read_text(dir / "report.json"));
}

TEST(SimulateCommand, UniformStretchOfASurfaceTemplateMatchesTheAnalyticShape) {
  const Mesh surface = box_surface();
  const fs::path obj = write_obj_text(test_folder() / "box.obj", surface);
  const fs::path csv = write_attachments("stretch.csv", stretched_ends(surface.vertices));
  const fs::path dir = absent_path("stretch");
  const CliRun run = run_cli({"simulate", obj.string(), "--fp", kStretchFp, "--attachments",
                              csv.string(), "--max-volume", "5", "-o", dir.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("Newton iteration 1"), std::string::npos) << run.err;

  const Mesh result = read_mesh((dir / "result.obj").string());
  EXPECT_LT(max_difference(result.vertices, stretched(surface.vertices)), 1e-6 * kSize);
  EXPECT_EQ(result.triangles, surface.triangles);

  const Mesh tets = read_mesh((dir / "result.vtu").string());
  EXPECT_GT(tets.tets.rows(), 200);
  EXPECT_LT(max_difference(tets.vertices.topRows(surface.vertices.rows()), result.vertices), 1e-12);
  EXPECT_EQ(tets.triangles, surface.triangles);
  ASSERT_EQ(tets.cell_data.count("s"), 1u);
  ASSERT_EQ(tets.cell_data.at("s").rows(), tets.tets.rows());
  ASSERT_EQ(tets.cell_data.at("s").cols(), 6);
  Eigen::Matrix<double, 1, 6> expected_s;
  expected_s << 1.5, 0, 0, 1, 0, 1;
  for (Eigen::Index t = 0; t < tets.tets.rows(); ++t)
    ASSERT_EQ(tets.cell_data.at("s").row(t), expected_s) << "tet " << t;

  const nlohmann::json report = read_report(dir);
  EXPECT_TRUE(report.at("converged").get<bool>());
  EXPECT_EQ(report.at("tets").get<long>(), tets.tets.rows());
  EXPECT_GE(report.at("newton_iterations").get<int>(), 1);
  EXPECT_LT(report.at("attachments").at("distance_max_mm").get<double>(), 1e-6 * kSize);
  EXPECT_EQ(report.at("attachments").at("count").get<int>(),
            static_cast<int>(stretched_ends(surface.vertices).size()));
  EXPECT_GT(report.at("min_dihedral_degrees_before").get<double>(), 0.0);
  EXPECT_GT(report.at("min_dihedral_degrees_after").get<double>(), 0.0);
  EXPECT_NE(run.out.find(std::to_string(tets.tets.rows()) + " tets"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("attachment distance mean"), std::string::npos) << run.out;
}

TEST(SimulateCommand, FieldFileGivesTheSameShapeAsTheUniformFp) {
  Mesh box = box_tet_mesh(Eigen::Vector3i(6, 3, 3), kLower, kUpper);
  const fs::path vtu = test_folder() / "box_tets.vtu";
  write_mesh(vtu.string(), box);
  box.cell_data["s"] = Eigen::MatrixXd(box.tets.rows(), 6);
  Eigen::RowVectorXd stretch_s(6);
  stretch_s << 1.5, 0, 0, 1, 0, 1;
  box.cell_data["s"].rowwise() = stretch_s;
  const fs::path field = test_folder() / "stretch_field.vtu";
  write_mesh(field.string(), box);
  const fs::path csv = write_attachments("stretch_tets.csv", stretched_ends(box.vertices));

  const fs::path by_field = absent_path("field"), by_fp = absent_path("field_reference");
  const CliRun field_run = run_cli({"simulate", vtu.string(), "--fp-field", field.string(),
                                    "--attachments", csv.string(), "-o", by_field.string()});
  ASSERT_EQ(field_run.exit_code, 0) << field_run.err;
  const CliRun fp_run = run_cli({"simulate", vtu.string(), "--fp", kStretchFp, "--attachments",
                                 csv.string(), "-o", by_fp.string()});
  ASSERT_EQ(fp_run.exit_code, 0) << fp_run.err;

  const Mesh from_field = read_mesh((by_field / "result.vtu").string());
  const Mesh from_fp = read_mesh((by_fp / "result.vtu").string());
  EXPECT_LT(max_difference(from_field.vertices, stretched(box.vertices)), 1e-6 * kSize);
  EXPECT_LT(max_difference(from_field.vertices, from_fp.vertices), 1e-12 * kSize);
  EXPECT_EQ(from_field.tets, box.tets);
  EXPECT_EQ(from_field.cell_data.at("s"), box.cell_data.at("s"));
  // A tet template's surface is its boundary, over the box mesh's own vertex numbering.
  const Mesh surface = read_mesh((by_field / "result.obj").string());
  EXPECT_EQ(surface.triangles, box.triangles);
  EXPECT_LT(max_difference(surface.vertices, from_field.vertices.topRows(surface.vertices.rows())),
            1e-12);
}

TEST(SimulateCommand, TetTemplateWithoutBoundaryTrianglesGetsThemFromItsTets) {
  const Mesh box = box_tet_mesh(Eigen::Vector3i(6, 3, 3), kLower, kUpper);
  const fs::path node = test_folder() / "box.node";
  write_mesh(node.string(), box);
  ASSERT_EQ(read_mesh(node.string()).triangles.rows(), 0);
  const fs::path csv = write_attachments("stretch.csv", stretched_ends(box.vertices));
  const fs::path dir = absent_path("node");
  const CliRun run = run_cli({"simulate", node.string(), "--fp", kStretchFp, "--attachments",
                              csv.string(), "-o", dir.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Mesh surface = read_mesh((dir / "result.obj").string());
  EXPECT_EQ(surface.triangles.rows(), box.triangles.rows());
  EXPECT_LT(
      max_difference(surface.vertices, stretched(box.vertices).topRows(surface.vertices.rows())),
      1e-6 * kSize);
  EXPECT_EQ(read_mesh((dir / "result.vtu").string()).triangles.rows(), box.triangles.rows());
}

TEST(SimulateCommand, IdentityWithAttachmentsAtTheTemplateLeavesItUnchanged) {
  const Mesh surface = box_surface();
  const fs::path obj = write_obj_text(test_folder() / "box.obj", surface);
  const fs::path csv = write_attachments(
      "identity.csv",
      end_attachments(surface.vertices, [](const Eigen::Vector3d& p) { return p; }));
  const fs::path dir = absent_path("identity");
  const CliRun run = run_cli({"simulate", obj.string(), "--fp", "1 0 0 1 0 1", "--attachments",
                              csv.string(), "--max-volume", "5", "-o", dir.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Mesh result = read_mesh((dir / "result.obj").string());
  EXPECT_LT(max_difference(result.vertices, surface.vertices), 1e-12 * kSize);
  EXPECT_EQ(result.triangles, surface.triangles);
  const nlohmann::json report = read_report(dir);
  EXPECT_DOUBLE_EQ(report.at("min_dihedral_degrees_before").get<double>(),
                   report.at("min_dihedral_degrees_after").get<double>());
}

TEST(SimulateCommand, PinnedFreeObjectTakesTheStressFreeShape) {
  const Mesh box = box_tet_mesh(Eigen::Vector3i(6, 3, 3), kLower, kUpper);
  const fs::path vtu = test_folder() / "box_tets.vtu";
  write_mesh(vtu.string(), box);
  const fs::path dir = absent_path("pinned");
  const CliRun run = run_cli(
      {"simulate", vtu.string(), "--fp", "1.2 0.1 0 1 0 0.9", "--pin-rigid", "-o", dir.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Mesh result = read_mesh((dir / "result.vtu").string());
  // Up to the rigid motion the pin chose, every edge is the template's edge times Fp.
  Eigen::Matrix3d Fp;
  Fp << 1.2, 0.1, 0, 0.1, 1, 0, 0, 0, 0.9;
  double worst = 0.0;
  for (Eigen::Index t = 0; t < box.tets.rows(); ++t)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) {
        const Eigen::Vector3d rest =
            box.vertices.row(box.tets(t, b)) - box.vertices.row(box.tets(t, a));
        const Eigen::Vector3d now =
            result.vertices.row(box.tets(t, b)) - result.vertices.row(box.tets(t, a));
        worst = std::max(worst, std::abs(now.norm() - (Fp * rest).norm()));
      }
  EXPECT_LT(worst, 1e-6 * kSize);
  EXPECT_EQ(read_report(dir).at("rigid_motion").get<std::string>(), "3-2-1 pin");
}

TEST(SimulateCommand, IterationCapWritesTheLastShapeAndExitsWithTwo) {
  const Mesh box = box_tet_mesh(Eigen::Vector3i(6, 3, 3), kLower, kUpper);
  const fs::path vtu = test_folder() / "box_tets.vtu";
  write_mesh(vtu.string(), box);
  const fs::path csv =
      write_attachments("identity_tets.csv",
                        end_attachments(box.vertices, [](const Eigen::Vector3d& p) { return p; }));
  const fs::path dir = absent_path("capped");
  const CliRun run = run_cli({"simulate", vtu.string(), "--fp", "2 0 0 1 0 1", "--attachments",
                              csv.string(), "--max-iterations", "1", "-o", dir.string()});
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("iteration cap of 1"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("NOT an equilibrium"), std::string::npos) << run.err;
  EXPECT_TRUE(fs::exists(dir / "result.vtu"));
  EXPECT_TRUE(fs::exists(dir / "result.obj"));
  EXPECT_FALSE(read_report(dir).at("converged").get<bool>());
}

// A refused run: exit code 1, one line on stderr that contains `expected`, no result files.
void expect_refused(std::vector<std::string> args, const fs::path& dir,
                    const std::vector<std::string>& expected) {
  args.insert(args.end(), {"-o", dir.string()});
  const CliRun run = run_cli(args);
  EXPECT_EQ(run.exit_code, 1) << run.err;
  for (const std::string& part : expected) {
    EXPECT_NE(run.err.find(part), std::string::npos) << run.err;
  }
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_FALSE(has_result_files(dir));
}

class SimulateErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    write_mesh(vtu.string(), box);
    write_attachments("errors.csv", stretched_ends(box.vertices));
  }
  const Mesh box = box_tet_mesh(Eigen::Vector3i(4, 2, 2), kLower, kUpper);
  const fs::path vtu = test_folder() / "errors_box.vtu";
  const fs::path csv = test_folder() / "errors.csv";
  const fs::path dir = absent_path("refused");
};

TEST_F(SimulateErrors, MissingTemplateIsNamed) {
  const fs::path missing = test_folder() / "no-such-template.obj";
  expect_refused({"simulate", missing.string(), "--fp", kStretchFp, "--attachments", csv.string()},
                 dir, {missing.string()});
}

TEST_F(SimulateErrors, FpWithFiveNumbers) {
  expect_refused({"simulate", vtu.string(), "--fp", "1 0 0 1 0", "--attachments", csv.string()},
                 dir, {"--fp", "expected 6 numbers", "got 5"});
}

TEST_F(SimulateErrors, FpThatIsNotPositiveDefinite) {
  // det Fp = 1 > 0, yet two negative stretches.
  expect_refused({"simulate", vtu.string(), "--fp", "-1 0 0 -1 0 1", "--attachments", csv.string()},
                 dir, {"--fp", "not positive definite"});
  expect_refused({"simulate", vtu.string(), "--fp", "0 0 0 1 0 1", "--attachments", csv.string()},
                 dir, {"--fp", "not positive definite"});
  expect_refused({"simulate", vtu.string(), "--fp", "1 0 0 x 0 1", "--attachments", csv.string()},
                 dir, {"--fp", "'x' is not a finite number"});
}

TEST_F(SimulateErrors, FieldWithAnotherTetCountNamesBothFiles) {
  Mesh other = box_tet_mesh(Eigen::Vector3i(3, 2, 2), kLower, kUpper);
  other.cell_data["s"] = Eigen::MatrixXd::Zero(other.tets.rows(), 6);
  other.cell_data["s"].col(0).setOnes();
  other.cell_data["s"].col(3).setOnes();
  other.cell_data["s"].col(5).setOnes();
  const fs::path field = test_folder() / "other_field.vtu";
  write_mesh(field.string(), other);
  expect_refused(
      {"simulate", vtu.string(), "--fp-field", field.string(), "--attachments", csv.string()}, dir,
      {field.string() + ": ", vtu.string(), std::to_string(other.tets.rows()) + " tets",
       std::to_string(box.tets.rows())});
}

TEST_F(SimulateErrors, BrokenAttachmentCsvNamesTheFileAndLine) {
  const fs::path broken = test_folder() / "broken.csv";
  std::ofstream(broken) << "template_x,template_y,template_z,target_x,target_y,target_z\n"
                        << "0,0,0,0,0,0\n"
                        << "20,10,abc,20,10,10\n";
  expect_refused({"simulate", vtu.string(), "--fp", kStretchFp, "--attachments", broken.string()},
                 dir, {broken.string() + ": ", "line 3"});
}

TEST_F(SimulateErrors, AttachmentFarOutsideTheTemplateNamesItsLabelAndDistance) {
  const fs::path outside =
      write_attachments("outside.csv", {{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 0)},
                                        {Eigen::Vector3d(25, 5, 5), Eigen::Vector3d(25, 5, 5)}});
  expect_refused({"simulate", vtu.string(), "--fp", kStretchFp, "--attachments", outside.string()},
                 dir, {outside.string() + ": point 2 ('end1')", "5 mm outside"});
}

TEST_F(SimulateErrors, OpenSurfaceTemplateIsNamed) {
  Mesh open = box_surface();
  open.triangles.conservativeResize(open.triangles.rows() - 1, 3);
  const fs::path obj = write_obj_text(test_folder() / "open_box.obj", open);
  expect_refused({"simulate", obj.string(), "--fp", kStretchFp, "--attachments", csv.string()}, dir,
                 {obj.string() + ": ", "boundary edges"});
}

TEST_F(SimulateErrors, NoAttachmentsWithoutPinIsRefused) {
  expect_refused({"simulate", vtu.string(), "--fp", kStretchFp}, dir,
                 {"--attachments", "--pin-rigid", "rigid"});
}

TEST_F(SimulateErrors, ContradictoryOrMissingOptionsAreRefused) {
  expect_refused({"simulate", vtu.string(), "--attachments", csv.string()}, dir,
                 {"--fp", "--fp-field"});
  expect_refused({"simulate", vtu.string(), "--fp", kStretchFp, "--fp-field", vtu.string(),
                  "--attachments", csv.string()},
                 dir, {"exactly one of --fp"});
  expect_refused(
      {"simulate", vtu.string(), "--fp", kStretchFp, "--attachments", csv.string(), "--pin-rigid"},
      dir, {"--pin-rigid is for an object without attachments"});
  expect_refused({"simulate", vtu.string(), "--fp", kStretchFp, "--attachments", csv.string(),
                  "--poisson", "0.5"},
                 dir, {"--poisson", "Poisson's ratio in (-1, 0.5)"});
}

TEST_F(SimulateErrors, FieldWithoutTheStrainArrayIsNamed) {
  expect_refused(
      {"simulate", vtu.string(), "--fp-field", vtu.string(), "--attachments", csv.string()}, dir,
      {vtu.string() + ": ", "cell array 's' with 6 components"});
}

}  // namespace
}  // namespace pf
