#pragma once
// Removal of the overlaps between fitted muscles (paper §4.1.4): for each muscle, in order, the
// triangles inside the muscles before it and inside the fixed bones are found, the tets next to
// them on both sides are grown by k rings, and an FEM contact solve on just those tets (the rest
// of each mesh held as Dirichlet boundary) pushes the surfaces apart to a small gap. Elasticity
// is the stable neo-Hookean model with each muscle's input shape as its rest shape.
//
// Contact is resolved by an outer loop over contact sets: every surface vertex of a muscle inside
// another organ or closer to it than the gap is paired with its closest point there; the two are
// pulled by stiff zero-length springs to points one gap apart along the push direction (the
// bisector of the two surfaces' normals between muscles, the closest-point direction off a
// bone), half way each when both can move (same material on both sides), all the way when the
// other side is a bone or held; tangentially each point keeps its place for that iteration. The
// equilibrium (Newton, CHOLMOD, no inverted tet ever accepted) is solved, closest points are
// recomputed, and the loop repeats until no vertex is short of the gap and the contact set is
// stable. A vertex once in contact stays in contact, so the surfaces end up touching at the gap.
// Bones are handled one-sidedly (muscle vertices off the bone): a bone vertex can still poke
// between muscle vertices where the bone is curved more sharply than the muscle's mesh resolves
// (its sagitta over a muscle edge exceeds the gap); the after-figures report it.
#include "core/geometry/tet_quality.h"
#include "core/types/mesh.h"

#include <string>
#include <vector>

namespace pf {

struct SeparationSettings {
  int rings = 5;     // rings of tets around the contact area that may move
  double gap = 0.0;  // mm between separated surfaces; 0: a tenth of the mean surface edge length
  int max_contact_iterations = 20;
  double poisson_ratio = 0.45;
  // Contact springs per vertex: this times Young's modulus times the mean edge length, so that
  // they hold their points to ~1e-3 of the push against the elastic response of the region.
  double contact_stiffness = 1e3;
};

// The overlap of one organ pair.
struct Overlap {
  int first_triangles = 0;   // triangles of the first inside the second or crossing its surface
  int second_triangles = 0;  // and of the second in the first
  double max_depth = 0.0;    // mm: the deepest vertex of either inside the other
  bool any() const { return first_triangles > 0 || second_triangles > 0; }
};

struct PairSeparation {
  int first = -1;   // muscle index
  int second = -1;  // muscle index, or bone index when against_bone
  bool against_bone = false;
  Overlap before;       // at the input shapes
  Overlap after;        // at the separated shapes
  long tets_moved = 0;  // tets of the regions grown around this pair's overlap, both sides
  double first_max_displacement = 0.0;   // mm, over the first's region for this pair
  double second_max_displacement = 0.0;  // mm, 0 for a bone
  double min_dihedral_before = 0.0;      // degrees, over the pair's region tets
  double min_dihedral_after = 0.0;
  int contact_iterations = 0;  // outer iterations of the solve that handled this pair
  std::string note;            // empty, or why the separation is incomplete
};

struct MuscleSeparation {
  Vertices vertices;  // separated positions, in the input's vertex order
  long tets_moved = 0;
  double max_displacement = 0.0;  // mm
  TetQuality before, after;
};

struct SeparationResult {
  std::vector<MuscleSeparation> muscles;
  std::vector<PairSeparation> pairs;  // every muscle pair, then every muscle-bone pair
  double gap = 0.0;                   // mm, the gap used
  bool separated() const;             // no pair overlaps afterwards
};

// `muscles`: tet meshes with their boundary in `triangles` (each a boundary face of the tets);
// `bones`: closed surfaces that do not move. Throws std::invalid_argument for a muscle without
// tets, with degenerate or inverted tets or an open boundary, and for an open bone surface, naming
// which one; a solve that stops early is reported in the pair's note, with the last shape that
// has no inverted tet.
SeparationResult separate_muscles(const std::vector<Mesh>& muscles, const std::vector<Mesh>& bones,
                                  const SeparationSettings& settings = {});

}  // namespace pf
