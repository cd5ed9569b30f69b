#pragma once
// A closed triangle surface as a binary label map on a volume's grid: what a fitted organ looks
// like to the tools that read segmentations, and what overlap with a reference mask (Dice) is
// computed on. The grid may be oblique and anisotropic; only its voxel-to-LPS matrix is used.
#include "core/imaging/binary_mask.h"
#include "core/types/mesh.h"
#include "core/types/volume.h"

#include <Eigen/Core>

#include <array>

namespace pf {

// Marks every voxel whose centre is inside the surface (non-zero winding number), tested
// exactly: a ray along each voxel row crosses each triangle or not by exact orientation
// predicates, with a symbolic perturbation of the ray deciding rays through vertices and edges,
// so a shared edge or vertex is crossed exactly once. Centres on the surface itself may fall
// either way. Throws std::invalid_argument for a surface that is not closed and consistently
// oriented (every edge traversed as often in one direction as in the other), for invalid
// indices or positions, and for a singular grid matrix.
BinaryMask voxelize_surface(const Vertices& vertices, const Triangles& triangles,
                            const std::array<int, 3>& size, const Eigen::Matrix4d& voxel_to_lps);

// On the grid (size and voxel_to_lps) of `grid`; its voxel values are not used.
BinaryMask voxelize_surface(const Mesh& surface, const Volume& grid);

}  // namespace pf
