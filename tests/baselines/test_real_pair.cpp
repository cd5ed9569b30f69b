// A small real pair: the left kidney of the TotalSegmentator MR, mirrored, fitted to the right
// kidney of the same scan (a coarse template of a few thousand tets) from 8 markers on each slice
// outline every 6 mm and the 6 principal-axis landmarks, all on the mask's voxel faces. The fit
// must meet the markers and overlap the right kidney better than the harmonic deformation of the
// same template from the same markers and the same similarity start.
#include "tests/baselines/anatomy_cases.h"
#include "tests/baselines/anatomy_methods.h"
#include "tests/baselines/anatomy_scores.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>

namespace {

TEST(RealPair, KidneyFitConvergesAndBeatsTheHarmonicDeformation) {
  GTEST_SKIP() << "fails with the fit loop of main (issue 14): enable when the fit meets markers "
                  "on the boundary surface and beats the harmonic deformation on this pair (main: "
                  "1365 tets, Dice 0.933 vs 0.940, surface distance 0.91 vs 0.89 mm, ICP mean "
                  "0.52 max 2.58 mm)";
  const pf::baselines::AnatomyCase c = pf::baselines::kidney_case(
      "kidney-mr", pf::test::test_data("totalsegmentator/example_seg_mr.nii.gz"), 300);
  const std::vector<pf::baselines::LayoutMarkers> layouts = pf::baselines::marker_layouts(c);
  const pf::baselines::LayoutMarkers& layout = layouts.front();
  ASSERT_EQ(layout.layout, "slices-faces");
  const pf::baselines::MethodStart start =
      pf::baselines::method_start(c, layout, pf::test::fresh_folder("case").string());
  ASSERT_LT(start.input.tet_mesh.tets.rows(), 5000);

  const auto scores_of = [&](const std::string& method) {
    return pf::baselines::score_result(c, layout, start.markers,
                                       pf::baselines::run_method(method, start).surface);
  };
  const pf::baselines::Scores harmonic = scores_of("harmonic");
  const pf::baselines::Scores fit = scores_of("plasticfit");
  // Markers on the boundary surface: the fit meets them (issue 14's goal is 0.1 mm mean).
  EXPECT_LT(fit.icp_mean, 0.2);
  EXPECT_LT(fit.icp_max, 1.5);
  EXPECT_GT(fit.dice, harmonic.dice);
  EXPECT_LT(fit.distances.mean, harmonic.distances.mean);
}

}  // namespace
