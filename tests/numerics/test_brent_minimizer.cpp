#include "core/numerics/brent_minimizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

namespace pf {
namespace {

TEST(BrentMinimizer, FindsTheMinimumOfAQuadraticInFewEvaluations) {
  const LineMinimum min =
      brent_minimize([](double t) { return 3.0 * (t - 0.3) * (t - 0.3) + 2.0; }, 0.0, 1.0);
  EXPECT_TRUE(min.converged);
  EXPECT_NEAR(min.eta, 0.3, 2e-3);
  EXPECT_NEAR(min.value, 2.0, 1e-5);
  EXPECT_LE(min.evaluations, 8);  // the parabola is exact after three points
}

TEST(BrentMinimizer, FindsTheMinimumOfAQuartic) {
  const auto quartic = [](double t) {
    return std::pow(t - 0.62, 4) + 0.1 * (t - 0.62) * (t - 0.62);
  };
  BrentOptions tight;
  tight.absolute_tolerance = 1e-6;
  tight.max_evaluations = 40;
  const LineMinimum min = brent_minimize(quartic, 0.0, 1.0, tight);
  EXPECT_TRUE(min.converged);
  EXPECT_NEAR(min.eta, 0.62, 1e-5);
  EXPECT_LE(min.evaluations, 20);
}

TEST(BrentMinimizer, BacksOffFromFailedEvaluations) {
  // The equilibrium fails for eta > 0.2; the objective decreases up to there.
  int calls = 0;
  const LineFunction f = [&](double t) -> std::optional<double> {
    ++calls;
    if (t > 0.2) return std::nullopt;
    return (t - 0.5) * (t - 0.5);
  };
  const LineMinimum min = brent_minimize(f, 0.0, 1.0);
  EXPECT_EQ(min.evaluations, calls);
  EXPECT_LE(min.evaluations, 20);
  EXPECT_TRUE(std::isfinite(min.value));
  EXPECT_LE(min.eta, 0.2);
  EXPECT_GT(min.eta, 0.2 - 1e-2);
}

TEST(BrentMinimizer, TreatsInfinityAndNaNAsFailures) {
  const LineMinimum min = brent_minimize(
      [](double t) -> std::optional<double> {
        if (t > 0.7) return std::numeric_limits<double>::infinity();
        if (t < 0.05) return std::nan("");
        return std::abs(t - 0.4);
      },
      0.0, 1.0);
  EXPECT_NEAR(min.eta, 0.4, 3e-3);
}

TEST(BrentMinimizer, StopsAtTheEvaluationCapWhenEverythingFails) {
  BrentOptions options;
  options.max_evaluations = 7;
  const LineMinimum min =
      brent_minimize([](double) { return std::optional<double>(); }, 0.0, 1.0, options);
  EXPECT_EQ(min.evaluations, 7);
  EXPECT_FALSE(min.converged);
  EXPECT_EQ(min.value, std::numeric_limits<double>::infinity());
}

TEST(BrentMinimizer, RejectsAnEmptyInterval) {
  EXPECT_THROW(brent_minimize([](double t) { return t; }, 1.0, 1.0), std::invalid_argument);
}

TEST(LineSearchStep, AcceptsTheFullStepWheneverItDecreases) {
  int calls = 0;
  // The minimum is at 0.5, but eta = 1 is already better than the current value 1.0.
  const LineSearchResult result = line_search_step(
      [&](double t) {
        ++calls;
        return (t - 0.5) * (t - 0.5) + 0.7;
      },
      1.0);
  EXPECT_TRUE(result.full_step);
  EXPECT_TRUE(result.decreased);
  EXPECT_EQ(result.minimum.eta, 1.0);
  EXPECT_EQ(calls, 1);
}

TEST(LineSearchStep, SearchesWhenTheFullStepDoesNotDecrease) {
  const LineSearchResult result =
      line_search_step([](double t) { return (t - 0.25) * (t - 0.25) + 0.5; }, 0.5625);
  EXPECT_FALSE(result.full_step);
  EXPECT_TRUE(result.decreased);
  EXPECT_NEAR(result.minimum.eta, 0.25, 2e-3);
  EXPECT_LE(result.minimum.evaluations, 10);
}

TEST(LineSearchStep, SearchesWhenTheFullStepFails) {
  const LineSearchResult result = line_search_step(
      [](double t) -> std::optional<double> {
        if (t > 0.6) return std::nullopt;
        return 1.0 - t;
      },
      1.0);
  EXPECT_FALSE(result.full_step);
  EXPECT_TRUE(result.decreased);
  EXPECT_LE(result.minimum.eta, 0.6);
  EXPECT_GT(result.minimum.eta, 0.55);
}

TEST(LineSearchStep, TriesTheGivenFirstStepAndSearchesBelowIt) {
  std::vector<double> etas;
  const auto f = [&](double t) {
    etas.push_back(t);
    return (t - 0.05) * (t - 0.05) + 0.5;
  };
  // 0.2 does not lower the objective below f(0) = 0.5025: the search stays inside (0, 0.2).
  const LineSearchResult result = line_search_step(f, 0.5025, 0.2);
  EXPECT_EQ(etas.front(), 0.2);
  EXPECT_TRUE(result.decreased);
  EXPECT_NEAR(result.minimum.eta, 0.05, 2e-3 * 0.2);
  for (const double eta : etas) EXPECT_LE(eta, 0.2);
  etas.clear();
  // A first step that decreases is taken at once.
  EXPECT_EQ(line_search_step(f, 0.6, 0.1).minimum.eta, 0.1);
  EXPECT_EQ(etas.size(), 1u);
  EXPECT_THROW(line_search_step(f, 0.6, 0.0), std::invalid_argument);
  EXPECT_THROW(line_search_step(f, 0.6, 1.5), std::invalid_argument);
}

TEST(LineSearchStep, ReportsNoDecreaseForAnAscentDirection) {
  const LineSearchResult result = line_search_step([](double t) { return 1.0 + t; }, 1.0);
  EXPECT_FALSE(result.decreased);
  EXPECT_LT(result.minimum.eta, 0.01);
}

}  // namespace
}  // namespace pf
