#pragma once
// Plastic strains as a user gives them: the six numbers of one Fp in the paper's order
// (Fp = [s1 s2 s3; s2 s4 s5; s3 s5 s6]), or a field file with one row of six per tet.
#include "core/fem/plastic_strain.h"
#include "core/types/mesh.h"

#include <Eigen/Core>

#include <string>

namespace pf {

// Six numbers separated by spaces or commas. Throws std::invalid_argument naming `option` for
// another count, a word that is not a finite number, or an Fp that is not positive definite.
Vector6d parse_plastic_strain(const std::string& text, const std::string& option);

// The cell array "s" (6 components) of the tet mesh in `path`, tet-major (s[6 t + k]). Its tets
// must be the template's (same count and vertices), every Fp positive definite. Throws
// pf::FileError naming `path` (and `template_path` when the tets differ).
Eigen::VectorXd read_plastic_strain_field(const std::string& path, const Tetrahedra& template_tets,
                                          const std::string& template_path);

}  // namespace pf
