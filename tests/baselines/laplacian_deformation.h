#pragma once
// Harmonic and biharmonic deformation of a template surface to markers (Botsch & Sorkine 2008,
// "On linear variational surface deformation methods"): the displacement d of every vertex
// minimises a smoothness energy plus the markers as soft constraints,
//   E(d) = d^T Q d + w sum_k |p_k(x0 + d) - z_k|^2,
// Q = L (harmonic: the membrane energy) or h^2 L M^-1 L (biharmonic: thin plate; h^2 the mean
// vertex area, so that both energies are in mm^2 and w weighs markers alike for both). ICP markers are matched
// to their nearest points of the deformed surface, re-found after every solve until E stops
// falling (each solve lowers E for fixed matches and re-finding them lowers it again).
#include "tests/baselines/surface_markers.h"

namespace pf::baselines {

enum class Smoothness { harmonic, biharmonic };

struct LaplacianDeformationOptions {
  Smoothness smoothness = Smoothness::harmonic;
  double marker_weight = 100.0;  // w, per landmark and per ICP marker
  int max_iterations = 100;
  double relative_decrease_stop = 1e-6;  // stop when E falls by less than this fraction
};

// Deforms `start` (the template after the similarity alignment). Throws std::invalid_argument
// for a surface without triangles or no markers.
Deformation laplacian_deformation(const Mesh& start, const SurfaceMarkers& markers,
                                  const LaplacianDeformationOptions& options);

}  // namespace pf::baselines
