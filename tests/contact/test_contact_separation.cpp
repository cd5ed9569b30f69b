// Interpenetration removal (paper §4.1.4) on spindle muscles built in code: after separation no
// surface point of one organ is inside another (by the tests' own ray parity), nothing outside
// the grown contact regions moved, the push matches the overlap, and no tet inverted.
#include "core/contact/contact_region.h"
#include "core/contact/contact_separation.h"
#include "core/contact/penetration_detection.h"
#include "separation_cases.h"
#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace pf {
namespace {

using test::spindle_at;
using test::surface_points_inside;

constexpr int kLengthCells = 24;
constexpr int kCrossCells = 6;

Mesh spindle_beside(double y) { return spindle_at({0.0, y, 0.0}, kLengthCells, kCrossCells); }

Mesh moved(const Mesh& mesh, const Vertices& vertices) {
  Mesh out = mesh;
  out.vertices = vertices;
  return out;
}

// The vertices allowed to move when `a` is separated from `b`: the free vertices of a's tets
// around its triangles inside b, grown by `rings`.
std::vector<char> movable_vertices(const Mesh& a, const Mesh& b, int rings) {
  const Penetration p =
      penetration_into(a.vertices, a.triangles, ClosedSurface(b.vertices, b.triangles));
  const TetNeighbourhoods n(a.tets, static_cast<int>(a.vertices.rows()));
  std::vector<char> movable(a.vertices.rows(), 0);
  for (const int v :
       n.free_vertices(n.grown_region(triangle_vertices(a.triangles, p.triangles), rings)))
    movable[v] = 1;
  return movable;
}

// Vertices that moved although they are not movable, and how many moved at all.
std::pair<int, int> moved_vertices(const Mesh& before, const Vertices& after,
                                   const std::vector<char>& movable) {
  int outside = 0, total = 0;
  for (Eigen::Index v = 0; v < after.rows(); ++v) {
    const double d = (after.row(v) - before.vertices.row(v)).norm();
    if (d > 0.0) ++total;
    if (!movable[v] && d > 1e-12) ++outside;
  }
  return {outside, total};
}

TEST(PenetrationDetection, FindsTheTrianglesAndDepthOfTwoOverlappingSpheres) {
  Mesh a = test::icosphere(3, 10.0), b = test::icosphere(3, 10.0);
  b.vertices.col(0).array() += 17.0;  // 3 mm overlap along x
  const ClosedSurface sb(b.vertices, b.triangles);
  const Penetration p = penetration_into(a.vertices, a.triangles, sb);
  EXPECT_GT(p.triangles.size(), 10u);
  EXPECT_FALSE(p.vertices.empty());
  // The deepest vertex of a (at x = 10) is 3 mm inside b, less the icosphere's facets.
  EXPECT_NEAR(p.max_depth, 3.0, 0.15);
  for (const int v : p.vertices) EXPECT_GT(a.vertices(v, 0), 6.9);

  Mesh far = test::icosphere(2, 10.0);
  far.vertices.col(0).array() += 25.0;
  const Penetration none =
      penetration_into(a.vertices, a.triangles, ClosedSurface(far.vertices, far.triangles));
  EXPECT_TRUE(none.triangles.empty());
  EXPECT_EQ(none.max_depth, 0.0);
}

TEST(PenetrationDetection, RefusesAnOpenSurface) {
  Mesh open = test::icosphere(1, 5.0);
  open.triangles.conservativeResize(open.triangles.rows() - 1, 3);
  EXPECT_THROW(ClosedSurface(open.vertices, open.triangles), std::invalid_argument);
}

TEST(ContactRegion, GrowsByRingsOfVertexNeighboursAndFreesOnlyInnerVertices) {
  const Mesh box = spindle_beside(0.0);
  const TetNeighbourhoods n(box.tets, static_cast<int>(box.vertices.rows()));
  const std::vector<int> seed = triangle_vertices(box.triangles, {0});
  const std::vector<int> ring0 = n.grown_region(seed, 0);
  for (const int t : ring0) {
    bool touches = false;
    for (int a = 0; a < 4; ++a)
      touches = touches || std::count(seed.begin(), seed.end(), box.tets(t, a)) > 0;
    EXPECT_TRUE(touches);
  }
  const std::vector<int> ring2 = n.grown_region(seed, 2);
  EXPECT_GT(ring2.size(), n.grown_region(seed, 1).size());
  EXPECT_TRUE(std::includes(ring2.begin(), ring2.end(), ring0.begin(), ring0.end()));
  // Ring-0 tets touch the seed, so the seed's vertices are free once one more ring is added.
  const std::vector<int> free1 = n.free_vertices(n.grown_region(seed, 1));
  for (const int v : seed) EXPECT_TRUE(std::binary_search(free1.begin(), free1.end(), v));
  EXPECT_THROW(n.grown_region(seed, -1), std::invalid_argument);
}

void expect_local_separation(double overlap) {
  SCOPED_TRACE("overlap " + std::to_string(overlap) + " mm");
  const Mesh a = spindle_beside(0.0);
  const Mesh b = spindle_beside(test::overlapping_axis_distance(overlap));
  ASSERT_GT(surface_points_inside(a, b), 0);
  SeparationSettings settings;
  settings.rings = 3;  // the coarse test spindles are short: keep most of them fixed
  const SeparationResult r = separate_muscles({a, b}, {}, settings);
  ASSERT_EQ(r.pairs.size(), 1u);
  const PairSeparation& p = r.pairs[0];
  std::printf(
      "pair: %d + %d triangles inside, depth %.3f mm -> %d + %d, depth %.3f; %ld tets "
      "moved of %ld; max displacement %.3f + %.3f mm (gap %.3f); min dihedral %.2f -> "
      "%.2f deg; %d contact iterations %s\n",
      p.before.first_triangles, p.before.second_triangles, p.before.max_depth,
      p.after.first_triangles, p.after.second_triangles, p.after.max_depth, p.tets_moved,
      static_cast<long>(a.tets.rows() + b.tets.rows()), p.first_max_displacement,
      p.second_max_displacement, r.gap, p.min_dihedral_before, p.min_dihedral_after,
      p.contact_iterations, p.note.c_str());
  EXPECT_TRUE(p.note.empty()) << p.note;
  EXPECT_NEAR(p.before.max_depth, overlap, 0.05);
  EXPECT_FALSE(p.after.any());
  EXPECT_TRUE(r.separated());
  const Mesh a_after = moved(a, r.muscles[0].vertices), b_after = moved(b, r.muscles[1].vertices);
  EXPECT_EQ(surface_points_inside(a_after, b_after), 0);
  EXPECT_EQ(surface_points_inside(b_after, a_after), 0);
  // Same material on both sides: each gives way by half the overlap (and half the gap).
  EXPECT_NEAR(p.first_max_displacement + p.second_max_displacement, overlap + r.gap,
              0.15 * overlap);
  EXPECT_NEAR(p.first_max_displacement, p.second_max_displacement, 0.1 * overlap);
  const auto [a_outside, a_moved] =
      moved_vertices(a, r.muscles[0].vertices, movable_vertices(a, b, settings.rings));
  const auto [b_outside, b_moved] =
      moved_vertices(b, r.muscles[1].vertices, movable_vertices(b, a, settings.rings));
  EXPECT_EQ(a_outside, 0);
  EXPECT_EQ(b_outside, 0);
  EXPECT_GT(a_moved, 0);
  EXPECT_LT(a_moved, a.vertices.rows() / 2);
  EXPECT_LT(p.tets_moved, (a.tets.rows() + b.tets.rows()) / 2);
  for (const MuscleSeparation& m : r.muscles) {
    EXPECT_EQ(m.after.inverted, 0);
    EXPECT_GT(m.after.min_dihedral_degrees, 0.5 * m.before.min_dihedral_degrees);
  }
  EXPECT_GT(p.min_dihedral_after, 0.0);
}

TEST(ContactSeparation, PushesTwoOverlappingSpindlesApartLocally) {
  for (const double overlap : {1.0, 2.0, 3.0}) expect_local_separation(overlap);
}

TEST(ContactSeparation, SeparatesAChainOfThreeOneAfterAnother) {
  const double d = test::overlapping_axis_distance(1.5);
  const std::vector<Mesh> chain = {spindle_beside(0.0), spindle_beside(d), spindle_beside(2 * d)};
  const SeparationResult r = separate_muscles(chain, {});
  ASSERT_EQ(r.pairs.size(), 3u);  // (0,1), (0,2), (1,2)
  EXPECT_TRUE(r.pairs[0].before.any());
  EXPECT_FALSE(r.pairs[1].before.any());
  EXPECT_TRUE(r.pairs[2].before.any());
  for (const PairSeparation& p : r.pairs) {
    std::printf(
        "pair %d-%d: depth %.3f -> %.3f mm, triangles %d+%d -> %d+%d, max displacement "
        "%.3f + %.3f mm %s\n",
        p.first, p.second, p.before.max_depth, p.after.max_depth, p.before.first_triangles,
        p.before.second_triangles, p.after.first_triangles, p.after.second_triangles,
        p.first_max_displacement, p.second_max_displacement, p.note.c_str());
    EXPECT_FALSE(p.after.any());
    EXPECT_TRUE(p.note.empty()) << p.note;
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j) {
        EXPECT_EQ(surface_points_inside(moved(chain[i], r.muscles[i].vertices),
                                        moved(chain[j], r.muscles[j].vertices)),
                  0)
            << i << " in " << j;
      }
  for (const MuscleSeparation& m : r.muscles) EXPECT_EQ(m.after.inverted, 0);
  // The middle muscle gives way on both sides, the ends on one.
  EXPECT_GT(r.muscles[1].tets_moved, r.muscles[0].tets_moved);
}

TEST(ContactSeparation, PushesAMuscleOffAFixedBone) {
  const double depth = 2.0;
  const Mesh muscle = spindle_beside(0.0);
  // A bone broad next to the muscle's 4 mm edges (as a metacarpal is next to a finely meshed
  // muscle): muscle vertices pushed off it clear it between them too.
  const double radius = 30.0;
  Mesh bone = test::icosphere(3, radius);
  bone.vertices.rowwise() += Eigen::RowVector3d(60.0, 0.0, 15.0 + radius - depth);
  const SeparationResult r = separate_muscles({muscle}, {bone});
  ASSERT_EQ(r.pairs.size(), 1u);
  const PairSeparation& p = r.pairs[0];
  std::printf(
      "bone: depth %.3f -> %.3f mm, triangles %d+%d -> %d+%d, %ld tets moved, max "
      "displacement %.3f mm (gap %.3f), min dihedral %.2f -> %.2f %s\n",
      p.before.max_depth, p.after.max_depth, p.before.first_triangles, p.before.second_triangles,
      p.after.first_triangles, p.after.second_triangles, p.tets_moved, p.first_max_displacement,
      r.gap, p.min_dihedral_before, p.min_dihedral_after, p.note.c_str());
  EXPECT_TRUE(p.against_bone);
  EXPECT_GT(p.before.max_depth, 0.8 * depth);
  EXPECT_FALSE(p.after.any());
  const Mesh after = moved(muscle, r.muscles[0].vertices);
  EXPECT_EQ(surface_points_inside(after, bone), 0);
  EXPECT_EQ(surface_points_inside(bone, after), 0);
  // The bone does not give way: the muscle takes the whole push.
  EXPECT_NEAR(p.first_max_displacement, p.before.max_depth + r.gap, 0.2 * depth);
  EXPECT_EQ(r.muscles[0].after.inverted, 0);
  const auto [outside, total] =
      moved_vertices(muscle, r.muscles[0].vertices, movable_vertices(muscle, bone, 5));
  EXPECT_EQ(outside, 0);
  EXPECT_GT(total, 0);
}

TEST(ContactSeparation, LeavesMusclesThatDoNotOverlapUntouched) {
  const Mesh a = spindle_beside(0.0), b = spindle_beside(31.0);
  const SeparationResult r = separate_muscles({a, b}, {});
  ASSERT_EQ(r.pairs.size(), 1u);
  EXPECT_FALSE(r.pairs[0].before.any());
  EXPECT_EQ(r.pairs[0].tets_moved, 0);
  EXPECT_TRUE(r.muscles[0].vertices == a.vertices);
  EXPECT_TRUE(r.muscles[1].vertices == b.vertices);
}

TEST(ContactSeparation, NamesTheOrganThatCannotBeUsed) {
  const Mesh a = spindle_beside(0.0);
  Mesh open = test::icosphere(1, 5.0);
  open.triangles.conservativeResize(open.triangles.rows() - 1, 3);
  try {
    separate_muscles({a}, {open});
    FAIL() << "an open bone was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bone 0"), std::string::npos) << e.what();
  }
  Mesh surface_only = a;
  surface_only.tets.resize(0, 4);
  try {
    separate_muscles({a, surface_only}, {});
    FAIL() << "a muscle without tets was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("muscle 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pf
