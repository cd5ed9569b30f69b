#pragma once
// The boundary of a binary mask as the voxel faces between inside and outside: the surface a
// segmentation really describes (no smoothing), for surface distances to a reference mask.
#include "core/imaging/binary_mask.h"
#include "core/types/mesh.h"

namespace pf {

// Every face between an inside voxel and an outside one (or the grid's border) as two
// triangles facing outwards, in LPS mm, corners shared between faces. The result is closed and
// consistently oriented (it may be non-manifold where voxels touch along an edge only), so
// voxelize_surface of it on the mask's grid gives the mask back.
Mesh mask_boundary_surface(const BinaryMask& mask);

}  // namespace pf
