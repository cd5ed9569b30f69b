// Benchmark (not a test): tets fit for simulation on the battery of shapes nobody tuned for
// (issue 15). Per shape: its surface's vertex count, the min dihedral angle of TetGen's tets of
// it as given, whether it was remeshed, the edge length and the thin-end thickness that chose
// it, the TetGen runs, the final min dihedral angle and tet count, and the wall time of it all.
// Usage: bench_meshing [small]   (default: the large battery; `small`: the tests' sizes)
#include "core/geometry/tet_quality.h"
#include "core/meshing/simulation_mesh.h"
#include "core/numerics/stopwatch.h"
#include "tests/support/battery_shapes.h"

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  const bool large = !(argc > 1 && std::string(argv[1]) == "small");
  std::printf("%-22s %8s %10s %8s %8s %9s %5s %10s %8s %7s\n", "shape", "vertices", "given_deg",
              "remeshed", "edge_mm", "thin_mm", "tries", "final_deg", "tets", "seconds");
  for (const pf::test::BatteryShape& shape : pf::test::meshing_battery(large)) {
    const pf::Stopwatch watch;
    const pf::SimulationMesh mesh = pf::simulation_mesh(shape.surface);
    const double seconds = watch.seconds();
    const pf::MeshingReport& r = mesh.report;
    std::printf("%-22s %8ld %10.3g %8s %8.3g %9.3g %5d %10.3g %8ld %7.2f\n", shape.name.c_str(),
                static_cast<long>(shape.surface.vertices.rows()), r.given_min_dihedral,
                r.remeshed ? "yes" : "no", r.edge_length_mm, r.thinnest_mm, r.tries, r.min_dihedral,
                static_cast<long>(mesh.tets.tets.rows()), seconds);
    std::fflush(stdout);
  }
  return 0;
}
