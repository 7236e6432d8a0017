// The schedule flown through the 6-DOF model (open-loop pilot, and closed loop by the
// vehicle's own controller) costs what was predicted.
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "optimize/flight_check.h"
#include "optimize/speed_optimizer.h"
#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"
#include "optimize/planning_problem.h"
#include "tests/core/test_vehicle.h"

namespace simauv::optimize {
namespace {

namespace fs = std::filesystem;

// Issue 4: the flown schedule's energy within 2 % of the prediction.  The open-loop pilot
// holds the trim, so the difference is the steady model's omission of trim angles and the
// rpm transients between legs.
constexpr double kEnergyTolerance = 0.02;
constexpr double kTimeTolerance = 0.02;

SpeedProblem TwoLegs() {
  SpeedProblem p;
  p.objective = Objective::kMinEnergy;
  p.stw_max_mps = 2.6;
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

// The progress a flight check reports: more than one call, never backwards, within (0, 1],
// ending at (nearly) the whole schedule.
void ExpectProgress(const std::vector<double>& p) {
  ASSERT_GE(p.size(), 2u);
  EXPECT_GT(p.front(), 0.0);
  for (std::size_t k = 1; k < p.size(); ++k) EXPECT_GE(p[k], p[k - 1]) << k;
  EXPECT_LE(p.back(), 1.0 + 1e-12);
  EXPECT_GT(p.back(), 0.9);
}

TEST(FlightCheck, OpenLoopPilotUsesThePredictedEnergyAndTime) {
  const Vehicle v = testing::MakeTestTorpedo();
  const SpeedProblem p = TwoLegs();
  OptimizeOptions o;
  o.collocation.nodes = 40;
  const Schedule s = OptimizeSpeedSchedule(v, p, o);
  ASSERT_TRUE(s.HasAnswer()) << s.message;
  const PlanningProblem plan = BuildPlanningProblem(v, p);
  std::vector<double> progress;
  FlightCheckOptions fo;
  fo.progress = [&](double x) { progress.push_back(x); };
  const FlightCheck f = FlyScheduleOpenLoop(v, plan.env, plan.battery, s, fo);
  ASSERT_TRUE(f.ok) << f.message;
  ExpectProgress(progress);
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

TEST(FlightCheck, TheseusFlownByItsOwnControllerUsesThePredictedEnergy) {
  // Issue 4's check: the schedule flown by the full 6-DOF model with the vehicle's control
  // computer (data/vehicles/theseus/control.yaml, 2 Hz), a head-current leg then a
  // following-current leg with more hotel load.  The controller flies the planes to hold
  // depth against the vehicle's trim, which the steady model leaves out: that and the
  // speed transients between legs are the difference.
  const fs::path dir = fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus";
  const Vehicle v = ReadVehicle(dir);
  const ControllerGains gains = ReadControllerGains(dir, v);
  SpeedProblem p;
  p.objective = Objective::kMinEnergy;
  p.stw_max_mps = 2.6;
  p.battery.capacity_J = 250e3 * 3600;
  Leg a;
  a.length_m = 6e3;
  a.depth_m = 50;
  a.current_along_mps = -0.2;
  a.hotel_W = 2000;
  Leg b = a;
  b.current_along_mps = 0.2;
  b.hotel_W = 3000;
  p.legs = {a, b};
  OptimizeOptions o;
  o.collocation.nodes = 20;
  const Schedule s = OptimizeSpeedSchedule(v, p, o);
  ASSERT_TRUE(s.HasAnswer()) << s.message;
  const PlanningProblem plan = BuildPlanningProblem(v, p);
  std::vector<double> progress;
  FlightCheckOptions fo;
  fo.progress = [&](double x) { progress.push_back(x); };
  const FlightCheck f = FlyScheduleWithController(v, gains, plan.env, plan.battery, s, fo);
  ASSERT_TRUE(f.ok) << f.message;
  ExpectProgress(progress);
  EXPECT_NEAR(f.distance_m, 12e3, 1e-6);
  EXPECT_NEAR(f.energy_error, 0.0, kEnergyTolerance)
      << f.simulated_energy_J << " J flown, " << f.predicted_energy_J << " predicted";
  EXPECT_NEAR(f.duration_error, 0.0, kTimeTolerance);
  EXPECT_LT(f.depth_error_m, 2.0) << "the depth loop held the leg's depth";
  EXPECT_GT(f.integrator_steps, 0);
}

}  // namespace
}  // namespace simauv::optimize
