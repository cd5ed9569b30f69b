#include "app/gui/fitting/fit_job.h"

#include "app/fit_job/fit_input_loading.h"
#include "app/fit_job/high_resolution_surface.h"

namespace pf {

FitJob load_fit_job(const std::string& case_path, std::ostream& notes) {
  return load_fit_job(read_fit_case(case_path), notes);
}

FitJob load_fit_job(FitCase fit_case, std::ostream& notes) {
  auto input = std::make_shared<const FitInput>(load_fit_input(fit_case, TetMeshOptions{}, notes));
  std::shared_ptr<const EmbeddedSurface> high_resolution;
  if (!fit_case.high_resolution_surface.empty()) {
    high_resolution = std::make_shared<const EmbeddedSurface>(
        embed_high_resolution_surface(fit_case.high_resolution_surface, input->tet_mesh, notes));
  }
  return {std::move(fit_case), std::move(input), std::move(high_resolution)};
}

}  // namespace pf
