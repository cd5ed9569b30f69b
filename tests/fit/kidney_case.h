#pragma once
// Synthetic un-attached fitting cases with a known truth (paper §3.6, Fig. 11–12): a sphere
// template, and a kidney-like truth made from it by a large non-uniform scale, a dent (the
// hilum), a bend and a rigid motion, sampled by ICP markers and a few landmarks.
#include "fit_test_cases.h"

#include "core/fit/plastic_fit.h"
#include "core/types/mesh.h"

namespace pf::test {

// From a sphere of radius 25 mm around the origin: half-axes 55 x 32.5 x 22.5 mm, a 9 mm dent
// on the +y side, bent about z towards the dent along an arc of radius 70 mm (45 degrees at the
// poles), then turned by 35 degrees and moved far from the template.
Eigen::Vector3d kidney_map(const Eigen::Vector3d& p);

// The template's surface vertices farthest along ±x, ±y, ±z, paired with their truth.
std::vector<MarkerPair> extreme_landmarks(const Vertices& surface, const PointMap& truth);

struct KidneyCase {
  Mesh template_mesh;  // tets of a sphere of radius 25 mm
  Mesh truth;          // the same tets, vertices moved by `map`
  PointMap map;
  FitInput input;
};

// `levels`: subdivisions of the icosahedron of the sphere's surface; `max_volume`: largest tet
// (mm³, 0: none). `icp_markers` points sampled uniformly from the truth's surface, and
// landmarks at the template's 6 extreme surface vertices along ±x, ±y, ±z. `scale` scales the
// whole case (2.5: a liver-sized organ, 275 mm long).
KidneyCase kidney_case(int levels, double max_volume, int icp_markers, unsigned seed = 3,
                       double scale = 1.0);

}  // namespace pf::test
