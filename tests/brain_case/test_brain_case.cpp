// The brain demo case is what make_demo.sh makes, its markers lie on the subject's brain, and
// the similarity alignment to them (the "before" of its fit) brings the template closer to the
// subject's brain than the centroid-and-volume placement it starts from.
#include "core/fit/similarity_alignment.h"
#include "core/imaging/binary_mask.h"
#include "core/imaging/overlap_metrics.h"
#include "core/imaging/surface_voxelization.h"
#include "core/meshing/tet_mesher.h"
#include "io/markers/marker_io.h"
#include "io/mesh/mesh_io.h"
#include "io/volume/volume_reader.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_files.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

const std::string kCase = std::string(PLASTICFIT_SOURCE_DIR) + "/resources/demo/brain_case";
const std::string kSkullStrip = "volumes/kmeans-t1/KmeansTest_T1RawSkullStrip.nii.gz";

pf::BinaryMask subject_brain() {
  return pf::fill_cavities(pf::largest_component(
      pf::threshold_above(pf::read_volume(pf::test::test_data(kSkullStrip)), 0.0f)));
}

std::vector<Eigen::Vector3d> icp_targets() {
  std::vector<Eigen::Vector3d> targets;
  for (const pf::MarkerPoint& point : pf::read_point_csv(kCase + "/icp.csv"))
    targets.push_back(point.position);
  return targets;
}

TEST(BrainCase, IsWhatMakeDemoMakes) {
  EXPECT_EQ(pf::test::read_text(kCase + "/template.obj"),
            pf::test::read_text(std::string(PLASTICFIT_SOURCE_DIR) +
                                "/resources/demo/brain_template.obj"));
  const std::string icp = (pf::test::fresh_folder("sample") / "icp.csv").string();
  const pf::test::CliRun run =
      pf::test::run_cli({"sample-boundary", pf::test::test_data(kSkullStrip), "-n", "300",
                         "--slices", "8", "-o", icp});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(pf::test::read_text(icp), pf::test::read_text(kCase + "/icp.csv"));
}

// Each marker sits on the outline: the 8 voxel centres around it are neither all brain nor all
// outside.
TEST(BrainCase, MarkersLieOnTheSubjectsBrainOutline) {
  const pf::BinaryMask brain = subject_brain();
  const std::vector<Eigen::Vector3d> targets = icp_targets();
  ASSERT_EQ(targets.size(), 300u);
  const Eigen::Matrix4d lps_to_voxel = brain.voxel_to_lps.inverse();
  for (const Eigen::Vector3d& target : targets) {
    const Eigen::Vector3d ijk = (lps_to_voxel * target.homogeneous()).head<3>();
    int inside = 0;
    for (int corner = 0; corner < 8; ++corner) {
      int index[3];
      for (int axis = 0; axis < 3; ++axis)
        index[axis] = static_cast<int>(corner & (1 << axis) ? std::ceil(ijk[axis] - 1e-9)
                                                            : std::floor(ijk[axis] + 1e-9));
      inside += brain.inside[index[0] + brain.size[0] * (index[1] + brain.size[1] * index[2])];
    }
    EXPECT_GT(inside, 0) << target.transpose();
    EXPECT_LT(inside, 8) << target.transpose();
  }
}

TEST(BrainCase, SimilarityAlignmentImprovesOnThePlacedTemplate) {
  const pf::BinaryMask brain = subject_brain();
  const pf::Mesh placed = pf::read_mesh(kCase + "/template.obj");
  const pf::Mesh tets = pf::tetrahedralize_surface(placed.vertices, placed.triangles);
  pf::Mesh before = placed;
  before.vertices = pf::align_template_to_markers(tets, {}, icp_targets()).apply(placed.vertices);
  const auto dice = [&](const pf::Mesh& surface) {
    return pf::dice_overlap(
        pf::voxelize_surface(surface.vertices, surface.triangles, brain.size, brain.voxel_to_lps),
        brain);
  };
  const double placed_dice = dice(placed), before_dice = dice(before);
  const double placed_mean = pf::surface_to_mask_distances(placed, brain, 2.0).mean;
  const double before_mean = pf::surface_to_mask_distances(before, brain, 2.0).mean;
  // Measured: placed 0.875 / 4.9 mm, aligned 0.930 / 2.7 mm.
  EXPECT_GT(before_dice, placed_dice + 0.03);
  EXPECT_GT(before_dice, 0.9);
  EXPECT_LT(before_mean, placed_mean - 1.0);
  EXPECT_LT(before_mean, 3.5);
}

}  // namespace
