#pragma once
// How a template's tet mesh was made (core/meshing/simulation_mesh.h): whether its surface was
// kept or remeshed, and the quality figures that decided it. Goes into report.json and the
// CLI's messages, so a user sees why the tets' surface is not the template's.
#include <string>

namespace pf {

struct MeshingReport {
  bool remeshed = false;
  // Min dihedral angle (deg) of TetGen's tets of the given surface; 0 when TetGen failed on it.
  double given_min_dihedral = 0.0;
  std::string given_failure;    // TetGen's message on the given surface; empty when it meshed
  double min_dihedral = 0.0;    // of the tets returned (deg)
  double bound_degrees = 0.0;   // the min dihedral angle asked for
  double edge_length_mm = 0.0;  // target edge of the remeshed surface; 0 when kept
  double thinnest_mm = 0.0;     // 5th percentile of the given surface's inward thickness
  int tries = 0;                // TetGen runs on remeshed surfaces (0 when kept)

  // One sentence: "kept the surface: min dihedral angle 12.1 deg" or "remeshed the surface
  // (TetGen's tets of it had 0.104 deg < 5): edges of 1.2 mm (thinnest part 16 mm), min dihedral
  // angle 9.97 deg after 1 try".
  std::string describe() const;
};

}  // namespace pf
