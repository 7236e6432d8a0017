// Integral line-of-sight guidance against geometry by hand: the cross-track sign, the LOS
// heading law, its integral state, and leg switching at the acceptance radius.
#include "core/guidance.h"

#include <gtest/gtest.h>

#include <cmath>

namespace simauv {
namespace {

Waypoint At(double north_m, double east_m) {
  Waypoint w;
  w.north_m = north_m;
  w.east_m = east_m;
  w.depth_m = 20;
  w.sog_mps = 2;
  return w;
}

GuidanceOptions Los(double integral_gain = 0.0) {
  GuidanceOptions o;
  o.acceptance_radius_m = 50;
  o.lookahead_m = 40;
  o.integral_gain = integral_gain;
  return o;
}

// On a leg due north, east of the line is starboard (+) and west is port (-); the plain LOS
// law steers back towards the line: psi_d = -atan(y / Delta) = -atan(20 / 40).
TEST(WaypointGuidance, CrossTrackIsPositiveToStarboardOfANorthboundLeg) {
  WaypointGuidance east(0, 0, {At(1000, 0)}, Los());
  const GuidanceOutput s = east.Update(100, 20, 0.0);
  EXPECT_NEAR(s.cross_track_m, 20.0, 1e-12);
  EXPECT_NEAR(s.along_track_m, 100.0, 1e-12);
  EXPECT_NEAR(s.heading_rad, -std::atan(0.5), 1e-12);
  WaypointGuidance west(0, 0, {At(1000, 0)}, Los());
  const GuidanceOutput p = west.Update(100, -20, 0.0);
  EXPECT_NEAR(p.cross_track_m, -20.0, 1e-12);
  EXPECT_NEAR(p.heading_rad, std::atan(0.5), 1e-12);
}

// A 3-4-5 leg from (0, 0) to (300, 400): path angle atan2(400, 300); starboard is
// (-sin, cos) = (-0.8, 0.6).  A point 250 m along and 10 m to starboard is
// (150, 200) + 10 (-0.8, 0.6) = (142, 206).
TEST(WaypointGuidance, CrossAndAlongTrackOnAnObliqueLegMatchTheGeometry) {
  WaypointGuidance g(0, 0, {At(300, 400)}, Los());
  const GuidanceOutput o = g.Update(142, 206, 0.0);
  EXPECT_NEAR(o.leg_length_m, 500.0, 1e-9);
  EXPECT_NEAR(o.along_track_m, 250.0, 1e-9);
  EXPECT_NEAR(o.cross_track_m, 10.0, 1e-9);
  EXPECT_NEAR(o.heading_rad, std::atan2(400.0, 300.0) - std::atan(10.0 / 40.0), 1e-12);
}

// psi_d - path = -atan(y / Delta) -> 0 as y -> 0, and like -y / Delta for small y.
TEST(WaypointGuidance, HeadingTendsToThePathAngleAsCrossTrackVanishes) {
  const double path = std::atan2(400.0, 300.0);
  double previous = M_PI;
  for (double y : {40.0, 10.0, 1.0, 0.1, 0.01, 0.0}) {
    WaypointGuidance g(0, 0, {At(300, 400)}, Los());
    const GuidanceOutput o = g.Update(150 - 0.8 * y, 200 + 0.6 * y, 0.0);
    const double off = std::abs(o.heading_rad - path);
    EXPECT_LT(off, previous + 1e-15) << y;
    if (y > 0 && y <= 1.0) {
      EXPECT_NEAR(off / (y / 40.0), 1.0, 1e-3) << y;
    }
    previous = off;
  }
  EXPECT_NEAR(previous, 0.0, 1e-15);
}

// ILOS integral state by hand (sigma 0.02, Delta 40, y 10 m held, dt 1 s):
// first tick y_int = 0, psi_d = -atan(10 / 40); then y_int = 40 * 10 / (40^2 + 10^2) =
// 0.2352941, so the second tick steers -atan((10 + 0.02 * 0.2352941) / 40).
TEST(WaypointGuidance, IntegralStateFollowsTheIlosLaw) {
  WaypointGuidance g(0, 0, {At(1000, 0)}, Los(0.02));
  EXPECT_NEAR(g.Update(100, 10, 1.0).heading_rad, -std::atan(10.0 / 40.0), 1e-12);
  const double y_int = 40.0 * 10.0 / (1600.0 + 100.0);
  EXPECT_NEAR(g.Update(100, 10, 1.0).heading_rad, -std::atan((10.0 + 0.02 * y_int) / 40.0), 1e-12);
}

// Route (0,0) -> (1000,0) -> (1000,1000), acceptance radius 50 m: 60 m short of the first
// waypoint is still leg 0; 40 m short switches to leg 1 (due east, so the point 40 m south
// of its line is 40 m to starboard); inside 50 m of the last one the route is finished.
TEST(WaypointGuidance, AcceptanceRadiusSwitchesLegs) {
  WaypointGuidance g(0, 0, {At(1000, 0), At(1000, 1000)}, Los());
  GuidanceOutput o = g.Update(940, 0, 0.0);
  EXPECT_EQ(o.leg, 0);
  EXPECT_NEAR(o.heading_rad, 0.0, 1e-12);
  o = g.Update(960, 0, 0.0);
  EXPECT_EQ(o.leg, 1);
  EXPECT_FALSE(o.finished);
  EXPECT_NEAR(o.cross_track_m, 40.0, 1e-9);
  EXPECT_NEAR(o.along_track_m, 0.0, 1e-9);
  EXPECT_NEAR(o.heading_rad, M_PI / 2 - std::atan(1.0), 1e-12);
  o = g.Update(1000, 955, 0.0);
  EXPECT_EQ(o.leg, 1);
  EXPECT_TRUE(o.finished);
}

// Overshooting a leg's end outside the acceptance radius (along >= length) also switches.
TEST(WaypointGuidance, PassingTheLegsEndSwitchesLegsOutsideTheRadius) {
  WaypointGuidance g(0, 0, {At(1000, 0), At(1000, 1000)}, Los());
  const GuidanceOutput o = g.Update(1010, -100, 0.0);
  EXPECT_EQ(o.leg, 1);
}

}  // namespace
}  // namespace simauv
