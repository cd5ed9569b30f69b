// The default weights scaled by the template (docs/design.md "Units"): the reference values at
// 100 mm and 5000 tets, the scaling law away from them, given settings kept as given, and the
// ICP stop at a thousandth of the size.
#include "core/fit/fit_defaults.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace pf {
namespace {

TEST(FitDefaults, ReferenceValuesAtTheReferenceSizeAndTetCount) {
  const ResolvedFitWeights w =
      resolve_fit_weights(FitSettings{}, kReferenceSize, static_cast<int>(kReferenceTetCount));
  EXPECT_DOUBLE_EQ(w.alpha, 1e3);
  EXPECT_DOUBLE_EQ(w.beta, 1e2);
  EXPECT_DOUBLE_EQ(w.attachment_stiffness, 10.0);  // E = 1
  EXPECT_DOUBLE_EQ(w.icp_max_error_stop, 0.1);     // mm
}

// alpha, beta ~ m^(-1/3) / size^2; c_att ~ E size; the ICP stop ~ size.
TEST(FitDefaults, ScaleWithTheTemplatesSizeAndTetCount) {
  const ResolvedFitWeights ref = resolve_fit_weights(FitSettings{}, 100.0, 5000);
  const ResolvedFitWeights larger = resolve_fit_weights(FitSettings{}, 300.0, 5000);
  EXPECT_NEAR(larger.alpha, ref.alpha / 9.0, 1e-12 * ref.alpha);
  EXPECT_NEAR(larger.beta, ref.beta / 9.0, 1e-12 * ref.beta);
  EXPECT_NEAR(larger.attachment_stiffness, 3.0 * ref.attachment_stiffness, 1e-12);
  EXPECT_NEAR(larger.icp_max_error_stop, 0.3, 1e-15);
  const ResolvedFitWeights finer = resolve_fit_weights(FitSettings{}, 100.0, 40000);
  EXPECT_NEAR(finer.alpha, ref.alpha / 2.0, 1e-12 * ref.alpha);
  EXPECT_NEAR(finer.beta, ref.beta / 2.0, 1e-12 * ref.beta);
  EXPECT_EQ(finer.attachment_stiffness, ref.attachment_stiffness);
  FitSettings stiff;
  stiff.youngs_modulus = 4.0;
  EXPECT_NEAR(resolve_fit_weights(stiff, 100.0, 5000).attachment_stiffness, 40.0, 1e-12);
}

TEST(FitDefaults, GivenSettingsAreKeptAndResolvedIntoTheSettings) {
  FitSettings given;
  given.alpha = 5.0;
  given.attachment_stiffness = 2.0;
  given.max_iterations_per_stage = 7;
  const ResolvedFitWeights w = resolve_fit_weights(given, 250.0, 12000);
  EXPECT_EQ(w.alpha, 5.0);
  EXPECT_EQ(w.attachment_stiffness, 2.0);
  EXPECT_GT(w.beta, 0.0);  // derived
  const FitSettings used = with_resolved_weights(given, w);
  EXPECT_EQ(used.alpha, 5.0);
  EXPECT_EQ(used.beta, w.beta);
  EXPECT_EQ(used.attachment_stiffness, 2.0);
  EXPECT_DOUBLE_EQ(used.icp_max_error_stop, 0.25);
  EXPECT_EQ(used.max_iterations_per_stage, 7);  // the rest as given
}

TEST(FitDefaults, RefusesATemplateWithoutExtentOrTets) {
  EXPECT_THROW(resolve_fit_weights(FitSettings{}, 0.0, 100), std::invalid_argument);
  EXPECT_THROW(resolve_fit_weights(FitSettings{}, std::numeric_limits<double>::quiet_NaN(), 100),
               std::invalid_argument);
  EXPECT_THROW(resolve_fit_weights(FitSettings{}, 100.0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace pf
