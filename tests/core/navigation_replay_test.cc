// The navigation replay (core/navigation_replay.h) against the mission loop it stands in for:
// over an `estimated` flight's own true track it is that flight's navigation, tick for tick;
// over the truth flight of the same mission it differs only by the path's change.
#include "core/navigation_replay.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/mission.h"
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

// 900 s at 2 m/s on a 60 deg heading at 30 m on the shipped sensors.yaml, a beacon 1.2 km
// down the track heard within 400 m (fixes from about 400 s to 800 s).
MissionSpec Straight(std::uint64_t seed, bool beacon) {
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
  m.stop.max_time_s = 900;
  m.output_interval_s = 900;
  NavigationSolutionSpec& n = m.navigation_solution;
  n.source = NavigationSource::kEstimated;
  n.seed = seed;
  n.sensors = ReadSensors(Folder());
  // The constant errors set (metres in 900 s); the noise still comes from the seed.
  SensorErrors e = DrawSensorErrors(n.sensors, seed);
  e.dvl_scale_error = 0.01;
  e.heading_bias_rad = 0.3 * kDeg;
  n.errors = e;
  n.bottom_depth_m = 100;
  if (beacon) {
    n.fixes.beacon = true;
    n.fixes.beacon_ned_m = Eigen::Vector3d(1200 * std::cos(60 * kDeg), 1200 * std::sin(60 * kDeg), 10);
    n.fixes.beacon_range_m = 400;
  }
  return m;
}

Eigen::Vector2d FinalError(const MissionResult& r) {
  const MissionSample& s = r.samples.back();
  return {s.nav_north_m - s.x(I::kNorth), s.nav_east_m - s.x(I::kEast)};
}

TEST(NavigationReplay, OverItsOwnTrackIsTheFlightsNavigation) {
  const Vehicle v = ReadVehicle(Folder());
  const ControllerGains g = ReadControllerGains(Folder());
  for (bool beacon : {false, true}) {
    const MissionSpec spec = Straight(7, beacon);
    TrueTrack track;
    const MissionResult r = RunMission(v, g, spec, {}, {}, track.Recorder());
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(static_cast<long>(track.points().size()), r.controller_ticks + 1);
    const NavigationReplay rep = ReplayNavigation(track, spec.navigation_solution);
    const Eigen::Vector2d e = FinalError(r);
    EXPECT_GT(e.norm(), beacon ? 0.01 : 10.0);
    EXPECT_NEAR(rep.error_north_m, e(0), 1e-9 * (1 + e.norm())) << beacon;
    EXPECT_NEAR(rep.error_east_m, e(1), 1e-9 * (1 + e.norm())) << beacon;
    EXPECT_EQ(rep.fixes, r.navigation_fixes);
    if (beacon) {
      EXPECT_GT(rep.fixes, 10);
    }
  }
}

// The replay over the truth flight against the closed loop steering on its estimate: the
// path differs by the navigation error (metres over 1.8 km), and the return error with it, by
// a fraction of it.
TEST(NavigationReplay, OverTheTruthFlightAgreesWithTheClosedLoop) {
  const Vehicle v = ReadVehicle(Folder());
  const ControllerGains g = ReadControllerGains(Folder());
  MissionSpec truth = Straight(11, false);
  truth.navigation_solution.source = NavigationSource::kTruth;
  TrueTrack track;
  ASSERT_TRUE(RunMission(v, g, truth, {}, {}, track.Recorder()).ok);
  const MissionResult closed = RunMission(v, g, Straight(11, false));
  ASSERT_TRUE(closed.ok);
  const NavigationReplay rep = ReplayNavigation(track, Straight(11, false).navigation_solution);
  const double e = FinalError(closed).norm();
  EXPECT_GT(e, 10.0);
  EXPECT_NEAR(rep.error_m, e, 0.02 * e);
  std::printf("closed loop %.3f m, replay over the truth flight %.3f m\n", e, rep.error_m);
}

TEST(NavigationReplay, EmptyTrackIsRefused) {
  EXPECT_THROW(ReplayNavigation(TrueTrack{}, NavigationSolutionSpec{}), std::invalid_argument);
}

}  // namespace
}  // namespace simauv
