// The chi-square upper tail against closed forms and published percentage points.
#include "report/chi_square.h"

#include <gtest/gtest.h>

#include <cmath>

namespace simauv::report {
namespace {

TEST(ChiSquareSurvival, MatchesTheClosedFormsOfTwoAndFourDegrees) {
  // dof 2: exp(-q/2); dof 4: exp(-q/2) (1 + q/2).
  for (double q : {0.1, 1.0, 3.0, 7.5, 20.0, 60.0}) {
    EXPECT_NEAR(ChiSquareSurvival(q, 2), std::exp(-q / 2), 1e-13 + 1e-11 * std::exp(-q / 2)) << q;
    EXPECT_NEAR(ChiSquareSurvival(q, 4), std::exp(-q / 2) * (1 + q / 2), 1e-13) << q;
  }
}

TEST(ChiSquareSurvival, GivesFivePercentAtThePublishedPercentagePoints) {
  // Upper 5 % points of the chi-square distribution (e.g. NIST/SEMATECH e-Handbook, table 1.3.6.7.4).
  const std::pair<int, double> points[] = {
      {1, 3.841}, {5, 11.070}, {10, 18.307}, {20, 31.410}, {50, 67.505}, {80, 101.879}, {100, 124.342}};
  for (const auto& [dof, q] : points) EXPECT_NEAR(ChiSquareSurvival(q, dof), 0.05, 2e-4) << dof;
  // The 1 % point of 10 degrees, 23.209.
  EXPECT_NEAR(ChiSquareSurvival(23.209, 10), 0.01, 1e-4);
}

TEST(ChiSquareSurvival, EdgesAreOneAndNaN) {
  EXPECT_EQ(ChiSquareSurvival(0, 3), 1.0);
  EXPECT_TRUE(std::isnan(ChiSquareSurvival(1, 0)));
  EXPECT_TRUE(std::isnan(ChiSquareSurvival(NAN, 3)));
  EXPECT_LT(ChiSquareSurvival(1280, 80), 1e-150);  // a strongly coloured residual
}

}  // namespace
}  // namespace simauv::report
