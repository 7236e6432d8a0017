// The navigation Monte Carlo (endurance/navigation_risk.h) against closed forms: Wilson's
// interval at published values, and on a straight constant-speed track with a DVL scale
// factor error k ~ N(0, s) alone the return error is |k| d, so
// P(error <= r) = P(|k| <= r / d) = erf(r / (d s sqrt 2)) and the median is 0.6745 s d.
#include "endurance/navigation_risk.h"

#include <gtest/gtest.h>

#include <cmath>

#include "endurance/risk_statistics.h"

namespace simauv::endurance {
namespace {

using I = StateIndex;

// North at speed_mps for duration_s, ticks of dt_s, at 50 m, no current.
TrueTrack StraightTrack(double speed_mps, double duration_s, double dt_s) {
  TrueTrack track;
  StateVector<double> x = StateVector<double>::Zero();
  x(I::kU) = speed_mps;
  x(I::kDown) = 50;
  x(I::kQw) = 1;
  const long n = std::lround(duration_s / dt_s);
  for (long k = 0; k <= n; ++k) {
    x(I::kNorth) = speed_mps * k * dt_s;
    track.Add(k * dt_s, x, Environment{});
  }
  return track;
}

TEST(NavigationRisk, WilsonIntervalAtPublishedValues) {
  // 5 of 10 and 0 of 10 at 95 % (Wilson 1927; Newcombe 1998 Table I: 0.2366-0.7634, 0-0.2775).
  EXPECT_NEAR(Wilson(5, 10).lo, 0.2366, 1e-4);
  EXPECT_NEAR(Wilson(5, 10).hi, 0.7634, 1e-4);
  EXPECT_NEAR(Wilson(0, 10).lo, 0.0, 1e-12);
  EXPECT_NEAR(Wilson(0, 10).hi, 0.2775, 1e-4);
  EXPECT_NEAR(Wilson(10, 10).lo, 1 - 0.2775, 1e-4);
}

TEST(NavigationRisk, ScaleErrorAloneOnAStraightTrackGivesTheErfProbability) {
  const double s = 0.004, d = 800;  // 400 s at 2 m/s
  const TrueTrack track = StraightTrack(2.0, 400, 0.5);
  ASSERT_NEAR(track.LengthM(), d, 1e-9);
  NavigationSolutionSpec nav;
  nav.sensors.dvl_scale_error = s;  // nothing else: no noise, no bias, no fixes
  nav.recovery = RecoveryPoint{d, 0, 2.0};
  NavigationUncertainty u;
  u.mission = "straight";
  u.samples = 2000;
  u.seed = 5;
  u.radii_m = {1.0, 2.0, 4.0};
  const NavigationRisk r = RunNavigationRisk(track, nav, u, 2);
  ASSERT_EQ(r.scenarios.size(), 1u);  // no fixes: dead reckoning only
  const NavigationScenario& dr = r.scenarios[0];
  // Each world's error is exactly |k| d with its own drawn k.
  for (int j = 0; j < 20; ++j)
    EXPECT_NEAR(dr.worlds[j].error_m, std::abs(r.errors[j].dvl_scale_error) * d, 1e-9);
  for (const WithinRadius& w : dr.within) {
    const double exact = std::erf(w.radius_m / (d * s * std::sqrt(2.0)));
    // Covered by the 95 % interval widened to 3 sigma (Wilson at z = 3).
    const WilsonInterval wide = Wilson(w.hits, w.worlds, 3.0);
    EXPECT_LE(wide.lo, exact) << w.radius_m;
    EXPECT_GE(wide.hi, exact) << w.radius_m;
    EXPECT_LT(w.interval.hi - w.interval.lo, 0.05) << w.radius_m;
  }
  EXPECT_NEAR(dr.error_m.p50.value, 0.674490 * s * d, 3 * dr.error_m.p50.error);
  EXPECT_NEAR(dr.error_m.p95.value, 1.959964 * s * d, 3 * dr.error_m.p95.error);
  EXPECT_NEAR(dr.mean_error_m, std::sqrt(2 / M_PI) * s * d, 3 * 0.6028 * s * d / std::sqrt(2000.0));
  // The track ends at the recovery point: steering on the estimate ends |k| d from it too.
  ASSERT_EQ(dr.captured.size(), dr.within.size());
  for (std::size_t i = 0; i < dr.within.size(); ++i) EXPECT_EQ(dr.captured[i].hits, dr.within[i].hits);
}

// The flown track ends a = 3 m past the recovery point along the track: steering on the estimate
// ends at a - k d, captured within r when (a - r)/d <= k <= (a + r)/d:
// P = Phi((a + r)/(d s)) - Phi((a - r)/(d s)).
TEST(NavigationRisk, CaptureOffsetByTheFlightsEndFollowsTheNormalLaw) {
  const double s = 0.004, d = 800, a = 3;
  const TrueTrack track = StraightTrack(2.0, 400, 0.5);
  NavigationSolutionSpec nav;
  nav.sensors.dvl_scale_error = s;
  nav.recovery = RecoveryPoint{d - a, 0, 2.0};
  NavigationUncertainty u;
  u.mission = "straight";
  u.samples = 2000;
  u.seed = 9;
  u.radii_m = {2.0};
  const NavigationRisk r = RunNavigationRisk(track, nav, u, 2);
  EXPECT_NEAR(r.flight_end_to_recovery_m, a, 1e-9);
  const WithinRadius& c = r.scenarios[0].captured[0];
  const double exact = NormalCdf((a + 2.0) / (d * s)) - NormalCdf((a - 2.0) / (d * s));
  const WilsonInterval wide = Wilson(c.hits, c.worlds, 3.0);
  EXPECT_LE(wide.lo, exact);
  EXPECT_GE(wide.hi, exact);
  // The return error itself does not depend on where the recovery point is.
  EXPECT_NEAR(r.scenarios[0].within[0].p, std::erf(2.0 / (d * s * std::sqrt(2.0))), 0.04);
}

TEST(NavigationRisk, SameWorldsOnAnyThreadCountAndFixesAddAScenario) {
  const TrueTrack track = StraightTrack(2.0, 200, 0.5);
  NavigationSolutionSpec nav;
  nav.sensors.dvl_scale_error = 0.01;
  nav.sensors.heading_bias_rad = 0.01;
  nav.sensors.dvl_noise_mps = 0.01;
  nav.sensors.dvl_water_track_noise_mps = 0.01;
  nav.sensors.beacon_fix_noise_m = 1;
  nav.fixes.beacon = true;
  nav.fixes.beacon_ned_m = Eigen::Vector3d(400, 0, 50);
  nav.fixes.beacon_range_m = 50;  // heard for the last 25 s
  NavigationUncertainty u;
  u.mission = "straight";
  u.samples = 40;
  u.radii_m = {3};
  const NavigationRisk a = RunNavigationRisk(track, nav, u, 1), b = RunNavigationRisk(track, nav, u, 3);
  ASSERT_EQ(a.scenarios.size(), 2u);
  for (std::size_t s = 0; s < 2; ++s)
    for (int j = 0; j < u.samples; ++j)
      EXPECT_EQ(a.scenarios[s].worlds[j].error_m, b.scenarios[s].worlds[j].error_m);
  // The fixes bring the error from metres (1 % of 400 m, 0.6 deg) to the fix's noise.
  EXPECT_GT(a.scenarios[0].error_m.p50.value, 2.0);
  EXPECT_LT(a.scenarios[1].error_m.p50.value, 1.5);
  EXPECT_GT(a.scenarios[1].mean_fixes, 2);
  EXPECT_GT(a.scenarios[1].within[0].p, a.scenarios[0].within[0].p);
}

TEST(NavigationRisk, NoRadiusIsRefused) {
  NavigationUncertainty u;
  u.mission = "straight";
  EXPECT_THROW(
      RunNavigationRisk(StraightTrack(1, 10, 0.5), NavigationSolutionSpec{}, u), std::invalid_argument);
}

}  // namespace
}  // namespace simauv::endurance
