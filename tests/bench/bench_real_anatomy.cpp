// Benchmark (not a test): real-data accuracy of PlasticFit against the classical deformations
// (issue 14), one table. Every method starts from the fit's similarity alignment to the same
// markers; the cases are the cross-subject brain, the kidneys left -> right in the CT and the MR
// of tests/data/totalsegmentator (scored inside the field of view), the synthetic kidney with a
// known map, and a rigidly moved copy of each (scan and markers moved: "moved" is how far the
// result is from the unmoved case's result moved, over the result's size).
// Usage: bench_real_anatomy [--case brain,kidney-mr-moved,...] [--layout slices-centres,...]
//                           [--method harmonic,plasticfit,...]
// Cases: synthetic-kidney, kidney-mr, kidney-ct, brain, each also "<case>-moved". Layouts:
// slices-faces, slices-centres, sparse-faces, sparse-centres (synthetic: known-300). Methods:
// similarity, harmonic, biharmonic, nicp, plasticfit, plasticfit-icp (no landmark stage).
// Default: all.
#include "core/numerics/openblas_kernels.h"
#include "core/numerics/stopwatch.h"
#include "tests/baselines/anatomy_cases.h"
#include "tests/baselines/anatomy_methods.h"
#include "tests/baselines/anatomy_scores.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace {

using pf::baselines::AnatomyCase;

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> items;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

bool chosen(const std::vector<std::string>& choice, const std::string& name) {
  return choice.empty() || std::find(choice.begin(), choice.end(), name) != choice.end();
}

// The original cases by name, made only when asked for (the brain template takes a while).
AnatomyCase make_case(const std::string& name) {
  const std::string data = PLASTICFIT_TEST_DATA;
  if (name == "brain") return pf::baselines::brain_case(data);
  if (name == "kidney-ct")
    return pf::baselines::kidney_case(name, data + "/totalsegmentator/example_seg.nii.gz");
  if (name == "kidney-mr")
    return pf::baselines::kidney_case(name, data + "/totalsegmentator/example_seg_mr.nii.gz");
  if (name == "synthetic-kidney") return pf::baselines::synthetic_kidney_case();
  throw std::invalid_argument("unknown case '" + name + "'");
}

// The scan's rigid motion of every moved copy: 20 degrees about an oblique axis and 48 mm.
Eigen::Isometry3d scan_motion() {
  return Eigen::Translation3d(25, -40, 15) *
         Eigen::AngleAxisd(20.0 * M_PI / 180.0, Eigen::Vector3d(1, 2, 3).normalized());
}

double size_of(const pf::Mesh& surface) {
  return (surface.vertices.colwise().maxCoeff() - surface.vertices.colwise().minCoeff()).norm();
}

}  // namespace

int main(int argc, char** argv) {
  pf::restart_with_openblas_kernels_for_this_cpu(argv);
  std::vector<std::string> cases, layouts, methods;
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string flag = argv[a];
    if (flag == "--case")
      cases = split(argv[a + 1]);
    else if (flag == "--layout")
      layouts = split(argv[a + 1]);
    else if (flag == "--method")
      methods = split(argv[a + 1]);
    else {
      std::fprintf(stderr, "unknown option %s (see the usage in bench_real_anatomy.cpp)\n",
                   argv[a]);
      return 1;
    }
  }
  if (argc % 2 == 0) {
    std::fprintf(stderr,
                 "usage: bench_real_anatomy [--case LIST] [--layout LIST] [--method LIST]\n");
    return 1;
  }
  const std::filesystem::path work = std::filesystem::temp_directory_path() /
                                     ("pf-bench-real-anatomy-" + std::to_string(getpid()));
  const pf::Stopwatch total;

  std::printf("%-24s %-15s %8s %-10s %7s %6s %6s %6s %6s %6s %6s %6s %6s %8s %7s  %s\n", "case",
              "layout", "lm+icp", "method", "Dice", "mean", "p95", "max", "ICPavg", "ICPmax", "LM",
              "vertex", "dihed", "moved", "s", "note");
  // Unmoved results by (case, layout, method), to compare the moved copies with.
  std::map<std::tuple<std::string, std::string, std::string>, pf::Mesh> results;
  // The quick cases first: the brain's fits take longest.
  for (const std::string base : {"synthetic-kidney", "kidney-mr", "kidney-ct", "brain"}) {
    const bool plain = chosen(cases, base), moved = chosen(cases, base + std::string("-moved"));
    if (!plain && !moved) continue;
    const AnatomyCase original = make_case(base);
    std::vector<AnatomyCase> runs;
    if (plain) runs.push_back(original);
    if (moved) runs.push_back(pf::baselines::moved_copy(original, scan_motion()));
    for (const AnatomyCase& c : runs) {
      for (const pf::baselines::LayoutMarkers& layout : pf::baselines::marker_layouts(c)) {
        if (!chosen(layouts, layout.layout)) continue;
        const pf::baselines::MethodStart start =
            pf::baselines::method_start(c, layout, (work / c.name / layout.layout).string());
        const std::string markers =
            std::to_string(layout.landmarks.size()) + "+" + std::to_string(layout.icp.size());
        for (const std::string& method : pf::baselines::method_names()) {
          if (!chosen(methods, method)) continue;
          const pf::baselines::MethodRun run = pf::baselines::run_method(method, start);
          const pf::baselines::Scores s =
              pf::baselines::score_result(c, layout, start.markers, run.surface);
          std::string moved_by = "-";
          if (c.motion) {
            const auto unmoved = results.find({c.moved_from, layout.layout, method});
            if (unmoved != results.end()) {
              const pf::Vertices expected =
                  (unmoved->second.vertices * c.motion->linear().transpose()).rowwise() +
                  c.motion->translation().transpose();
              char text[32];
              std::snprintf(text, sizeof text, "%.1e",
                            (run.surface.vertices - expected).rowwise().norm().maxCoeff() /
                                size_of(unmoved->second));
              moved_by = text;
            }
          } else {
            results[{c.name, layout.layout, method}] = run.surface;
          }
          char vertex[16] = "-", dihedral[16] = "-";
          if (s.vertex_error_mean)
            std::snprintf(vertex, sizeof vertex, "%.2f", *s.vertex_error_mean);
          if (run.min_dihedral_degrees)
            std::snprintf(dihedral, sizeof dihedral, "%.1f", *run.min_dihedral_degrees);
          std::printf(
              "%-24s %-15s %8s %-10s %7.4f %6.2f %6.2f %6.2f %6.3f %6.2f %6.2f %6s %6s %8s %7.1f  "
              "%s\n",
              c.name.c_str(), layout.layout.c_str(), markers.c_str(), method.c_str(), s.dice,
              s.distances.mean, s.distances.p95, s.distances.max, s.icp_mean, s.icp_max,
              s.landmark_mean, vertex, dihedral, moved_by.c_str(), run.seconds, run.note.c_str());
          std::fflush(stdout);
        }
      }
    }
  }
  std::filesystem::remove_all(work);
  std::printf(
      "Dice on the subject's grid; mean/p95/max: symmetric surface distance (mm) to the subject's "
      "mask boundary (kidneys: inside the field of view; synthetic: to the truth surface); "
      "ICPavg/ICPmax: markers to the result (mm); LM: landmark error (mm); vertex: mean distance "
      "of each vertex to its known image (mm); dihed: smallest tet dihedral angle (degrees); "
      "moved: moved copy vs the moved result (of the size); s: seconds. Total %.0f s.\n",
      total.seconds());
  return 0;
}
