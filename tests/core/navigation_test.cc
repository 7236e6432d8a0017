// The navigation solution in the mission loop (Theseus): `truth` leaves the run as it was,
// `estimated` with perfect instruments tracks the truth, a DVL scale error k puts the
// estimate k x distance ahead of the vehicle, the run repeats for a seed, and a recovery
// point is judged against the true end position.
#include "core/navigation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mission.h"
#include "core/mission_summary.h"
#include "missions/control_reader.h"
#include "missions/sensor_reader.h"
#include "missions/vehicle_reader.h"

namespace simauv {
namespace {

using I = StateIndex;
constexpr double kDeg = M_PI / 180;

const std::string& Folder() {
  static const std::string f = std::string(SIMAUV_DATA_DIR) + "/vehicles/theseus";
  return f;
}
const Vehicle& Theseus() {
  static const Vehicle v = ReadVehicle(Folder());
  return v;
}
const ControllerGains& Gains() {
  static const ControllerGains g = ReadControllerGains(Folder());
  return g;
}

// 600 s at 2 m/s on a 60 deg heading at 30 m.
MissionSpec Straight() {
  MissionSpec m;
  m.start_depth_m = 30;
  m.start_heading_rad = 60 * kDeg;
  m.start_stw_mps = 2.0;
  m.mode = NavigationMode::kHeading;
  TimedSetPoints t;
  t.set_points.depth_m = 30;
  t.set_points.heading_rad = 60 * kDeg;
  t.set_points.sog_mps = 2.0;
  m.schedule = {t};
  m.stop.max_time_s = 600;
  m.output_interval_s = 10;
  return m;
}

double FinalError(const MissionResult& r) {
  const MissionSample& s = r.samples.back();
  return std::hypot(s.nav_north_m - s.x(I::kNorth), s.nav_east_m - s.x(I::kEast));
}

TEST(Navigation, TruthSolutionReportsTheTruthAndNoOutcome) {
  const MissionSpec spec = Straight();
  const MissionResult r = RunMission(Theseus(), Gains(), spec);
  ASSERT_TRUE(r.ok) << r.message;
  for (const MissionSample& s : r.samples) {
    EXPECT_EQ(s.nav_north_m, s.x(I::kNorth));
    EXPECT_EQ(s.nav_east_m, s.x(I::kEast));
  }
  EXPECT_FALSE(MissionNavigation(spec, r).has_value());
  EXPECT_EQ(r.navigation_fixes, 0);
}

// Perfect instruments: the filter's Euler dead reckoning at 2 Hz follows the vehicle to
// within 0.1 % of the distance, and the flight is the truth run's within a metre.
TEST(Navigation, PerfectInstrumentsTrackTheTruth) {
  MissionSpec truth = Straight(), est = Straight();
  est.navigation_solution.source = NavigationSource::kEstimated;
  const MissionResult a = RunMission(Theseus(), Gains(), truth);
  const MissionResult b = RunMission(Theseus(), Gains(), est);
  ASSERT_TRUE(a.ok && b.ok);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  EXPECT_LT(FinalError(b), 1e-3 * b.samples.back().distance_ground_m);
  EXPECT_LT(
      (a.samples.back().x.segment<3>(I::kNorth) - b.samples.back().x.segment<3>(I::kNorth)).norm(), 1.0);
}

// The DVL reads 1 % fast: the estimate runs ahead by 1 % of the distance over ground
// (the analytic dead-reckoning drift), within 3 % of it plus 0.5 m.
TEST(Navigation, DvlScaleErrorPutsTheEstimateAheadByScaleTimesDistance) {
  MissionSpec spec = Straight();
  NavigationSolutionSpec& n = spec.navigation_solution;
  n.source = NavigationSource::kEstimated;
  n.sensors.dvl_max_altitude_m = 200;
  n.sensors.dvl_noise_mps = 0.01;
  n.sensors.dvl_scale_error = 0.01;  // the filter's prior
  n.bottom_depth_m = 100;
  SensorErrors e;
  e.dvl_scale_error = 0.01;
  n.errors = e;
  const MissionResult r = RunMission(Theseus(), Gains(), spec);
  ASSERT_TRUE(r.ok) << r.message;
  const double d = r.samples.back().distance_ground_m;
  EXPECT_GT(d, 1100);
  EXPECT_NEAR(FinalError(r), 0.01 * d, 0.03 * 0.01 * d + 0.5);
  const std::optional<NavigationOutcome> o = MissionNavigation(spec, r);
  ASSERT_TRUE(o.has_value());
  EXPECT_NEAR(o->final_error_fraction, 0.01, 0.0004);
}

// The shipped sensors.yaml flown twice with one seed gives one run; another seed another.
TEST(Navigation, SeedRepeatsTheRun) {
  MissionSpec spec = Straight();
  spec.stop.max_time_s = 120;
  spec.navigation_solution.source = NavigationSource::kEstimated;
  spec.navigation_solution.sensors = ReadSensors(Folder());
  spec.navigation_solution.seed = 4;
  const MissionResult a = RunMission(Theseus(), Gains(), spec);
  const MissionResult b = RunMission(Theseus(), Gains(), spec);
  spec.navigation_solution.seed = 5;
  const MissionResult c = RunMission(Theseus(), Gains(), spec);
  ASSERT_TRUE(a.ok && b.ok && c.ok);
  EXPECT_EQ(a.samples.back().x, b.samples.back().x);
  EXPECT_EQ(a.samples.back().nav_north_m, b.samples.back().nav_north_m);
  EXPECT_NE(a.samples.back().nav_north_m, c.samples.back().nav_north_m);
}

// A recovery point 1200 m along the track with a 30 m capture radius: judged on the true end
// position (about 1200 m along after 600 s at 2 m/s), and missed with a 1 m radius.
TEST(Navigation, RecoveryIsJudgedOnTheTrueEndPosition) {
  MissionSpec spec = Straight();
  const MissionResult r = RunMission(Theseus(), Gains(), spec);
  ASSERT_TRUE(r.ok);
  const StateVector<double>& x = r.samples.back().x;
  RecoveryPoint p;
  p.north_m = x(I::kNorth) + 3.0;
  p.east_m = x(I::kEast) - 4.0;  // 5 m from the end
  p.capture_radius_m = 6;
  spec.navigation_solution.recovery = p;
  std::optional<NavigationOutcome> o = MissionNavigation(spec, r);
  ASSERT_TRUE(o.has_value());
  EXPECT_NEAR(o->recovery_miss_m, 5.0, 1e-9);
  EXPECT_TRUE(o->captured);
  spec.navigation_solution.recovery->capture_radius_m = 4;
  o = MissionNavigation(spec, r);
  EXPECT_FALSE(o->captured);
  EXPECT_EQ(o->final_error_m, 0.0);  // on the truth
}

TEST(Navigation, InvalidSpecsAreRefused) {
  NavigationSolutionSpec n;
  std::string why;
  EXPECT_TRUE(n.IsValid(&why)) << why;
  n.source = NavigationSource::kEstimated;
  n.fixes.beacon = true;
  n.fixes.beacon_range_m = 1000;
  EXPECT_FALSE(n.IsValid(&why));
  EXPECT_NE(why.find("beacon"), std::string::npos) << why;
  n.sensors.beacon_fix_noise_m = 3;
  EXPECT_TRUE(n.IsValid(&why)) << why;
  n.sensors.dvl_noise_mps = -1;
  EXPECT_FALSE(n.IsValid(&why));
}

}  // namespace
}  // namespace simauv
