// Closed-loop control and navigation on the Theseus vehicle: steps settle, limits hold,
// no wind-up, heading wraps, waypoints are reached in a cross current, energy balances.
#include "core/mission.h"

#include <gtest/gtest.h>

#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"

namespace simauv {
namespace {

using I = StateIndex;
constexpr double kDeg = M_PI / 180;

const Vehicle& Theseus() {
  static const Vehicle v = ReadVehicle(std::string(SIMAUV_DATA_DIR) + "/vehicles/theseus");
  return v;
}

// The shipped trials-mode gains (data/vehicles/theseus/control.yaml): integral action on
// depth and yaw, none on pitch, as on Theseus.  The heading-rate limit is lowered to 1 deg/s
// so the tests' turns are gentle.
ControllerGains Gains() {
  static const ControllerGains g = [] {
    ControllerGains r = ReadControllerGains(std::string(SIMAUV_DATA_DIR) + "/vehicles/theseus");
    r.heading_rate_limit_radps = 1.0 * kDeg;
    r.depth_rate_limit_mps = 0.3;
    return r;
  }();
  return g;
}

MissionSpec Pilot(double depth0, double heading0, std::vector<TimedSetPoints> sched, double duration) {
  MissionSpec m;
  m.start_depth_m = depth0;
  m.start_heading_rad = heading0;
  m.start_stw_mps = 2.0;
  m.mode = NavigationMode::kPilot;
  m.schedule = std::move(sched);
  m.stop.max_time_s = duration;
  m.output_interval_s = 1.0;
  return m;
}

SetPoints Sp(double depth, double heading, double speed = 2.0) {
  SetPoints s;
  s.depth_m = depth;
  s.heading_rad = heading;
  s.sog_mps = speed;
  return s;
}

Eigen::Vector3d Euler(const StateVector<double>& x) {
  return EulerFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
}

// With integral action on depth and yaw, a 10 m depth step and a 30 deg heading step settle
// with no steady error: within 5 cm and 0.1 deg after the transient.
TEST(Mission, DepthAndHeadingStepsSettleWithoutSteadyError) {
  const MissionSpec m = Pilot(20, 0, {{0, Sp(20, 0)}, {30, Sp(30, 30 * kDeg)}}, 1500);
  const MissionResult r = RunMission(Theseus(), Gains(), m);
  ASSERT_TRUE(r.ok) << r.message;
  const auto& xf = r.samples.back().x;
  EXPECT_NEAR(xf(I::kDown), 30.0, 0.05);
  EXPECT_NEAR(WrapAngle(Euler(xf)(2) - 30 * kDeg), 0.0, 0.1 * kDeg);
  // Speed over ground held by feed-forward + PID.
  EXPECT_NEAR(Measure(xf, m.environment).sog_mps, 2.0, 0.01);
}

// Plane angles and rates stay inside their limits through a hard manoeuvre (depth and
// heading reversals that saturate the planes).
TEST(Mission, PlaneAnglesAndRatesNeverExceedLimits) {
  const MissionSpec m =
      Pilot(20, 0, {{0, Sp(20, 0)}, {10, Sp(60, 170 * kDeg)}, {200, Sp(10, -100 * kDeg)}}, 400);
  const MissionResult r = RunMission(Theseus(), Gains(), m);
  ASSERT_TRUE(r.ok) << r.message;
  double worst_angle = 0, worst_rate = 0;
  for (const auto& s : r.samples) {
    for (std::size_t i = 0; i < Theseus().planes.size(); ++i) {
      const PlaneT<double>& p = Theseus().planes[i];
      worst_angle = std::max(worst_angle, std::abs(s.x(I::kDelta + i)) / p.max_deflection_rad);
      worst_rate = std::max(worst_rate, std::abs(s.x(I::kDeltaDot + i)) / p.max_rate_radps);
    }
  }
  EXPECT_LE(worst_angle, 1.0);
  EXPECT_LE(worst_rate, 1.0);
  EXPECT_GT(worst_angle, 0.8);  // the manoeuvre did saturate something
}

// After a long saturation (a depth order far beyond what the planes can do quickly) the
// integrator has not wound up: the depth overshoot on arrival is small.
TEST(Mission, NoIntegratorWindUpAfterSaturation) {
  ControllerGains g = Gains();
  g.depth_rate_limit_mps = 5.0;  // let the error grow: the bow planes saturate for minutes
  const MissionSpec m = Pilot(10, 0, {{0, Sp(10, 0)}, {5, Sp(110, 0)}}, 1500);
  const MissionResult r = RunMission(Theseus(), g, m);
  ASSERT_TRUE(r.ok) << r.message;
  double max_depth = 0;
  for (const auto& s : r.samples) max_depth = std::max(max_depth, s.x(I::kDown));
  EXPECT_LT(max_depth, 110 + 2.0);  // < 2 % of the step
  EXPECT_NEAR(r.samples.back().x(I::kDown), 110, 0.2);
}

// A heading order across north (350 -> 10 deg) turns 20 deg to starboard, not 340 to port.
TEST(Mission, HeadingWrapsThroughNorth) {
  const MissionSpec m = Pilot(20, 350 * kDeg, {{0, Sp(20, 350 * kDeg)}, {10, Sp(20, 10 * kDeg)}}, 300);
  const MissionResult r = RunMission(Theseus(), Gains(), m);
  ASSERT_TRUE(r.ok) << r.message;
  double min_r = 0;
  for (const auto& s : r.samples) min_r = std::min(min_r, s.x(I::kR));
  EXPECT_GT(min_r, -0.2 * kDeg);  // never turned to port
  EXPECT_NEAR(WrapAngle(Euler(r.samples.back().x)(2) - 10 * kDeg), 0.0, 0.5 * kDeg);
}

// Waypoint following in a 0.3 m/s cross current: every waypoint reached, cross-track error
// bounded (integral LOS removes the steady offset a plain LOS would keep).
TEST(Mission, WaypointsReachedWithBoundedCrossTrackInCrossCurrent) {
  MissionSpec m;
  m.start_depth_m = 30;
  m.start_stw_mps = 2.0;
  m.mode = NavigationMode::kWaypoint;
  m.environment.current_N_mps = Vec3(0.0, 0.3, 0.0);  // towards east
  m.waypoints = {{1500, 0, 30, 2.0}, {1500, 1500, 40, 2.0}, {0, 1500, 30, 2.0}};
  m.guidance.lookahead_m = 60;
  m.guidance.acceptance_radius_m = 30;
  m.stop.max_time_s = 4000;
  m.output_interval_s = 2;
  const MissionResult r = RunMission(Theseus(), Gains(), m);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.stop_reason, "last waypoint");
  // Once 500 m into a leg (the 90 deg corners take ~115 m of turn radius at the 1 deg/s
  // heading-rate limit), the cross-track error stays within 10 m in the cross current.
  double worst_late = 0, worst_any = 0;
  for (const auto& s : r.samples) {
    if (s.leg < 0) continue;
    const double n0 = s.leg == 0 ? 0.0 : m.waypoints[s.leg - 1].north_m;
    const double e0 = s.leg == 0 ? 0.0 : m.waypoints[s.leg - 1].east_m;
    const double dn = m.waypoints[s.leg].north_m - n0, de = m.waypoints[s.leg].east_m - e0;
    const double along = ((s.x(I::kNorth) - n0) * dn + (s.x(I::kEast) - e0) * de) / std::hypot(dn, de);
    worst_any = std::max(worst_any, std::abs(s.cross_track_m));
    if (along > 500) worst_late = std::max(worst_late, std::abs(s.cross_track_m));
  }
  EXPECT_LT(worst_late, 10.0);
  EXPECT_LT(worst_any, 200.0);
  EXPECT_EQ(r.samples.back().leg, 2);
}

// A tide (a current changing linearly in time) carries the vehicle as its integral: heading
// north with the east current c(t) = r (t - t_ref), the east position is the analytic
// r (T^2 / 2 - t_ref T) more than in still water (the heading loop keeps the water track north).
TEST(Mission, TideCurrentIsIntegratedAsALinearFunctionOfTime) {
  const double T = 600, r = 0.36 / 3600, t_ref = 200;  // 0.36 m/s per hour
  MissionSpec m = Pilot(30, 0, {{0, Sp(30, 0)}}, T);
  const MissionResult still = RunMission(Theseus(), Gains(), m);
  m.environment.current_rate_N_mps2 = Vec3(0, r, 0);
  m.environment.current_reference_time_s = t_ref;
  const MissionResult tide = RunMission(Theseus(), Gains(), m);
  ASSERT_TRUE(still.ok && tide.ok) << still.message << tide.message;
  const double drift = tide.samples.back().x(I::kEast) - still.samples.back().x(I::kEast);
  const double want = r * (0.5 * T * T - t_ref * T);  // 6 m
  EXPECT_NEAR(drift, want, 0.02 * std::abs(want));
}

// The battery energy used equals the integral of electrical power (trapezoid over 1 s
// samples of a smooth cruise), and the state of charge follows.
TEST(Mission, EnergyDrawnEqualsIntegralOfElectricalPower) {
  const MissionSpec m = Pilot(20, 0, {{0, Sp(20, 0)}, {100, Sp(40, 90 * kDeg, 1.6)}}, 1200);
  const MissionResult r = RunMission(Theseus(), Gains(), m);
  ASSERT_TRUE(r.ok) << r.message;
  double integral = 0;
  for (std::size_t k = 1; k < r.samples.size(); ++k)
    integral += 0.5 * (r.samples[k].t_s - r.samples[k - 1].t_s) *
                (r.samples[k].out.electrical_power_W + r.samples[k - 1].out.electrical_power_W);
  const double drawn = r.samples.back().x(I::kEnergy);
  EXPECT_NEAR(drawn, integral, 1e-3 * drawn);
  EXPECT_NEAR(
      StateOfCharge(Theseus().power, drawn), 1.0 - drawn / Theseus().power.battery_capacity_J, 1e-12);
}

TEST(Mission, SameMissionTwiceGivesSameOutput) {
  const MissionSpec m = Pilot(20, 0, {{0, Sp(20, 0)}, {30, Sp(25, 20 * kDeg)}}, 300);
  const MissionResult a = RunMission(Theseus(), Gains(), m), b = RunMission(Theseus(), Gains(), m);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) ASSERT_EQ(a.samples[k].x, b.samples[k].x) << k;
}

TEST(Mission, InvalidSpecThrows) {
  MissionSpec m = Pilot(20, 0, {{5, Sp(20, 0)}}, 100);
  EXPECT_THROW(RunMission(Theseus(), Gains(), m), std::invalid_argument);
}

}  // namespace
}  // namespace simauv
