#include "app/fit_job/fit_outputs.h"

#include "app/fit_job/output_folder.h"
#include "core/fem/principal_stretches.h"
#include "io/mesh/mesh_io.h"

#include <stdexcept>

namespace pf {

FitOutputFiles prepare_fit_output_dir(const std::string& dir) {
  const std::vector<std::string> paths = prepare_output_files(
      dir, {"result.obj", "result.vtu", "report.json", "fit.log", "result_highres.obj"});
  return {paths[0], paths[1], paths[2], paths[3], paths[4]};
}

Mesh result_surface(const FitInput& input, const Eigen::VectorXd& x) {
  if (input.surface.surface.vertices.rows() == 0) {
    throw std::invalid_argument("the fit input carries no template surface");
  }
  const Vertices positions = Eigen::Map<const Vertices>(x.data(), x.size() / 3, 3);
  return deformed_surface(input.surface, input.tet_mesh, positions);
}

Mesh result_tet_mesh(const Mesh& template_tets, const FitResult& result) {
  const Eigen::Index n = template_tets.vertices.rows();
  const Eigen::Index tets = template_tets.tets.rows();
  Mesh mesh;
  mesh.vertices = Eigen::Map<const Vertices>(result.x.data(), n, 3);
  mesh.tets = template_tets.tets;
  mesh.triangles = template_tets.triangles;
  mesh.cell_data["s"] = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>>(
      result.s.data(), tets, 6);
  const PrincipalStretches stretches = principal_stretches(result.s);
  mesh.cell_data["principal_stretches"] = stretches;
  mesh.cell_data["stretch_ratio"] = stretch_ratios(stretches);
  return mesh;
}

void write_fit_outputs(const FitOutputFiles& files, const FitRun& run,
                       const EmbeddedSurface* high_resolution) {
  const Mesh tets = result_tet_mesh(run.input.tet_mesh, run.result);
  write_mesh(files.surface, result_surface(run.input, run.result.x));
  write_mesh(files.tet_mesh, tets);
  if (high_resolution) {
    write_mesh(files.high_resolution,
               deformed_surface(*high_resolution, run.input.tet_mesh, tets.vertices));
  }
  write_fit_report(files.report, run);
}

}  // namespace pf
