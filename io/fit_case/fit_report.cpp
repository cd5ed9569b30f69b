#include "io/fit_case/fit_report.h"

#include "core/geometry/tet_quality.h"
#include "io/atomic_file.h"
#include "io/fit_case/fit_settings_json.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <limits>
#include <ostream>

namespace pf {

namespace {

using nlohmann::ordered_json;

ordered_json point_json(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

// NaN (written as null) if the engine reported fewer errors than markers.
double error_at(const std::vector<double>& errors, std::size_t i) {
  return i < errors.size() ? errors[i] : std::numeric_limits<double>::quiet_NaN();
}

ordered_json kind_summary(const MarkerErrors& before, const MarkerErrors& after,
                          const std::vector<double> MarkerErrors::*kind, std::size_t count) {
  ordered_json summary;
  summary["count"] = count;
  if (count == 0) return summary;
  summary["mean_before_mm"] = before.mean(before.*kind);
  summary["max_before_mm"] = before.max(before.*kind);
  summary["mean_after_mm"] = after.mean(after.*kind);
  summary["max_after_mm"] = after.max(after.*kind);
  return summary;
}

ordered_json pair_residuals(const std::vector<MarkerPair>& pairs, const std::vector<double>& before,
                            const std::vector<double>& after) {
  ordered_json list = ordered_json::array();
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    list.push_back({{"label", pairs[i].label},
                    {"template", point_json(pairs[i].template_point)},
                    {"target", point_json(pairs[i].target)},
                    {"error_before_mm", error_at(before, i)},
                    {"error_after_mm", error_at(after, i)}});
  }
  return list;
}

ordered_json icp_residuals(const FitInput& input, const std::vector<double>& before,
                           const std::vector<double>& after) {
  ordered_json list = ordered_json::array();
  for (std::size_t i = 0; i < input.icp_targets.size(); ++i) {
    list.push_back({{"label", i < input.icp_labels.size() ? input.icp_labels[i] : ""},
                    {"target", point_json(input.icp_targets[i])},
                    {"error_before_mm", error_at(before, i)},
                    {"error_after_mm", error_at(after, i)}});
  }
  return list;
}

ordered_json quality_json(const TetQuality& quality) {
  return {{"min_dihedral_degrees", quality.min_dihedral_degrees},
          {"inverted_tets", quality.inverted},
          {"volume_ml", quality.total_volume / 1000.0}};
}

// How many factorizations the line search's equilibria took: the cost of a line-search
// evaluation, which the fit's step policy is meant to keep near one.
ordered_json factorization_summary(std::vector<int> factorizations) {
  ordered_json summary = {{"count", factorizations.size()}};
  if (factorizations.empty()) return summary;
  std::sort(factorizations.begin(), factorizations.end());
  summary["median_factorizations"] = factorizations[factorizations.size() / 2];
  summary["max_factorizations"] = factorizations.back();
  return summary;
}

}  // namespace

std::string fit_status(const FitResult& result) {
  if (result.cancelled) return "cancelled";
  if (result.diverged) return "diverged";
  return "finished";
}

std::string fit_report_json(const FitRun& run) {
  const FitInput& input = run.input;
  const FitResult& result = run.result;
  const Mesh& tets = input.tet_mesh;
  ordered_json report;
  report["case"] = run.fit_case.path;
  report["template"] = run.fit_case.template_path;
  report["status"] = fit_status(result);
  report["stop_reason"] = result.stop_reason;
  report["iterations"] = result.log.size();
  report["clamp_events"] = result.clamp_events;
  report["total_seconds"] = run.total_seconds;
  ordered_json stages = ordered_json::array();
  for (const auto& [stage, seconds] : result.stage_seconds) {
    int iterations = 0;
    for (const FitIteration& it : result.log) iterations += it.stage == stage ? 1 : 0;
    stages.push_back({{"stage", stage}, {"iterations", iterations}, {"seconds", seconds}});
  }
  report["stages"] = stages;
  ordered_json phases;
  for (const auto& [phase, seconds] : result.phase_seconds) phases[phase] = seconds;
  report["phase_seconds"] = phases;
  report["line_search_equilibria"] = factorization_summary(result.line_search_factorizations);
  const MeshingReport& meshing = input.meshing;
  report["mesh"] = {{"vertices", tets.vertices.rows()},
                    {"tets", tets.tets.rows()},
                    {"boundary_triangles", tets.triangles.rows()},
                    {"remeshed", meshing.remeshed},
                    {"given_min_dihedral", meshing.given_min_dihedral},
                    {"edge_length_mm", meshing.edge_length_mm},
                    {"thinnest_mm", meshing.thinnest_mm}};
  const Eigen::Index n = tets.vertices.rows();
  const Vertices after = Eigen::Map<const Vertices>(result.x.data(), n, 3);
  report["tet_quality"] = {{"before", quality_json(tet_quality(tets.vertices, tets.tets))},
                           {"after", quality_json(tet_quality(after, tets.tets))}};
  report["errors"] = {
      {"landmarks",
       kind_summary(result.before, result.after, &MarkerErrors::landmarks, input.landmarks.size())},
      {"icp",
       kind_summary(result.before, result.after, &MarkerErrors::icp, input.icp_targets.size())},
      {"attachments", kind_summary(result.before, result.after, &MarkerErrors::attachments,
                                   input.attachments.size())}};
  report["markers"] = {{"landmarks", pair_residuals(input.landmarks, result.before.landmarks,
                                                    result.after.landmarks)},
                       {"icp", icp_residuals(input, result.before.icp, result.after.icp)},
                       {"attachments", pair_residuals(input.attachments, result.before.attachments,
                                                      result.after.attachments)}};
  if (run.high_resolution_surface) {
    const CarriedSurface& surface = *run.high_resolution_surface;
    report["high_resolution_surface"] = {{"path", surface.path},
                                         {"vertices", surface.vertices},
                                         {"max_snap_distance_mm", surface.max_snap_distance}};
  }
  if (!run.fit_case.resume_from.empty()) report["resumed_from"] = run.fit_case.resume_from;
  // As the case gave them (0: derive from the template) and as the fit used them.
  report["settings"] = {{"given", fit_settings_json(run.fit_case.settings)},
                        {"used", fit_settings_json(result.settings)}};
  return report.dump(2) + "\n";
}

void write_fit_report(const std::string& path, const FitRun& run) {
  const std::string text = fit_report_json(run);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace pf
