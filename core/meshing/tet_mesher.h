#pragma once
// Tetrahedral meshing of a closed template surface with TetGen (paper §3.1).
#include "core/types/mesh.h"

namespace pf {

struct TetMeshOptions {
  // Largest tet volume in the surface's units cubed (mm³); 0 means no bound. Tets touching the
  // surface may exceed it: refining them would need points on the surface, which is kept.
  double max_volume = 0.0;
  // Radius-edge ratio bound of TetGen's quality refinement (-q); 0 turns refinement off.
  // TetGen's refinement is not guaranteed to stop below 1.0, so smaller values are refused.
  double min_ratio = 1.5;
  // Dihedral angle bound of the refinement in degrees (the second number of -q); 0 = none.
  // Tets next to the kept surface cannot always be refined, so this is a goal, not a bound;
  // 10 degrees keeps the FEM well conditioned on good surfaces at a modest tet count.
  double min_dihedral_degrees = 10.0;
};

// Tetrahedralizes the volume bounded by a surface that passes check_surface_for_meshing. The
// surface is kept exactly (TetGen -Y): the result holds the input vertices first, in input
// order and bit-identical, then the interior Steiner points; `triangles` are the input
// triangles (same order and orientation), each one the outward face of exactly one tet (see
// boundary_face_tets); every tet has positive signed volume.
// Throws std::invalid_argument for a bad surface or options, std::runtime_error when TetGen
// fails, both with a message saying why.
Mesh tetrahedralize_surface(const Vertices& vertices, const Triangles& triangles,
                            const TetMeshOptions& options = {});

}  // namespace pf
