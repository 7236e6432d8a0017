// The chance-constrained schedule: the schedule's energy in a sampled world against the
// hotel load's share computed directly, and the backoff's answer keeping the reserve with the
// asked probability on samples it was not tuned on.
#include "endurance/chance_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "missions/problem_reader.h"
#include "missions/vehicle_reader.h"

namespace simauv::endurance {
namespace {

namespace fs = std::filesystem;

const fs::path kProblem = fs::path(SIMAUV_DATA_DIR).parent_path() / "missions" / "theseus" /
                          "problem_alert_round_trip_chance.yaml";

TEST(ChancePlan, ScheduleEnergyInAWorldAddsTheHotelLoadsShareAndIsTheScheduleNominally) {
  const SpeedProblemFile f = ReadSpeedProblem(kProblem);
  const Vehicle v = ReadVehicle(fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus");
  const optimize::PlanResult r = optimize::PlanSchedule(v, f.problem, {});
  const optimize::Schedule& s = r.schedule;
  ASSERT_FALSE(s.nodes.empty());
  const std::vector<double> zero(f.problem.legs.size(), 0.0);
  EXPECT_DOUBLE_EQ(ScheduleEnergyIn(s, v, 1.0, zero, zero), s.energy_J);
  // 10 % more hotel load costs 10 % of the hotel energy, hotel / eta_dist x the duration.
  const double hotel = v.power.hotel_W / v.power.distribution_efficiency;
  EXPECT_NEAR(ScheduleEnergyIn(s, v, 1.1, zero, zero) - s.energy_J, 0.1 * hotel * s.duration_s,
      0.005 * 0.1 * hotel * s.duration_s);
  // A cross current the vehicle cannot crab against leaves the route undone.
  std::vector<double> cross = zero;
  cross[0] = 5.0;
  EXPECT_TRUE(std::isinf(ScheduleEnergyIn(s, v, 1.0, zero, cross)));
}

TEST(ChancePlan, TheBackoffKeepsTheReserveWithTheAskedProbabilityOnIndependentSamples) {
  const SpeedProblemFile f = ReadSpeedProblem(kProblem);
  ASSERT_TRUE(f.chance.has_value());
  const Vehicle v = ReadVehicle(fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus");
  ChanceConstraint c = *f.chance;
  c.samples = 2000;
  const ChancePlanResult r = PlanWithChanceConstraint(v, f.problem, {}, c);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_TRUE(r.converged) << r.message;
  // Without the backoff the plan keeps the reserve less often than asked (else the test says nothing).
  ASSERT_GE(r.steps.size(), 2u);
  EXPECT_LT(r.steps.front().p_kept.value + 3 * r.steps.front().p_kept.error, c.probability);
  EXPECT_GT(r.backoff_J, 0);
  // The answer on the samples it was not tuned on: the asked level within 3 sampling errors
  // (plus the backoff's tolerance, 0.2 % of the budget, about 0.3 points of probability here).
  EXPECT_NEAR(r.p_kept_check.value, c.probability, 3 * r.p_kept_check.error + 0.005);
  // Holding more back costs time: the chance-constrained schedule is slower than the nominal one.
  const optimize::PlanResult nominal = optimize::PlanSchedule(v, f.problem, {});
  EXPECT_GT(r.plan.schedule.duration_s, nominal.schedule.duration_s);
}

}  // namespace
}  // namespace simauv::endurance
