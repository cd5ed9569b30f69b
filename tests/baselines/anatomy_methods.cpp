#include "tests/baselines/anatomy_methods.h"

#include "app/fit_job/fit_input_loading.h"
#include "app/fit_job/fit_outputs.h"
#include "core/geometry/embedded_surface.h"
#include "core/fit/similarity_alignment.h"
#include "core/geometry/tet_quality.h"
#include "core/numerics/stopwatch.h"
#include "io/fit_case/fit_case.h"
#include "io/mesh/mesh_io.h"
#include "tests/baselines/laplacian_deformation.h"
#include "tests/baselines/nonrigid_icp.h"

#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace pf::baselines {

namespace {

Mesh surface_of(const Mesh& tet_mesh, const Vertices& vertices) {
  Mesh surface;
  surface.triangles = tet_mesh.triangles;
  surface.vertices = vertices.topRows(tet_mesh.triangles.maxCoeff() + 1);
  return surface;
}

FitInput fit_job_input(const AnatomyCase& c, const LayoutMarkers& layout,
                       const std::string& work_dir) {
  if (c.template_tets.tets.rows() > 0) {
    FitInput input;
    input.tet_mesh = c.template_tets;
    input.surface =
        embed_surface(surface_of(c.template_tets, c.template_tets.vertices), c.template_tets);
    input.landmarks = layout.landmarks;
    input.icp_targets = layout.icp;
    return input;
  }
  std::filesystem::create_directories(work_dir);
  FitCase fit_case;
  fit_case.path = work_dir;
  fit_case.template_path = work_dir + "/template.obj";
  write_mesh(fit_case.template_path, c.template_surface);
  fit_case.markers.landmarks = layout.landmarks;
  for (const Eigen::Vector3d& z : layout.icp) fit_case.markers.icp.push_back({"", z, false});
  std::ostringstream notes;
  return load_fit_input(fit_case, TetMeshOptions{}, notes);
}

MethodRun run_deformation(const std::string& method, const MethodStart& start) {
  const Stopwatch watch;
  Deformation d;
  if (method == "nicp") {
    d = nonrigid_icp(start.aligned_surface, start.markers);
  } else {
    LaplacianDeformationOptions options;
    options.smoothness = method == "harmonic" ? Smoothness::harmonic : Smoothness::biharmonic;
    d = laplacian_deformation(start.aligned_surface, start.markers, options);
  }
  MethodRun run{method, start.aligned_surface, watch.seconds(), std::nullopt,
                std::to_string(d.iterations) + " iterations"};
  run.surface.vertices = d.vertices;
  return run;
}

MethodRun run_plasticfit(const std::string& method, const MethodStart& start,
                         const FitSettings& settings) {
  const Stopwatch watch;
  const FitResult result = fit_template(start.input, settings);
  const Vertices x = Eigen::Map<const Vertices>(result.x.data(), result.x.size() / 3, 3);
  MethodRun run{method, result_surface(start.input, result.x), watch.seconds(),
                tet_quality(x, start.input.tet_mesh.tets).min_dihedral_degrees,
                std::to_string(result.log.size()) + " iterations, " + result.stop_reason};
  return run;
}

}  // namespace

const std::vector<std::string>& method_names() {
  static const std::vector<std::string> names = {"similarity", "harmonic",   "biharmonic",
                                                 "nicp",       "plasticfit", "plasticfit-icp"};
  return names;
}

MethodStart method_start(const AnatomyCase& c, const LayoutMarkers& layout,
                         const std::string& work_dir) {
  MethodStart start;
  start.input = fit_job_input(c, layout, work_dir);
  // The template as given: the tets may be a remeshing of it (core/meshing/simulation_mesh.h).
  start.template_surface = start.input.surface.surface;
  const Stopwatch watch;
  start.alignment = align_template_to_markers(start.input.tet_mesh, start.input.landmarks,
                                              start.input.icp_targets);
  start.alignment_seconds = watch.seconds();
  start.aligned_surface = start.template_surface;
  start.aligned_surface.vertices = start.alignment.apply(start.template_surface.vertices);
  start.markers = surface_markers(start.template_surface, layout.landmarks, layout.icp);
  return start;
}

MethodRun run_method(const std::string& method, const MethodStart& start,
                     const FitSettings& settings) {
  if (method == "similarity") {
    const Vertices tets = start.alignment.apply(start.input.tet_mesh.vertices);
    return {method, start.aligned_surface, start.alignment_seconds,
            tet_quality(tets, start.input.tet_mesh.tets).min_dihedral_degrees, ""};
  }
  if (method == "harmonic" || method == "biharmonic" || method == "nicp")
    return run_deformation(method, start);
  if (method == "plasticfit") return run_plasticfit(method, start, settings);
  // The same fit without its landmark stage (FitSettings::landmark_stage): the landmarks only
  // guide the uniform stage and stay in the ICP stage at its low weight.
  if (method == "plasticfit-icp") {
    FitSettings icp_first = settings;
    icp_first.landmark_stage = false;
    return run_plasticfit(method, start, icp_first);
  }
  throw std::invalid_argument("unknown method '" + method + "'");
}

}  // namespace pf::baselines
