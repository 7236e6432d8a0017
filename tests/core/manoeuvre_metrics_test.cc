// Dive-and-climb metrics on a synthetic history whose 6-12 m rates and trajectory angles are
// known in closed form: depth piecewise linear in time, a straight track at 2 m/s.
#include "core/manoeuvre_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace simauv {
namespace {

// Level at 5 m; dive ordered at t = 10 s, descending at 0.5 m/s to 15 m (t = 30 s); climb
// ordered at t = 100 s, ascending at 0.4 m/s back to 5 m (t = 125 s); level to 150 s.  The
// track runs at 2 m/s over ground along (0.6, 0.8).  Pitch has one nose-down bump of -0.3 rad
// at 20 s and one nose-up bump of 0.25 rad at 115 s.  Sampled every 0.5 s, so every corner of
// the depth history is a sample and linear interpolation of crossings is exact.
VerticalTrack Synthetic() {
  VerticalTrack tr;
  for (int k = 0; k <= 300; ++k) {
    const double t = 0.5 * k;
    double z = 5;
    if (t > 10 && t <= 30) z = 5 + 0.5 * (t - 10);
    if (t > 30 && t <= 100) z = 15;
    if (t > 100 && t <= 125) z = 15 - 0.4 * (t - 100);
    tr.t_s.push_back(t);
    tr.depth_m.push_back(z);
    tr.pitch_rad.push_back(
        -0.3 * std::exp(-std::pow((t - 20) / 5, 2)) + 0.25 * std::exp(-std::pow((t - 115) / 5, 2)));
    tr.north_m.push_back(0.6 * 2 * t);
    tr.east_m.push_back(0.8 * 2 * t);
  }
  return tr;
}

// 6 -> 12 m: 12 s at 0.5 m/s over 24 m of track; 12 -> 6 m: 15 s at 0.4 m/s over 30 m.
TEST(DiveClimbMetrics, RatesAndTrajectoryAnglesMatchTheClosedForm) {
  const DiveClimbMetrics m = AnalyseDiveClimb(Synthetic(), 10, 100);
  ASSERT_TRUE(m.valid) << m.message;
  EXPECT_NEAR(m.dive_rate_mps, -0.5, 1e-9);
  EXPECT_NEAR(m.climb_rate_mps, 0.4, 1e-9);
  EXPECT_NEAR(m.dive_trajectory_rad, -std::atan(6.0 / 24.0), 1e-9);
  EXPECT_NEAR(m.climb_trajectory_rad, std::atan(6.0 / 30.0), 1e-9);
  EXPECT_NEAR(m.peak_descent_rate_mps, -0.5, 1e-9);
  EXPECT_NEAR(m.peak_ascent_rate_mps, 0.4, 1e-9);
}

TEST(DiveClimbMetrics, PitchExtremesAreTakenInTheirOwnWindows) {
  const DiveClimbMetrics m = AnalyseDiveClimb(Synthetic(), 10, 100);
  ASSERT_TRUE(m.valid) << m.message;
  EXPECT_NEAR(m.max_dive_pitch_rad, -0.3, 1e-12);
  EXPECT_NEAR(m.max_climb_pitch_rad, 0.25, 1e-12);
}

// Other crossing depths: 8 -> 14 m takes 12 s (dive) and 15 s (climb) as well.
TEST(DiveClimbMetrics, CrossingDepthsCanBeChosen) {
  const DiveClimbMetrics m = AnalyseDiveClimb(Synthetic(), 10, 100, 8.0, 14.0);
  ASSERT_TRUE(m.valid) << m.message;
  EXPECT_NEAR(m.dive_rate_mps, -0.5, 1e-9);
  EXPECT_NEAR(m.climb_rate_mps, 0.4, 1e-9);
}

TEST(DiveClimbMetrics, ADiveThatNeverReachesTheLowerDepthIsInvalidWithAReason) {
  VerticalTrack tr = Synthetic();
  for (double& z : tr.depth_m) z = std::min(z, 10.0);
  const DiveClimbMetrics m = AnalyseDiveClimb(tr, 10, 100);
  EXPECT_FALSE(m.valid);
  EXPECT_NE(m.message.find("dive never crossed"), std::string::npos) << m.message;
}

TEST(DiveClimbMetrics, ATrackOfMismatchedColumnsIsInvalid) {
  VerticalTrack tr = Synthetic();
  tr.pitch_rad.pop_back();
  EXPECT_FALSE(AnalyseDiveClimb(tr, 10, 100).valid);
}

}  // namespace
}  // namespace simauv
