// Re-planning part-way: from the state the first plan reaches, the rest of it is the new plan.
#include <gtest/gtest.h>

#include <cmath>

#include "optimize/speed_optimizer.h"
#include "tests/core/test_vehicle.h"

namespace simauv::optimize {
namespace {

SpeedProblem ThreeLegs(Objective objective) {
  SpeedProblem p;
  p.objective = objective;
  p.stw_min_mps = 0.3;
  p.stw_max_mps = 2.6;
  p.battery.capacity_J = 8e3 * 3600;
  p.battery.initial_soc = 0.95;
  p.battery.reserve_fraction = 0.05;
  const double along[3] = {-0.2, 0.3, 0.0};
  const double length[3] = {30e3, 50e3, 40e3};
  for (int i = 0; i < 3; ++i) {
    Leg leg;
    leg.length_m = length[i];
    leg.current_along_mps = along[i];
    leg.hotel_W = 100 + 50 * i;
    p.legs.push_back(leg);
  }
  if (objective == Objective::kMaxRange) p.legs.back().open = true;
  return p;
}

// Time and SOC of the schedule at route distance d (linear between rows).
void StateAt(const Schedule& s, double d, double* t, double* soc) {
  for (std::size_t i = 0; i + 1 < s.nodes.size(); ++i) {
    const ScheduleNode& a = s.nodes[i];
    const ScheduleNode& b = s.nodes[i + 1];
    if (a.midpoint || d < a.distance_m || d > b.distance_m || !(b.distance_m > a.distance_m)) continue;
    const double u = (d - a.distance_m) / (b.distance_m - a.distance_m);
    *t = a.time_s + u * (b.time_s - a.time_s);
    *soc = a.soc + u * (b.soc - a.soc);
    return;
  }
  FAIL() << "distance " << d << " not in the schedule";
}

TEST(Replan, RestartingMidLegReproducesTheRestOfTheMaxRangePlan) {
  const Vehicle v = testing::MakeTestTorpedo();
  OptimizeOptions o;
  o.collocation.nodes = 120;
  o.collocation.scheme = Scheme::kTrapezoidal;  // linear between rows: StateAt is exact
  const SpeedProblem p = ThreeLegs(Objective::kMaxRange);
  const Schedule full = OptimizeSpeedSchedule(v, p, o);
  ASSERT_EQ(full.status, PlanStatus::kOptimal) << full.message;
  SpeedProblem again = p;
  again.start.distance_m = 55e3;  // half-way along leg 2
  StateAt(full, again.start.distance_m, &again.start.time_s, &again.start.soc);
  const Schedule rest = OptimizeSpeedSchedule(v, again, o);
  ASSERT_EQ(rest.status, PlanStatus::kOptimal) << rest.message;
  EXPECT_NEAR(rest.nodes.front().distance_m, 55e3, 1e-9);
  EXPECT_NEAR(rest.end_distance_m / full.end_distance_m, 1.0, 1e-6);
  EXPECT_NEAR(rest.nodes.back().time_s / full.nodes.back().time_s, 1.0, 1e-6);
  EXPECT_NEAR(rest.final_soc, full.final_soc, 1e-6);
  EXPECT_NEAR(rest.final_soc, 0.05, 1e-6);  // down to the reserve
  // The same speeds on the legs still ahead.
  EXPECT_NEAR(rest.nodes.front().stw_mps, full.nodes[full.nodes.size() / 2].stw_mps, 1e-4);
  EXPECT_NEAR(rest.nodes.back().stw_mps, full.nodes.back().stw_mps, 1e-4);
}

TEST(Replan, RestartingOnTheWayHomeFliesOnlyWhatIsLeft) {
  const Vehicle v = testing::MakeTestTorpedo();
  OptimizeOptions o;
  o.collocation.nodes = 80;
  SpeedProblem p = ThreeLegs(Objective::kRoundTrip);
  p.legs.resize(2);
  p.start.distance_m = 100e3;  // out 80 km, 20 km home along leg 2's return
  p.start.soc = 0.6;
  p.start.time_s = 20 * 3600;
  const Schedule s = OptimizeSpeedSchedule(v, p, o);
  ASSERT_EQ(s.status, PlanStatus::kOptimal) << s.message;
  EXPECT_NEAR(s.range_m, 60e3, 1e-6);
  EXPECT_NEAR(s.nodes.front().time_s, 20 * 3600, 1e-6);
  EXPECT_NEAR(s.nodes.front().soc, 0.6, 1e-12);
  for (const ScheduleNode& n : s.nodes) EXPECT_FALSE(n.outbound);
  // Home along leg 2 the current (+0.3 out) is against the vehicle: it flies faster there.
  EXPECT_GT(s.nodes.front().stw_mps, s.nodes.back().stw_mps);
}

TEST(Replan, AStartBeyondTheRouteIsRejected) {
  const Vehicle v = testing::MakeTestTorpedo();
  SpeedProblem p = ThreeLegs(Objective::kMinEnergy);
  p.start.distance_m = 130e3;
  EXPECT_THROW(OptimizeSpeedSchedule(v, p, OptimizeOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace simauv::optimize
