#include "app/gui/fitting/fit_job.h"

#include "app/fit_job/fit_input_loading.h"

namespace pf {

FitJob load_fit_job(const std::string& case_path, std::ostream& notes) {
  return load_fit_job(read_fit_case(case_path), notes);
}

FitJob load_fit_job(FitCase fit_case, std::ostream& notes) {
  auto input = std::make_shared<const FitInput>(load_fit_input(fit_case, TetMeshOptions{}, notes));
  return {std::move(fit_case), std::move(input)};
}

}  // namespace pf
