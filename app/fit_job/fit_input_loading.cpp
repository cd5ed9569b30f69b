#include "app/fit_job/fit_input_loading.h"

#include "app/fit_job/plastic_strain_input.h"
#include "app/fit_job/template_loading.h"

namespace pf {

FitInput load_fit_input(const FitCase& fit_case, const TetMeshOptions& mesh_options,
                        std::ostream& notes) {
  SimulationMesh mesh = load_template(fit_case.template_path, {mesh_options}, notes);
  Eigen::VectorXd initial_s;
  if (!fit_case.resume_from.empty()) {
    initial_s =
        read_plastic_strain_field(fit_case.resume_from, mesh.tets.tets, fit_case.template_path);
  }
  return fit_input(fit_case, std::move(mesh), std::move(initial_s));
}

}  // namespace pf
