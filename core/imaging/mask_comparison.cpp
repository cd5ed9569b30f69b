#include "core/imaging/mask_comparison.h"

#include "core/imaging/surface_voxelization.h"

namespace pf {

MaskComparison compare_surface_with_mask(const Mesh& surface, const BinaryMask& mask,
                                         double sample_spacing_mm, MaskRegion region) {
  const BinaryMask labels =
      voxelize_surface(surface.vertices, surface.triangles, mask.size, mask.voxel_to_lps);
  MaskComparison result;
  result.dice = dice_overlap(labels, mask);
  result.distances = surface_to_mask_distances(surface, mask, sample_spacing_mm, region);
  result.surface_ml = labels.count() * labels.voxel_volume() / 1000.0;
  result.mask_ml = mask.count() * mask.voxel_volume() / 1000.0;
  return result;
}

}  // namespace pf
