// plasticfit-cli simulate, run as a user would on a 20 x 10 x 10 mm box: shapes checked against
// the analytic equilibrium of a uniform plastic strain, errors checked for one clear line.
#include "core/box_tet_mesh.h"
#include "io/mesh/mesh_io.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace pf {
namespace {

namespace fs = std::filesystem;

const fs::path kOutput = fs::path(PLASTICFIT_TEST_OUTPUT) / "cli_simulate";
const Eigen::Vector3d kLower(0.0, 0.0, 0.0), kUpper(20.0, 10.0, 10.0);
const Eigen::Vector3d kCentre = 0.5 * (kLower + kUpper);
const double kSize = (kUpper - kLower).norm();

std::string read_all(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Each test in its own folder: ctest may run them in parallel.
fs::path test_folder() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = kOutput / (std::string(info->test_suite_name()) + "." + info->name());
  fs::create_directories(dir);
  return dir;
}

std::string quoted(const fs::path& path) { return "\"" + path.string() + "\""; }

struct CliRun {
  int exit_code;
  std::string out;
  std::string err;
};

CliRun run_cli(const std::string& arguments) {
  const fs::path out = test_folder() / "stdout.txt", err = test_folder() / "stderr.txt";
  const std::string command = std::string("\"") + PLASTICFIT_CLI + "\" " + arguments + " >" +
                              quoted(out) + " 2>" + quoted(err);
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_all(out), read_all(err)};
}

// A fresh, empty output folder per test, so that "no result files" means this run wrote none.
fs::path output_dir(const std::string& name) {
  const fs::path dir = test_folder() / name;
  fs::remove_all(dir);
  return dir;
}

bool has_result_files(const fs::path& dir) {
  return fs::exists(dir / "result.vtu") || fs::exists(dir / "result.obj") ||
         fs::exists(dir / "report.json");
}

// The box's boundary with only the vertices it uses (a template surface has no interior points).
Mesh box_surface() {
  const Mesh box = box_tet_mesh(Eigen::Vector3i(8, 4, 4), kLower, kUpper);
  std::vector<int> new_index(static_cast<std::size_t>(box.vertices.rows()), -1);
  std::vector<int> used;
  for (Eigen::Index t = 0; t < box.triangles.rows(); ++t)
    for (int c = 0; c < 3; ++c) new_index[static_cast<std::size_t>(box.triangles(t, c))] = 0;
  Mesh surface;
  for (std::size_t v = 0; v < new_index.size(); ++v) {
    if (new_index[v] < 0) continue;
    new_index[v] = static_cast<int>(used.size());
    used.push_back(static_cast<int>(v));
  }
  surface.vertices.resize(static_cast<Eigen::Index>(used.size()), 3);
  for (std::size_t v = 0; v < used.size(); ++v)
    surface.vertices.row(static_cast<Eigen::Index>(v)) = box.vertices.row(used[v]);
  surface.triangles = box.triangles;
  for (Eigen::Index t = 0; t < box.triangles.rows(); ++t)
    for (int c = 0; c < 3; ++c)
      surface.triangles(t, c) = new_index[static_cast<std::size_t>(box.triangles(t, c))];
  return surface;
}

// OBJ and CSV text written by hand, so the test does not depend on the writers it runs.
fs::path write_obj(const std::string& name, const Mesh& mesh) {
  const fs::path path = test_folder() / name;
  std::ofstream out(path);
  out << std::setprecision(17);
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v)
    out << "v " << mesh.vertices(v, 0) << ' ' << mesh.vertices(v, 1) << ' ' << mesh.vertices(v, 2)
        << '\n';
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    out << "f " << mesh.triangles(t, 0) + 1 << ' ' << mesh.triangles(t, 1) + 1 << ' '
        << mesh.triangles(t, 2) + 1 << '\n';
  return path;
}

struct Attachment {
  Eigen::Vector3d point, target;
};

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
const std::string kStretchFp = "\"1.5 0 0 1 0 1\"";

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
  return nlohmann::json::parse(read_all(dir / "report.json"));
}

