#pragma once
// `fit --estimate`: the template loaded (a surface meshed, as the fit would) to count what the
// fit's cost depends on, and the estimate printed as text or as one JSON object.
#include "core/meshing/tet_mesher.h"
#include "io/fit_case/fit_case.h"

#include <ostream>

namespace pf::cli {

// Throws pf::FileError or std::runtime_error naming the file, as the fit would.
void print_fit_estimate(const FitCase& fit_case, const TetMeshOptions& mesh_options, bool json,
                        std::ostream& out);

}  // namespace pf::cli
