#pragma once
// The part of a tet mesh that a contact solve may move (paper §4.1.4): the tets next to the
// contact area grown by k rings of tets, and which of their vertices are free (every tet around
// them is in the region) rather than held by the rest of the mesh.
#include "core/types/mesh.h"

#include <vector>

namespace pf {

class TetNeighbourhoods {
 public:
  TetNeighbourhoods(const Tetrahedra& tets, int vertex_count);

  // Ring 0 is every tet with a corner among `seed_vertices`; ring r + 1 adds every tet sharing a
  // vertex with ring r. Sorted tet indices. Throws std::invalid_argument for rings < 0 or a
  // vertex out of range.
  std::vector<int> grown_region(const std::vector<int>& seed_vertices, int rings) const;

  // Vertices of the region whose tets all belong to the region, sorted.
  std::vector<int> free_vertices(const std::vector<int>& region_tets) const;

  // The tets around vertex v.
  const int* tets_begin(int v) const { return tet_ids_.data() + offsets_[v]; }
  const int* tets_end(int v) const { return tet_ids_.data() + offsets_[v + 1]; }

  int vertex_count() const { return static_cast<int>(offsets_.size()) - 1; }

 private:
  Tetrahedra tets_;
  std::vector<int> offsets_;  // per vertex, into tet_ids_ (compressed rows)
  std::vector<int> tet_ids_;
};

// The vertices of some triangles (rows of `triangles`), sorted and unique.
std::vector<int> triangle_vertices(const Triangles& triangles, const std::vector<int>& rows);

}  // namespace pf