TEST(SimulateCommand, UniformStretchOfASurfaceTemplateMatchesTheAnalyticShape) {
  const Mesh surface = box_surface();
  const fs::path obj = write_obj("box.obj", surface);
  const fs::path csv = write_attachments("stretch.csv", stretched_ends(surface.vertices));
  const fs::path dir = output_dir("stretch");
  const CliRun run = run_cli("simulate " + quoted(obj) + " --fp " + kStretchFp +
                             " --attachments " + quoted(csv) + " --max-volume 5 -o " + quoted(dir));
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

  const fs::path by_field = output_dir("field"), by_fp = output_dir("field_reference");
  const CliRun field_run = run_cli("simulate " + quoted(vtu) + " --fp-field " + quoted(field) +
                                   " --attachments " + quoted(csv) + " -o " + quoted(by_field));
  ASSERT_EQ(field_run.exit_code, 0) << field_run.err;
  const CliRun fp_run = run_cli("simulate " + quoted(vtu) + " --fp " + kStretchFp +
                                " --attachments " + quoted(csv) + " -o " + quoted(by_fp));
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
  EXPECT_LT(max_difference(surface.vertices,
                           from_field.vertices.topRows(surface.vertices.rows())), 1e-12);
}

TEST(SimulateCommand, TetTemplateWithoutBoundaryTrianglesGetsThemFromItsTets) {
  const Mesh box = box_tet_mesh(Eigen::Vector3i(6, 3, 3), kLower, kUpper);
  const fs::path node = test_folder() / "box.node";
  write_mesh(node.string(), box);
  ASSERT_EQ(read_mesh(node.string()).triangles.rows(), 0);
  const fs::path csv = write_attachments("stretch.csv", stretched_ends(box.vertices));
  const fs::path dir = output_dir("node");
  const CliRun run = run_cli("simulate " + quoted(node) + " --fp " + kStretchFp +
                             " --attachments " + quoted(csv) + " -o " + quoted(dir));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Mesh surface = read_mesh((dir / "result.obj").string());
  EXPECT_EQ(surface.triangles.rows(), box.triangles.rows());
  EXPECT_LT(max_difference(surface.vertices,
                           stretched(box.vertices).topRows(surface.vertices.rows())),
            1e-6 * kSize);
  EXPECT_EQ(read_mesh((dir / "result.vtu").string()).triangles.rows(), box.triangles.rows());
}

TEST(SimulateCommand, IdentityWithAttachmentsAtTheTemplateLeavesItUnchanged) {
  const Mesh surface = box_surface();
  const fs::path obj = write_obj("box.obj", surface);
  const fs::path csv = write_attachments(
      "identity.csv",
      end_attachments(surface.vertices, [](const Eigen::Vector3d& p) { return p; }));
  const fs::path dir = output_dir("identity");
  const CliRun run = run_cli("simulate " + quoted(obj) + " --fp \"1 0 0 1 0 1\" --attachments " +
                             quoted(csv) + " --max-volume 5 -o " + quoted(dir));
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
  const fs::path dir = output_dir("pinned");
  const CliRun run = run_cli("simulate " + quoted(vtu) + " --fp \"1.2 0.1 0 1 0 0.9\" " +
                             "--pin-rigid -o " + quoted(dir));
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
  const fs::path csv = write_attachments(
      "identity_tets.csv",
      end_attachments(box.vertices, [](const Eigen::Vector3d& p) { return p; }));
  const fs::path dir = output_dir("capped");
  const CliRun run = run_cli("simulate " + quoted(vtu) + " --fp \"2 0 0 1 0 1\" --attachments " +
                             quoted(csv) + " --max-iterations 1 -o " + quoted(dir));
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("iteration cap of 1"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("NOT an equilibrium"), std::string::npos) << run.err;
  EXPECT_TRUE(fs::exists(dir / "result.vtu"));
  EXPECT_TRUE(fs::exists(dir / "result.obj"));
  EXPECT_FALSE(read_report(dir).at("converged").get<bool>());
}

// A refused run: exit code 1, one line on stderr that contains `expected`, no result files.
void expect_refused(const std::string& arguments, const fs::path& dir,
                    const std::vector<std::string>& expected) {
  const CliRun run = run_cli(arguments + " -o " + quoted(dir));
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
  const fs::path dir = output_dir("refused");
};

TEST_F(SimulateErrors, MissingTemplateIsNamed) {
  const fs::path missing = test_folder() / "no-such-template.obj";
  expect_refused("simulate " + quoted(missing) + " --fp " + kStretchFp + " --attachments " +
                     quoted(csv),
                 dir, {missing.string()});
}

