#pragma once
// The inputs of the evaluation commands (labelmap, evaluate, sample-boundary): a closed organ
// surface and a reference organ mask, read and checked with errors that name the file.
#include "core/imaging/binary_mask.h"
#include "core/types/mesh.h"
#include "core/types/volume.h"

#include <string>

namespace pf::cli {

// A surface file, or a tet mesh (its boundary faces). Throws FileError naming the file when
// it holds no triangles.
Mesh read_organ_surface(const std::string& path);

// The surface as a label map on `grid`; an open surface is a FileError naming `path`.
BinaryMask label_map_on_grid(const Mesh& surface, const std::string& path, const Volume& grid);

// The organ in a mask or label map: every voxel above 0, its largest component, cavities
// filled (as templates are made, so ventricles count as brain). Throws FileError naming the
// file for a volume that is not a mask (values that are not a few integer labels, e.g. a scan)
// and for an empty one.
BinaryMask read_organ_mask(const std::string& path);

}  // namespace pf::cli
