// A small real pair: the left kidney of the TotalSegmentator MR, mirrored, fitted to the right
// kidney of the same scan (a coarse template of a few thousand tets) from 8 markers on each slice
// outline every 6 mm and the 6 principal-axis landmarks, all on the mask's voxel faces. The fit
// must meet the markers and overlap the right kidney better than the harmonic deformation of the
// same template from the same markers and the same similarity start. The landmarks are poles,
// only approximately the same points of the two kidneys, so the fit runs without its landmark
// stage (FitSettings::landmark_stage; with it: Dice 0.88 against the harmonic's 0.94 on the
// benchmark's finer template).
#include "tests/baselines/anatomy_cases.h"
#include "tests/baselines/anatomy_methods.h"
#include "tests/baselines/anatomy_scores.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace {

TEST(RealPair, KidneyFitConvergesAndBeatsTheHarmonicDeformation) {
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
  const pf::baselines::Scores fit = scores_of("plasticfit-icp");
  // Markers on the boundary surface: the fit meets them (issue 14's goal is 0.1 mm mean).
  std::printf(
      "harmonic: Dice %.4f, surface distance %.3f mm; fit: Dice %.4f, %.3f mm, ICP %.3f / "
      "%.3f mm\n",
      harmonic.dice, harmonic.distances.mean, fit.dice, fit.distances.mean, fit.icp_mean,
      fit.icp_max);
  EXPECT_LT(fit.icp_mean, 0.2);
  EXPECT_LT(fit.icp_max, 1.5);
  EXPECT_GT(fit.dice, harmonic.dice);
  EXPECT_LT(fit.distances.mean, harmonic.distances.mean);
}

}  // namespace
