// Run summaries against hand-built sample sequences whose extremes and manoeuvre metrics are
// known in closed form: a dive at a constant rate, a level leg in a cross current.
#include "core/mission_summary.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/test_vehicle.h"

namespace simauv {
namespace {

using I = StateIndex;

// The samples are exact; the analysis interpolates linearly between them, which is exact
// for the piecewise-linear profiles below up to rounding.
constexpr double kExact = 1e-9;

MissionSample At(
    double t, double north, double depth, double roll, double pitch, double u, double depth_sp) {
  MissionSample s;
  s.t_s = t;
  s.x.setZero();
  s.x(I::kNorth) = north;
  s.x(I::kDown) = depth;
  s.x.segment<4>(I::kQw) = QuaternionFromEuler(roll, pitch, 0);
  s.x(I::kU) = u;
  s.set_points.depth_m = depth_sp;
  return s;
}

// Level at 4 m for 20 s, ordered to 14 m at t = 20 s: down at 0.2 m/s (t 20-70 s), held
// at 14 m to t = 100 s, ordered up at t = 100 s: up at 0.25 m/s (t 100-140 s), then level.
// North at 2 m/s all along.  Pitch -0.05 rad while diving, +0.08 rad climbing, 0 level.
MissionResult DiveProfile() {
  MissionResult r;
  constexpr double kSog = 2.0;
  for (int k = 0; k <= 160; ++k) {
    const double t = k;
    double depth = 4, pitch = 0, sp = 4;
    if (t > 20 && t <= 70) depth = 4 + 0.2 * (t - 20), pitch = -0.05;
    if (t > 70) depth = 14;
    if (t > 100 && t <= 140) depth = 14 - 0.25 * (t - 100), pitch = 0.08;
    if (t > 140) depth = 4;
    if (t > 20) sp = 14;
    if (t > 100) sp = 4;
    MissionSample s = At(t, kSog * t, depth, 0.01 * std::sin(t), pitch, kSog, sp);
    s.cross_track_m = t == 50 ? -3.5 : 0.0;
    s.distance_ground_m = kSog * t;
    s.distance_water_m = kSog * t;
    r.samples.push_back(s);
  }
  return r;
}

TEST(MissionSummary, DiveRateBetweenSixAndTwelveMetresIsTheProfilesRate) {
  const Vehicle v = testing::MakeTestTorpedo();
  MissionSpec spec;
  DiveClimbRequest q;  // orders from the run's depth set point
  const RunSummary s = SummarizeMission(v, spec, DiveProfile(), ManoeuvreRequests{q, std::nullopt});
  ASSERT_TRUE(s.dive_climb.has_value());
  const DiveClimbAnalysis& a = *s.dive_climb;
  ASSERT_TRUE(a.metrics.valid) << a.metrics.message;
  EXPECT_TRUE(a.orders_from_run);
  // The set point first steps between the samples at 20 and 21 s, back between 100 and 101 s.
  EXPECT_DOUBLE_EQ(a.dive_order_s, 20);
  EXPECT_DOUBLE_EQ(a.climb_order_s, 100);
  EXPECT_NEAR(a.metrics.dive_rate_mps, -0.2, kExact);
  EXPECT_NEAR(a.metrics.climb_rate_mps, 0.25, kExact);
  // Trajectory angle: atan(vertical / horizontal speed).
  EXPECT_NEAR(a.metrics.dive_trajectory_rad, -std::atan(0.2 / 2.0), kExact);
  EXPECT_NEAR(a.metrics.climb_trajectory_rad, std::atan(0.25 / 2.0), kExact);
  EXPECT_NEAR(a.metrics.max_dive_pitch_rad, -0.05, kExact);
  EXPECT_NEAR(a.metrics.max_climb_pitch_rad, 0.08, kExact);
  EXPECT_NEAR(a.metrics.peak_descent_rate_mps, -0.2, kExact);
  EXPECT_NEAR(a.metrics.peak_ascent_rate_mps, 0.25, kExact);
}

TEST(MissionSummary, OrdersFromTheMissionAreUsedAsGiven) {
  const Vehicle v = testing::MakeTestTorpedo();
  DiveClimbRequest q;
  q.dive_order_s = 10;
  q.climb_order_s = 90;
  const RunSummary s =
      SummarizeMission(v, MissionSpec{}, DiveProfile(), ManoeuvreRequests{q, std::nullopt});
  ASSERT_TRUE(s.dive_climb && s.dive_climb->metrics.valid);
  EXPECT_FALSE(s.dive_climb->orders_from_run);
  EXPECT_DOUBLE_EQ(s.dive_climb->dive_order_s, 10);
  EXPECT_NEAR(s.dive_climb->metrics.dive_rate_mps, -0.2, kExact);
}

TEST(MissionSummary, ASetPointThatNeverGoesDownIsAnInvalidAnalysisNotAThrow) {
  const Vehicle v = testing::MakeTestTorpedo();
  MissionResult r;
  for (int k = 0; k < 10; ++k) r.samples.push_back(At(k, 0, 5, 0, 0, 1, 5));
  const RunSummary s =
      SummarizeMission(v, MissionSpec{}, r, ManoeuvreRequests{DiveClimbRequest{}, std::nullopt});
  ASSERT_TRUE(s.dive_climb.has_value());
  EXPECT_FALSE(s.dive_climb->metrics.valid);
  EXPECT_EQ(s.dive_climb->metrics.message, "the depth set point never went down and then up");
}

TEST(MissionSummary, ExtremesAreThoseOfTheProfile) {
  const Vehicle v = testing::MakeTestTorpedo();
  MissionResult r = DiveProfile();
  r.max_plane_rate_radps.assign(v.planes.size(), 0.1);
  r.max_plane_angle_rad.assign(v.planes.size(), 0.2);
  r.max_plane_rate_radps[2] = 0.17;
  r.max_plane_angle_rad[1] = 0.3;
  const RunSummary s = SummarizeMission(v, MissionSpec{}, r, {});
  const RunExtremes& e = s.extremes;
  EXPECT_NEAR(e.max_depth_m, 14, kExact);
  EXPECT_NEAR(e.min_depth_m, 4, kExact);
  EXPECT_NEAR(e.min_pitch_rad, -0.05, kExact);
  EXPECT_NEAR(e.max_pitch_rad, 0.08, kExact);
  EXPECT_NEAR(e.max_abs_pitch_rad, 0.08, kExact);
  // The roll profile is 0.01 sin t at the whole-second samples.
  double roll = 0;
  for (int k = 0; k <= 160; ++k) roll = std::max(roll, std::abs(0.01 * std::sin(k)));
  EXPECT_NEAR(e.max_abs_roll_rad, roll, kExact);
  EXPECT_NEAR(e.max_abs_cross_track_m, 3.5, kExact);
  EXPECT_DOUBLE_EQ(e.max_plane_rate_radps.value, 0.17);
  EXPECT_EQ(e.max_plane_rate_radps.plane, v.planes[2].name);
  EXPECT_DOUBLE_EQ(e.max_plane_angle_rad.value, 0.3);
  EXPECT_EQ(e.max_plane_angle_rad.plane, v.planes[1].name);
  EXPECT_DOUBLE_EQ(s.duration_s, 160);
  EXPECT_DOUBLE_EQ(s.distance_over_ground_m, 320);
  EXPECT_NEAR(s.final_state.depth_m, 4, kExact);
  EXPECT_EQ(s.waypoints_reached, -1);  // not a waypoint mission
  EXPECT_FALSE(s.dive_climb.has_value());
  EXPECT_FALSE(s.steady.has_value());
}

TEST(MissionSummary, SteadyMeansInACrossCurrentAddTheCurrentToTheSpeedOverGround) {
  const Vehicle v = testing::MakeTestTorpedo();
  MissionSpec spec;
  spec.environment.current_N_mps = Vec3(0, 0.3, 0);  // towards east, across the northward track
  MissionResult r;
  for (int k = 0; k <= 100; ++k) {
    // Speed through the water 1.0 m/s for t < 50 s, then 1.5 m/s; pitch 0.02 rad throughout.
    MissionSample s = At(k, 0, 20, 0, 0.02, k < 50 ? 1.0 : 1.5, 20);
    s.x(I::kPropN) = (k < 50 ? 120.0 : 180.0) / 60;
    s.out.electrical_power_W = k < 50 ? 800 : 1500;
    r.samples.push_back(s);
  }
  SteadyRequest q;
  q.from_s = 60;
  q.to_s = 90;
  const RunSummary s = SummarizeMission(v, spec, r, ManoeuvreRequests{std::nullopt, q});
  ASSERT_TRUE(s.steady.has_value());
  const SteadyMeans& m = *s.steady;
  EXPECT_EQ(m.samples, 31);  // t = 60 ... 90 s inclusive
  // The body x axis points 0.02 rad nose-up: horizontal water speed 1.5 cos 0.02.
  EXPECT_NEAR(m.sog_mps, std::hypot(1.5 * std::cos(0.02), 0.3), kExact);
  EXPECT_NEAR(m.stw_mps, 1.5, kExact);
  EXPECT_NEAR(m.rpm, 180, kExact);
  EXPECT_NEAR(m.pitch_rad, 0.02, kExact);
  EXPECT_NEAR(m.electrical_power_W, 1500, kExact);
}

TEST(MissionSummary, PilotDistancesAreTheTrapezoidOfTheSpeeds) {
  const Vehicle v = testing::MakeTestTorpedo();
  SimulationResult r;
  // Speed through the water ramps 1 -> 2 m/s over 10 s in still water, north: 15 m both ways.
  for (int k = 0; k <= 10; ++k) {
    Sample s;
    s.t_s = k;
    s.x.setZero();
    s.x.segment<4>(I::kQw) = QuaternionFromEuler(0, 0, 0);
    s.x(I::kU) = 1 + 0.1 * k;
    s.x(I::kNorth) = k + 0.05 * k * k;
    s.x(I::kDown) = 30 - k;
    s.x(I::kDelta + 0) = k == 4 ? -0.25 : 0.0;
    r.samples.push_back(s);
  }
  const RunSummary s = SummarizePilot(v, r);
  EXPECT_NEAR(s.distance_through_water_m, 15, kExact);
  EXPECT_NEAR(s.distance_over_ground_m, 15, kExact);
  EXPECT_DOUBLE_EQ(s.duration_s, 10);
  EXPECT_NEAR(s.extremes.max_depth_m, 30, kExact);
  EXPECT_NEAR(s.extremes.min_depth_m, 20, kExact);
  EXPECT_DOUBLE_EQ(s.extremes.max_plane_angle_rad.value, 0.25);
  EXPECT_EQ(s.extremes.max_plane_angle_rad.plane, v.planes[0].name);
}

}  // namespace
}  // namespace simauv
