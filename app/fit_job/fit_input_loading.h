#pragma once
// The engine's input for a fit case as `plasticfit-cli fit` and the app build it: the template
// loaded (tets fit for simulation, TetGen run with the given options, the template's surface
// carried by them), the strains to resume from, and
// the case's markers on it. One function, so both give the same fit on the same case.
#include "core/fit/plastic_fit.h"
#include "core/meshing/tet_mesher.h"
#include "io/fit_case/fit_case.h"

#include <ostream>

namespace pf {

// Notes (a surface flipped to face outwards, ...) go to `notes`. Throws pf::FileError or
// std::runtime_error naming the file (the template, the result to resume from).
FitInput load_fit_input(const FitCase& fit_case, const TetMeshOptions& mesh_options,
                        std::ostream& notes);

}  // namespace pf
