#pragma once
// A closed, smooth organ surface from a mask or probability map: how templates (and the demo's
// brain template) are made from segmentations.
#include "core/geometry/similarity_transform.h"
#include "core/imaging/binary_mask.h"
#include "core/types/mesh.h"

namespace pf {

struct MaskSurfaceOptions {
  double smoothing_mm = 2.0;   // Gaussian sigma applied to the mask before iso-surfacing
  double resample_mm = 2.0;    // grid spacing of the iso-surface
  int target_vertices = 3000;  // decimate to about this many vertices (0: keep all)
};

// The boundary of the mask's largest component with its cavities filled, in LPS mm, as one
// closed manifold shell of near-equilateral, outward-facing triangles (iso-surface, decimation,
// smoothing, then isotropic remeshing). Throws std::runtime_error otherwise.
Mesh mask_surface(const BinaryMask& mask, const MaskSurfaceOptions& options);

// The uniform scale about the centroid and the translation that give the solid `own` (the
// template's mask) the centroid and the volume of `target`: a first placement of a template
// over a patient's organ (`surface --align-to`).
SimilarityTransform centroid_and_volume_placement(const BinaryMask& own, const BinaryMask& target);

}  // namespace pf
