#pragma once
// How well an organ surface matches a reference mask, as `plasticfit-cli evaluate` and the
// accuracy benchmark report it: Dice on the mask's grid, surface distances to its boundary and
// both volumes.
#include "core/imaging/binary_mask.h"
#include "core/imaging/overlap_metrics.h"
#include "core/types/mesh.h"

namespace pf {

struct MaskComparison {
  double dice = 0.0;
  SurfaceDistances distances;
  double surface_ml = 0.0;  // the surface's label map on the mask's grid
  double mask_ml = 0.0;
};

// The surface voxelized on the mask's grid against the mask, and its distances to the mask's
// boundary (samples every `sample_spacing_mm`) over `region`. Throws std::invalid_argument for
// a surface that is not closed, an empty mask or a spacing that is not positive.
MaskComparison compare_surface_with_mask(const Mesh& surface, const BinaryMask& mask,
                                         double sample_spacing_mm,
                                         MaskRegion region = MaskRegion::whole_boundary);

}  // namespace pf
