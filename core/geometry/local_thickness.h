#pragma once
// How thick a closed surface's solid is at each vertex: the distance from the vertex, inwards
// along its normal, to where the ray leaves the solid. The thinnest sheet of a template decides
// how short the edges of a tet mesh of it must be to put tets, not slivers, across it.
#include "core/types/mesh.h"

#include <Eigen/Core>

namespace pf {

// One value per vertex (mm): the distance along the inward area-weighted vertex normal to the
// first other triangle the ray hits. Infinity where it hits none (an open surface) and for an
// unused vertex. Needs outward triangles. Throws std::invalid_argument for a surface without
// triangles.
Eigen::VectorXd inward_local_thickness(const Vertices& vertices, const Triangles& triangles);

// The q-quantile (0..1) of the finite values, by nearest rank; infinity when there are none.
double finite_quantile(const Eigen::VectorXd& values, double q);

}  // namespace pf
