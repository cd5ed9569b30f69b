#pragma once
// Topological checks of a triangle surface: what the tet mesher needs (closed, manifold,
// consistently oriented, one shell) and what a user must be told when a template is not.
#include "core/types/mesh.h"

#include <string>

namespace pf {

struct SurfaceTopology {
  long boundary_edges = 0;         // edges with one triangle: holes
  long non_manifold_edges = 0;     // edges with three or more triangles
  long inconsistent_edges = 0;     // edges traversed twice in the same direction
  long non_manifold_vertices = 0;  // vertices whose triangle fan is not one disc
  long unused_vertices = 0;
  long degenerate_triangles = 0;  // repeated vertex index or zero area
  int components = 0;             // connected shells (over shared edges)
  int euler_characteristic = 0;   // V - E + F of the used part

  bool closed_manifold() const {
    return boundary_edges == 0 && non_manifold_edges == 0 && inconsistent_edges == 0 &&
           non_manifold_vertices == 0 && degenerate_triangles == 0;
  }
  // "closed manifold shell of genus 0" or a list of the problems found.
  std::string describe() const;
};

SurfaceTopology analyze_surface(const Vertices& vertices, const Triangles& triangles);

// Signed volume enclosed by a closed surface (positive when triangles face outwards).
double enclosed_volume(const Vertices& vertices, const Triangles& triangles);

}  // namespace pf
