// Benchmark (not a test): interpenetration removal (paper §4.1.4) between two spindle muscles
// side by side whose bellies overlap along a contact strip. The time should grow with the
// contact area (the overlap) and hardly with the mesh size (the resolution); the baseline in the
// same run is the same separation with every tet free (rings large enough to cover the meshes).
// Columns: triangles inside the other muscle before (both sides), deepest vertex, tets moved,
// push = sum of both muscles' largest displacements (about depth + gap), wall and CPU seconds.
// Usage: bench_separation [runs=3]
#include "core/contact/contact_separation.h"
#include "core/numerics/openblas_kernels.h"
#include "core/numerics/stopwatch.h"
#include "spindle_case.h"

#include <algorithm>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

using pf::bench::spindle_mesh;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Row {
  long tets = 0;  // per muscle
  double overlap = 0.0;
  int contact_triangles = 0;
  double depth = 0.0;
  long tets_moved = 0;
  double seconds = 0.0;      // wall clock
  double cpu_seconds = 0.0;  // all threads of the process
  bool separated = false;
  double displacement = 0.0;
};

Row measure(int length_cells, int cross_cells, double overlap, int rings, int runs) {
  pf::Mesh a = spindle_mesh(length_cells, cross_cells);
  pf::Mesh b = spindle_mesh(length_cells, cross_cells);
  b.vertices.col(1).array() += 2.0 * pf::bench::kBellyRadius - overlap;
  pf::SeparationSettings settings;
  settings.rings = rings;
  std::vector<double> seconds, cpu;
  Row row;
  for (int run = 0; run < runs; ++run) {
    const pf::Stopwatch start;
    const std::clock_t cpu_start = std::clock();
    const pf::SeparationResult r = pf::separate_muscles({a, b}, {}, settings);
    cpu.push_back(static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC);
    seconds.push_back(start.seconds());
    const pf::PairSeparation& p = r.pairs[0];
    row.contact_triangles = p.before.first_triangles + p.before.second_triangles;
    row.depth = p.before.max_depth;
    row.tets_moved = p.tets_moved;
    row.separated = r.separated();
    row.displacement = p.first_max_displacement + p.second_max_displacement;
  }
  row.tets = static_cast<long>(a.tets.rows());
  row.overlap = overlap;
  row.seconds = median(seconds);
  row.cpu_seconds = median(cpu);
  return row;
}

void print(const char* label, const Row& r) {
  std::printf("%-10s %8ld %7.1f %8d %7.2f %9ld %7.2f %5s %8.2f %8.2f %9.1f\n", label, r.tets,
              r.overlap, r.contact_triangles, r.depth, r.tets_moved, r.displacement,
              r.separated ? "yes" : "NO", r.seconds, r.cpu_seconds,
              1e6 * r.cpu_seconds / std::max(1L, r.tets_moved));
}

}  // namespace

int main(int argc, char** argv) {
  pf::restart_with_openblas_kernels_for_this_cpu(argv);
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::printf("two spindles (120 mm, belly radius 15 mm), 5 rings, median of %d runs\n", runs);
  std::printf("%-10s %8s %7s %8s %7s %9s %7s %5s %8s %8s %9s\n", "case", "tets", "overlap",
              "contact", "depth", "moved", "push", "sep", "wall", "cpu", "cpu us");
  std::printf("%-10s %8s %7s %8s %7s %9s %7s %5s %8s %8s %9s\n", "", "/muscle", "mm", "tris", "mm",
              "tets", "mm", "", "s", "s", "/moved");
  for (const double overlap : {1.0, 2.0, 3.0, 4.0})
    print("overlap", measure(36, 13, overlap, 5, runs));
  for (const auto& [length, cross] :
       {std::pair{24, 9}, std::pair{30, 11}, std::pair{36, 13}, std::pair{44, 15}})
    print("resolution", measure(length, cross, 2.0, 5, runs));
  print("all free", measure(36, 13, 2.0, 1000, 1));
  return 0;
}
