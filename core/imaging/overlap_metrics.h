#pragma once
// How well a fitted organ matches a reference segmentation: Dice overlap of label maps and
// symmetric surface distances, the figures segmentation papers report.
#include "core/imaging/binary_mask.h"
#include "core/types/mesh.h"

namespace pf {

// 2 |A ∩ B| / (|A| + |B|); 1 for two empty masks. Throws std::invalid_argument when the masks
// are not on the same grid (size and voxel-to-LPS matrix).
double dice_overlap(const BinaryMask& a, const BinaryMask& b);

// Symmetric distances between two surfaces in mm, over both surfaces by area: every point of
// A to the nearest point of B and every point of B to the nearest point of A, pooled and
// weighted by the area each sample stands for.
struct SurfaceDistances {
  double mean = 0.0;  // average symmetric surface distance
  double p95 = 0.0;   // 95th percentile of the pooled distances
  double max = 0.0;   // Hausdorff distance
};

// Each triangle is split into sub-triangles with edges at most `sample_spacing_mm`, sampled at
// their centroids, plus every vertex for the maximum. Throws std::invalid_argument for a
// surface without triangles, invalid indices or positions, or a spacing that is not positive.
SurfaceDistances surface_distances(const Mesh& a, const Mesh& b, double sample_spacing_mm);

// Which part of a mask's boundary is the organ's.
enum class MaskRegion {
  whole_boundary,
  // For an organ cut by the scan's crop planes: the boundary faces on the grid's border are
  // where the scan ends, not the organ, and a surface beyond the grid cannot be checked; both
  // are left out of the samples (and the border faces out of the surface measured to).
  inside_field_of_view,
};

// The same between a surface and the boundary of a mask (its voxel faces,
// mask_boundary_surface). Throws std::invalid_argument for an empty mask (or one with no
// boundary inside the field of view when that is the region).
SurfaceDistances surface_to_mask_distances(const Mesh& surface, const BinaryMask& mask,
                                           double sample_spacing_mm,
                                           MaskRegion region = MaskRegion::whole_boundary);

}  // namespace pf
