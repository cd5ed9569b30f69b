// Benchmark (not a test): the brain demo case (resources/demo/brain_case) against the subject's
// skull-strip mask. Prints Dice and surface distances of the template as placed, after the
// similarity alignment to the case's ICP markers (the "before" of a fit), and of a fit result
// when one is given, with the time each step takes (median of 3 runs).
// Usage: bench_brain_case [RESULT_SURFACE], e.g. after
//   plasticfit-cli fit resources/demo/brain_case -o OUT     (about 23 minutes on 2 busy cores)
//   bench_brain_case OUT/result.obj
// The fit's own start is the same similarity alignment (align_template_to_markers from the ICP
// markers on the same surface), so "before" here is the fit's "before".
#include "core/imaging/binary_mask.h"
#include "core/imaging/overlap_metrics.h"
#include "core/fit/similarity_alignment.h"
#include "core/imaging/surface_voxelization.h"
#include "core/meshing/tet_mesher.h"
#include "io/markers/marker_io.h"
#include "io/mesh/mesh_io.h"
#include "io/volume/volume_reader.h"
#include "core/numerics/openblas_kernels.h"
#include "core/numerics/stopwatch.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace {

double median_seconds(const std::function<void()>& run) {
  std::vector<double> seconds;
  for (int r = 0; r < 3; ++r) {
    const pf::Stopwatch start;
    run();
    seconds.push_back(start.seconds());
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds[1];
}

void report(const char* name, const pf::Mesh& surface, const pf::BinaryMask& organ) {
  pf::SurfaceDistances distances;
  double dice = 0;
  const double seconds = median_seconds([&] {
    dice = pf::dice_overlap(
        pf::voxelize_surface(surface.vertices, surface.triangles, organ.size, organ.voxel_to_lps),
        organ);
    distances = pf::surface_to_mask_distances(surface, organ, 1.0);
  });
  std::printf(
      "%-28s Dice %.4f  surface distance mean %.2f mm, 95%% %.2f mm, max %.2f mm  (%.2f s)\n", name,
      dice, distances.mean, distances.p95, distances.max, seconds);
}

}  // namespace

int main(int argc, char** argv) {
  pf::restart_with_openblas_kernels_for_this_cpu(argv);
  const std::string source = PLASTICFIT_SOURCE_DIR;
  const std::string folder = source + "/resources/demo/brain_case";
  const pf::Mesh template_surface = pf::read_mesh(folder + "/template.obj");
  std::vector<Eigen::Vector3d> icp;
  for (const pf::MarkerPoint& point : pf::read_point_csv(folder + "/icp.csv"))
    icp.push_back(point.position);
  const pf::BinaryMask organ = pf::fill_cavities(pf::largest_component(
      pf::threshold_above(pf::read_volume(std::string(PLASTICFIT_TEST_DATA) +
                                          "/volumes/kmeans-t1/KmeansTest_T1RawSkullStrip.nii.gz"),
                          0.0f)));
  std::printf("brain case: %ld template vertices, %zu ICP markers; mask %ld voxels (%.1f ml)\n",
              static_cast<long>(template_surface.vertices.rows()), icp.size(), organ.count(),
              organ.count() * organ.voxel_volume() / 1000.0);

  report("template as placed", template_surface, organ);
  pf::Mesh tets;
  const double mesh_seconds = median_seconds([&] {
    tets = pf::tetrahedralize_surface(template_surface.vertices, template_surface.triangles);
  });
  pf::SimilarityTransform alignment;
  const double align_seconds =
      median_seconds([&] { alignment = pf::align_template_to_markers(tets, {}, icp); });
  std::printf("tet mesh %ld tets (%.2f s); similarity alignment scale %.4f (%.2f s)\n",
              static_cast<long>(tets.tets.rows()), mesh_seconds, alignment.scale, align_seconds);
  pf::Mesh before = template_surface;
  before.vertices = alignment.apply(template_surface.vertices);
  report("before (similarity only)", before, organ);
  if (argc > 1) report("after (fit result)", pf::read_mesh(argv[1]), organ);
  return 0;
}
