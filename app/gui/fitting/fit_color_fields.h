#pragma once
// The fields the 3D view paints on a fit's result (paper Fig. 1d-e): how far the result lies
// from the template, and how much the plastic strain stretches each tet.
#include "core/types/mesh.h"

#include <Eigen/Core>

namespace pf {

// Per vertex of `result` (the tet mesh's vertices moved), its distance in mm to the template's
// boundary surface (tet_mesh.triangles at tet_mesh.vertices); NaN for the interior vertices,
// which no surface shows (and which would widen the colour range).
Eigen::VectorXd distance_to_template_surface(const Mesh& tet_mesh, const Vertices& result);

// Per boundary triangle of `tet_mesh` (its rows of triangles), the value of the tet it bounds.
Eigen::VectorXd per_boundary_triangle(const Mesh& tet_mesh, const Eigen::VectorXd& per_tet);

}  // namespace pf
