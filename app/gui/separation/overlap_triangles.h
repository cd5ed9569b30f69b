#pragma once
// Which surface triangles of each muscle overlap another organ: the highlight the app draws on
// the meshes before and after the separation. Qt-free; the queries are core's
// (core/contact/penetration_detection.h), independent of the report's counts.
#include "app/fit_job/muscle_separation.h"

#include <vector>

namespace pf {

// Per muscle of `input` at positions `shapes[i]` (its tet-mesh vertices): the rows of its
// boundary triangles inside or crossing another muscle (at its shape) or a bone, sorted.
std::vector<std::vector<int>> overlapping_triangles(const SeparationInput& input,
                                                    const std::vector<Vertices>& shapes);

}  // namespace pf
