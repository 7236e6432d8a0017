// The one closed-loop flier (core/flight_check.h): a uniform current only adds c t to the
// ground distance; still water plus added distance against RunMission flown in the real
// current (a second model of the same flight); the measured window.
#include "core/flight_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/mission.h"
#include "core/state.h"
#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"

namespace simauv {
namespace {

const std::string kTheseus = std::string(SIMAUV_DATA_DIR) + "/vehicles/theseus";

struct Fixture {
  Vehicle vehicle = ReadVehicle(kTheseus);
  ControllerGains gains = ReadControllerGains(kTheseus, vehicle);
};

const Fixture& Theseus() {
  static const Fixture f;
  return f;
}

FlightPlan OneLeg(double v_mps, bool over_ground, double current_mps, double duration_s) {
  FlightLeg leg;
  leg.start_stw_mps = over_ground ? v_mps - current_mps : v_mps;
  FlightStep step;
  step.depth_m = 50.0;
  (over_ground ? step.sog_mps : step.stw_mps) = v_mps;
  leg.steps = {step};
  leg.current_along_mps = current_mps;
  leg.planned_depth_m = 50.0;
  leg.duration_s = duration_s;
  FlightPlan plan;
  plan.legs = {leg};
  plan.output_interval_s = 10;
  return plan;
}

TEST(FlightPlan, AUniformCurrentAddsCurrentTimesTimeToTheGroundDistance) {
  const Fixture& t = Theseus();
  const Flight still = FlyPlan(t.vehicle, t.gains, Environment{}, OneLeg(1.8, false, 0.0, 1200));
  const Flight head = FlyPlan(t.vehicle, t.gains, Environment{}, OneLeg(1.8, false, -0.3, 1200));
  ASSERT_TRUE(still.ok && head.ok);
  ASSERT_EQ(still.samples.size(), head.samples.size());
  for (std::size_t i = 0; i < still.samples.size(); ++i) {
    EXPECT_EQ(still.samples[i].electrical_J, head.samples[i].electrical_J);
    EXPECT_NEAR(head.samples[i].ground_m - still.samples[i].ground_m, -0.3 * still.samples[i].t_s, 1e-6);
  }
}

// The same flight flown by RunMission in the real current, the loop holding speed over ground.
TEST(FlightPlan, StillWaterPlusCurrentAgreesWithTheMissionInTheRealCurrent) {
  const Fixture& t = Theseus();
  const double c = -0.3, w = 1.7, T = 1500;
  const Flight f = FlyPlan(t.vehicle, t.gains, Environment{}, OneLeg(w, true, c, T));
  ASSERT_TRUE(f.ok) << f.message;

  MissionSpec m;
  m.start_depth_m = 50;
  m.start_stw_mps = w - c;
  m.environment.current_N_mps = Vec3(c, 0, 0);  // heading north: along the track
  TimedSetPoints sp;
  sp.set_points.depth_m = 50;
  sp.set_points.speed_control = true;
  sp.set_points.sog_mps = w;
  m.schedule = {sp};
  m.output_interval_s = 10;
  m.stop.max_time_s = T;
  m.stop.at_last_waypoint = false;
  const MissionResult r = RunMission(t.vehicle, t.gains, m);
  ASSERT_TRUE(r.ok) << r.message;
  const MissionSample& end = r.samples.back();
  EXPECT_NEAR(f.samples.back().t_s, end.t_s, 1e-9);
  EXPECT_NEAR(f.samples.back().ground_m / end.distance_ground_m, 1.0, 1e-4);
  EXPECT_NEAR(f.samples.back().electrical_J / end.x(StateIndex::kEnergy), 1.0, 1e-4);
}

TEST(FlightPlan, TheWindowStartsAfterTheSettlingTimeAndCoversTheLength) {
  const Fixture& t = Theseus();
  FlightPlan plan = OneLeg(2.0, true, 0.0, 1000);
  plan.settle_s = 200;
  plan.window_m = 1000;
  const Flight f = FlyPlan(t.vehicle, t.gains, Environment{}, plan);
  ASSERT_TRUE(f.ok && f.window.ok) << f.message << f.window.message;
  EXPECT_GE(f.window.start_s, 200 - 1e-9);
  EXPECT_LT(f.window.start_s, 200 + plan.output_interval_s);
  EXPECT_GE(f.window.distance_m, 1000);
  EXPECT_LT(f.window.distance_m, 1000 + 2.0 * plan.output_interval_s * 1.01);
  EXPECT_NEAR(f.window.distance_m / (f.window.end_s - f.window.start_s), 2.0, 2e-3);  // the loop holds w
  plan.window_m = 1e6;
  EXPECT_FALSE(FlyPlan(t.vehicle, t.gains, Environment{}, plan).window.ok);
}

TEST(FlightPlan, InvalidPlansThrow) {
  const Fixture& t = Theseus();
  EXPECT_THROW(FlyPlan(t.vehicle, t.gains, Environment{}, FlightPlan{}), std::invalid_argument);
  FlightPlan p = OneLeg(2.0, false, 0.0, 0.0);
  EXPECT_THROW(FlyPlan(t.vehicle, t.gains, Environment{}, p), std::invalid_argument);
}

}  // namespace
}  // namespace simauv
