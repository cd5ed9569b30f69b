#pragma once
// Rejects template tet meshes the FEM model cannot use: tets with zero, negative or (relative to
// their size) vanishing volume would divide by zero or flip the elastic energy.
#include "core/types/mesh.h"

#include <string>
#include <vector>

namespace pf {

// Indices of the tets whose signed volume is <= relative_tolerance * (longest edge)^3.
std::vector<int> degenerate_or_inverted_tets(const Vertices& vertices, const Tetrahedra& tets,
                                             double relative_tolerance = 1e-10);

// Throws std::invalid_argument naming `what`, how many tets are bad and (the first of) their
// indices, when a tet is degenerate or inverted, a vertex index is out of range or there are no
// tets at all.
void require_valid_tets(const Vertices& vertices, const Tetrahedra& tets, const std::string& what);

}  // namespace pf