TEST_F(SimulateErrors, FpWithFiveNumbers) {
  expect_refused("simulate " + quoted(vtu) + " --fp \"1 0 0 1 0\" --attachments " + quoted(csv),
                 dir, {"--fp", "expected 6 numbers", "got 5"});
}

TEST_F(SimulateErrors, FpThatIsNotPositiveDefinite) {
  // det Fp = 1 > 0, yet two negative stretches.
  expect_refused("simulate " + quoted(vtu) + " --fp \"-1 0 0 -1 0 1\" --attachments " +
                     quoted(csv),
                 dir, {"--fp", "not positive definite"});
  expect_refused("simulate " + quoted(vtu) + " --fp \"0 0 0 1 0 1\" --attachments " + quoted(csv),
                 dir, {"--fp", "not positive definite"});
  expect_refused("simulate " + quoted(vtu) + " --fp \"1 0 0 x 0 1\" --attachments " + quoted(csv),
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
  expect_refused("simulate " + quoted(vtu) + " --fp-field " + quoted(field) + " --attachments " +
                     quoted(csv),
                 dir,
                 {field.string() + ": ", vtu.string(), std::to_string(other.tets.rows()) + " tets",
                  std::to_string(box.tets.rows())});
}

TEST_F(SimulateErrors, BrokenAttachmentCsvNamesTheFileAndLine) {
  const fs::path broken = test_folder() / "broken.csv";
  std::ofstream(broken) << "template_x,template_y,template_z,target_x,target_y,target_z\n"
                        << "0,0,0,0,0,0\n"
                        << "20,10,abc,20,10,10\n";
  expect_refused("simulate " + quoted(vtu) + " --fp " + kStretchFp + " --attachments " +
                     quoted(broken),
                 dir, {broken.string() + ": ", "line 3"});
}

TEST_F(SimulateErrors, AttachmentFarOutsideTheTemplateNamesItsLabelAndDistance) {
  const fs::path outside = write_attachments(
      "outside.csv", {{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 0)},
                      {Eigen::Vector3d(25, 5, 5), Eigen::Vector3d(25, 5, 5)}});
  expect_refused("simulate " + quoted(vtu) + " --fp " + kStretchFp + " --attachments " +
                     quoted(outside),
                 dir, {outside.string() + ": point 2 ('end1')", "5 mm outside"});
}

TEST_F(SimulateErrors, OpenSurfaceTemplateIsNamed) {
  Mesh open = box_surface();
  open.triangles.conservativeResize(open.triangles.rows() - 1, 3);
  const fs::path obj = write_obj("open_box.obj", open);
  expect_refused("simulate " + quoted(obj) + " --fp " + kStretchFp + " --attachments " +
                     quoted(csv),
                 dir, {obj.string() + ": ", "boundary edges"});
}

TEST_F(SimulateErrors, NoAttachmentsWithoutPinIsRefused) {
  expect_refused("simulate " + quoted(vtu) + " --fp " + kStretchFp, dir,
                 {"--attachments", "--pin-rigid", "rigid"});
}

TEST_F(SimulateErrors, ContradictoryOrMissingOptionsAreRefused) {
  expect_refused("simulate " + quoted(vtu) + " --attachments " + quoted(csv), dir,
                 {"--fp", "--fp-field"});
  expect_refused("simulate " + quoted(vtu) + " --fp " + kStretchFp + " --fp-field " + quoted(vtu) +
                     " --attachments " + quoted(csv),
                 dir, {"exactly one of --fp"});
  expect_refused("simulate " + quoted(vtu) + " --fp " + kStretchFp + " --attachments " +
                     quoted(csv) + " --pin-rigid",
                 dir, {"--pin-rigid is for an object without attachments"});
  expect_refused("simulate " + quoted(vtu) + " --fp " + kStretchFp + " --attachments " +
                     quoted(csv) + " --poisson 0.5",
                 dir, {"--poisson", "Poisson's ratio in (-1, 0.5)"});
}

TEST_F(SimulateErrors, FieldWithoutTheStrainArrayIsNamed) {
  expect_refused("simulate " + quoted(vtu) + " --fp-field " + quoted(vtu) + " --attachments " +
                     quoted(csv),
                 dir, {vtu.string() + ": ", "cell array 's' with 6 components"});
}

}  // namespace
}  // namespace pf
