#include "app/gui/fitting/fit_outcome.h"

#include "app/fit_job/fit_outputs.h"
#include "io/file_error.h"
#include "core/geometry/embedded_surface.h"
#include "io/mesh/mesh_io.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <limits>

namespace pf {
namespace {

using nlohmann::json;

// A remeshed template's own surface may lie a little outside its tets (the fit carries those
// vertices by offsets); a surface farther out than this fraction of its size belongs to another
// result.
constexpr double kMaxSurfaceGap = 0.05;

// The per-marker errors of one kind ("landmarks", "icp", "attachments") as report.json lists
// them; null (fewer errors than markers) reads as NaN.
void read_errors(const json& markers, const char* kind, std::vector<double>& before,
                 std::vector<double>& after) {
  const auto value = [](const json& entry, const char* key) {
    const auto found = entry.find(key);
    return found != entry.end() && found->is_number() ? found->get<double>()
                                                      : std::numeric_limits<double>::quiet_NaN();
  };
  for (const json& entry : markers.at(kind)) {
    before.push_back(value(entry, "error_before_mm"));
    after.push_back(value(entry, "error_after_mm"));
  }
}

void read_report(const std::string& path, FitResult& result) {
  std::ifstream in(path);
  if (!in) throw FileError(path, "cannot be read");
  try {
    const json report = json::parse(in);
    const std::string status = report.at("status").get<std::string>();
    if (status != "finished" && status != "cancelled" && status != "diverged")
      throw FileError(path, "status \"" + status + "\" is not a fit's");
    result.cancelled = status == "cancelled";
    result.diverged = status == "diverged";
    result.stop_reason = report.at("stop_reason").get<std::string>();
    const json& markers = report.at("markers");
    read_errors(markers, "landmarks", result.before.landmarks, result.after.landmarks);
    read_errors(markers, "icp", result.before.icp, result.after.icp);
    read_errors(markers, "attachments", result.before.attachments, result.after.attachments);
  } catch (const json::exception& e) {
    throw FileError(path, std::string("not a fit report: ") + e.what());
  }
}

}  // namespace

OrganResult save_fit_outcome(const FitOutcome& outcome, const std::string& folder) {
  const FitOutputFiles files = prepare_fit_output_dir(folder);
  write_fit_outputs(
      files, FitRun{*outcome.fit_case, *outcome.input, *outcome.result, outcome.seconds, nullptr},
      nullptr);
  return {files.surface, files.tet_mesh, files.report};
}

FitOutcome read_fit_outcome(const OrganResult& files) {
  if (files.surface.empty() || files.tet_mesh.empty())
    throw FileError(files.tet_mesh.empty() ? files.surface : files.tet_mesh,
                    "the result is incomplete (it needs its surface and its tets)");
  Mesh tets = read_mesh(files.tet_mesh);
  if (!tets.has_tets()) throw FileError(files.tet_mesh, "holds no tets: not a fit result");
  const Mesh surface = read_mesh(files.surface);
  auto result = std::make_shared<FitResult>();
  result->x = Eigen::Map<const Eigen::VectorXd>(tets.vertices.data(), tets.vertices.size());
  // A separation's result (moved, not fitted) has no strains: then none are shown.
  const auto s = tets.cell_data.find("s");
  if (s != tets.cell_data.end() && s->second.cols() == 6 && s->second.rows() == tets.tets.rows()) {
    const Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> strains = s->second;
    result->s = Eigen::Map<const Eigen::VectorXd>(strains.data(), strains.size());
  }
  if (!files.report.empty()) read_report(files.report, *result);

  auto input = std::make_shared<FitInput>();
  tets.cell_data.clear();
  tets.point_data.clear();
  input->tet_mesh = std::move(tets);
  // The stored shapes are the result: embedded in the result's tets, the surface comes back as
  // it was written at x = those tets' positions (it is the template's own surface, which the
  // tets may only approximate when the template was remeshed).
  try {
    input->surface = embed_surface(surface, input->tet_mesh);
  } catch (const std::invalid_argument& e) {
    throw FileError(files.surface,
                    std::string("cannot be embedded in ") + files.tet_mesh + ": " + e.what());
  }
  if (input->surface.max_snap_distance > kMaxSurfaceGap * bounding_box_diagonal(surface.vertices))
    throw FileError(files.surface,
                    "is not the surface of " + files.tet_mesh + " (it lies outside the tets)");
  FitOutcome outcome;
  outcome.input = std::move(input);
  outcome.result = std::move(result);
  outcome.files = files;
  return outcome;
}

}  // namespace pf
