#pragma once
// The boundary of a tetrahedral mesh and its link to the surface triangles: which tet face
// carries each boundary triangle (markers on the surface become material points of that tet).
#include "core/types/mesh.h"

#include <Eigen/Core>

#include <vector>

namespace pf {

// Local face k of a tet is the face opposite corner k; these corner orders face outwards for a
// tet of positive signed volume.
constexpr int kTetFaceCorners[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

struct TetFace {
  int tet = -1;
  int face = -1;  // local face index 0..3, opposite corner `face`
};

// Vertex indices of a tet face in the outward order of kTetFaceCorners.
Eigen::Vector3i tet_face_vertices(const Tetrahedra& tets, const TetFace& face);

// Faces that belong to exactly one tet, in the order tets and faces are visited.
std::vector<TetFace> tet_boundary_faces(const Tetrahedra& tets);

// The same faces as outward triangles (vertex indices), for a tet mesh without stored surface.
Triangles boundary_triangles(const Tetrahedra& tets);

// For each row of mesh.triangles, the tet face with the same three vertices. Throws
// std::invalid_argument naming the first triangle that is not a boundary face of the tets.
std::vector<TetFace> boundary_face_tets(const Mesh& mesh);

}  // namespace pf
