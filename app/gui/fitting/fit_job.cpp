#include "app/gui/fitting/fit_job.h"

// The CLI's template and strain loading, linked from its sources until they move into a
// Qt-free library of their own.
#include "app/cli/plastic_strain_input.h"
#include "app/cli/template_loading.h"

namespace pf {

FitJob load_fit_job(const std::string& case_path, std::ostream& notes) {
  FitJob job{read_fit_case(case_path), nullptr};
  Mesh tet_mesh = cli::load_template_tet_mesh(job.fit_case.template_path, TetMeshOptions{}, notes);
  Eigen::VectorXd initial_s;
  if (!job.fit_case.resume_from.empty()) {
    initial_s = cli::read_plastic_strain_field(job.fit_case.resume_from, tet_mesh.tets,
                                               job.fit_case.template_path);
  }
  job.input = std::make_shared<const FitInput>(
      fit_input(job.fit_case, std::move(tet_mesh), std::move(initial_s)));
  return job;
}

}  // namespace pf
