// The schedule flown through the 6-DOF model (open-loop pilot) costs what was predicted.
#include <gtest/gtest.h>

#include "optimize/flight_check.h"
#include "optimize/speed_optimizer.h"
#include "tests/core/test_vehicle.h"

namespace simauv::optimize {
namespace {

// Issue 4: the flown schedule's energy within 2 % of the prediction.  The open-loop pilot
// holds the trim, so the difference is the steady model's omission of trim angles and the
// rpm transients between legs.
constexpr double kEnergyTolerance = 0.02;
constexpr double kTimeTolerance = 0.02;

SpeedProblem TwoLegs() {
  SpeedProblem p;
  p.objective = Objective::kMinEnergy;
  p.speed_max_mps = 2.6;
  p.battery.capacity_J = 10e3 * 3600;
  Leg a;
  a.length_m = 8e3;
  a.current_along_mps = -0.3;
  a.hotel_W = 100;
  Leg b;
  b.length_m = 8e3;
  b.current_along_mps = 0.2;
  b.current_cross_mps = 0.1;
  b.hotel_W = 200;
  p.legs = {a, b};
  return p;
}

TEST(FlightCheck, OpenLoopPilotUsesThePredictedEnergyAndTime) {
  const Vehicle v = testing::MakeTestTorpedo();
  const SpeedProblem p = TwoLegs();
  OptimizeOptions o;
  o.collocation.nodes = 40;
  const Schedule s = OptimizeSpeedSchedule(v, p, o);
  ASSERT_TRUE(s.HasAnswer()) << s.message;
  const PlanningProblem plan = BuildPlanningProblem(v, p);
  const FlightCheck f = FlyScheduleOpenLoop(v, plan.env, plan.battery, s);
  ASSERT_TRUE(f.ok) << f.message;
  EXPECT_NEAR(f.predicted_energy_J, s.energy_J, 1e-9 * s.energy_J);
  EXPECT_NEAR(f.energy_error, 0.0, kEnergyTolerance);
  EXPECT_NEAR(f.duration_error, 0.0, kTimeTolerance);
  EXPECT_NEAR(f.distance_m, 16e3, 1e-6);
  EXPECT_LT(f.max_pitch_deg, 5.0);  // the pilot kept it in trim
}

TEST(FlightCheck, AnUncompensatedPayloadCostsWhatTheSteadyModelLeavesOut) {
  // 5 kg aboard the test torpedo, whose tanks start empty: the ballast cannot offset it, the
  // vehicle flies nose-up for lift and the induced drag costs energy the steady model (zero
  // incidence, no weight) does not see.  The check is there to show such gaps.
  const Vehicle v = testing::MakeTestTorpedo();
  SpeedProblem p = TwoLegs();
  p.legs[1].payload_kg = 5;
  OptimizeOptions o;
  o.collocation.nodes = 40;
  const Schedule s = OptimizeSpeedSchedule(v, p, o);
  ASSERT_TRUE(s.HasAnswer()) << s.message;
  const PlanningProblem plan = BuildPlanningProblem(v, p);
  const FlightCheck f = FlyScheduleOpenLoop(v, plan.env, plan.battery, s);
  ASSERT_TRUE(f.ok) << f.message;
  EXPECT_GT(f.energy_error, 0.01);
  EXPECT_GT(f.max_pitch_deg, 2.0);
}

TEST(FlightCheck, SetpointsCarryTheScheduleForAClosedLoopFlier) {
  const Vehicle v = testing::MakeTestTorpedo();
  OptimizeOptions o;
  o.collocation.nodes = 20;
  const Schedule s = OptimizeSpeedSchedule(v, TwoLegs(), o);
  ASSERT_TRUE(s.HasAnswer()) << s.message;
  const SpeedSetpoints sp = SetpointsFromSchedule(s);
  ASSERT_EQ(sp.distance_m.size(), s.nodes.size());
  for (std::size_t i = 1; i < sp.distance_m.size(); ++i) EXPECT_GE(sp.distance_m[i], sp.distance_m[i - 1]);
  // A stand-in flier that flies the set points exactly: no error against the prediction.
  const ClosedLoopFlier exact = [&](const Vehicle&, const SpeedSetpoints& set) {
    FlightCheck f;
    f.ok = true;
    f.method = "exact stand-in";
    f.simulated_energy_J = s.energy_J;
    f.simulated_duration_s = set.time_s.back() - set.time_s.front();
    return f;
  };
  const FlightCheck f = FlyScheduleClosedLoop(v, s, exact);
  EXPECT_TRUE(f.ok);
  EXPECT_NEAR(f.energy_error, 0.0, 1e-12);
  EXPECT_NEAR(f.duration_error, 0.0, 1e-12);
}

}  // namespace
}  // namespace simauv::optimize
