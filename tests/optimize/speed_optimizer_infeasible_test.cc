// An infeasible request is an answer: what it needs, what there is, the farthest it can go.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "optimize/speed_optimizer.h"
#include "tests/core/test_vehicle.h"
#include "tests/optimize/trim_oracle.h"

namespace simauv::optimize {
namespace {

constexpr double kHotel_W = 100;

double CorePower(const Vehicle& v, double V) { return testing::TrimmedBatteryPower(v, V, kHotel_W); }

SpeedProblem Route(Objective objective, double capacity_kWh, std::vector<double> lengths_km) {
  SpeedProblem p;
  p.objective = objective;
  p.stw_min_mps = 0.3;
  p.stw_max_mps = 2.6;
  p.battery.capacity_J = capacity_kWh * 3.6e6;
  p.battery.initial_soc = 1.0;
  for (double L : lengths_km) {
    Leg leg;
    leg.length_m = L * 1e3;
    leg.hotel_W = kHotel_W;
    p.legs.push_back(leg);
  }
  return p;
}

OptimizeOptions Options(SolverKind solver = SolverKind::kIpopt) {
  OptimizeOptions o;
  o.solver = solver;
  o.collocation.nodes = 40;
  return o;
}

TEST(Infeasible, EnergyShortfallGivesNeedAvailableAndFarthest) {
  const Vehicle v = testing::MakeTestTorpedo();
  const Schedule s = OptimizeSpeedSchedule(v, Route(Objective::kMinEnergy, 2.0, {100}), Options());
  ASSERT_EQ(s.status, PlanStatus::kInfeasible);
  const Infeasibility& f = s.infeasibility;
  EXPECT_EQ(f.reason, "energy");
  // The oracle: the least energy per metre at the best speed, and how far 2 kWh goes there.
  const double v_star =
      testing::GoldenSectionMinimum([&](double V) { return CorePower(v, V) / V; }, 0.3, 2.6);
  const double per_m = CorePower(v, v_star) / v_star;
  EXPECT_NEAR(f.needed_J / (100e3 * per_m), 1.0, 1e-6);
  EXPECT_NEAR(f.available_J, 2.0 * 3.6e6, 1e-6);
  EXPECT_NEAR(f.farthest_m / (2.0 * 3.6e6 / per_m), 1.0, 1e-4);
  EXPECT_NEAR(f.farthest_stw_mps, v_star, 1e-3);
  EXPECT_NE(f.message.find("the route needs 3.42 kWh, the battery gives 2 kWh above its reserve; the "
                           "farthest it can go is 58.5 km, at a mean 1.24 m/s through the water"),
      std::string::npos)
      << f.message;
  EXPECT_EQ(s.message, f.message);
  // The rows are the plan to the farthest point, to fly instead.
  ASSERT_FALSE(s.nodes.empty());
  EXPECT_NEAR(s.nodes.back().distance_m, f.farthest_m, 1e-6);
  EXPECT_NEAR(s.nodes.back().energy_J, f.available_J, 1e-6 * f.available_J);
}

TEST(Infeasible, LeastTimeBeyondTheBatteryIsTheSameAnswer) {
  const Vehicle v = testing::MakeTestTorpedo();
  const Schedule s = OptimizeSpeedSchedule(v, Route(Objective::kMinTime, 2.0, {60, 40}), Options());
  ASSERT_EQ(s.status, PlanStatus::kInfeasible);
  EXPECT_EQ(s.infeasibility.reason, "energy");
  EXPECT_NEAR(s.infeasibility.farthest_m, 58.5e3, 0.1e3);
}

TEST(Infeasible, AHeadCurrentTheVehicleCannotStemStopsAtThatLeg) {
  const Vehicle v = testing::MakeTestTorpedo();
  SpeedProblem p = Route(Objective::kMinEnergy, 10.0, {20, 20});
  p.legs[1].current_along_mps = -3.0;  // the test torpedo's top speed is about 2.75 m/s
  const Schedule s = OptimizeSpeedSchedule(v, p, Options());
  ASSERT_EQ(s.status, PlanStatus::kInfeasible);
  EXPECT_EQ(s.infeasibility.reason, "current");
  EXPECT_NE(s.infeasibility.message.find("leg 2"), std::string::npos) << s.infeasibility.message;
  EXPECT_NEAR(s.infeasibility.farthest_m, 20e3, 1.0);  // the battery covers leg 1
}

TEST(Infeasible, AnArrivalWindowNoSpeedCanMeet) {
  const Vehicle v = testing::MakeTestTorpedo();
  SpeedProblem p = Route(Objective::kMinEnergy, 10.0, {20, 20});
  p.legs[0].arrive_by_s = 1.0 * 3600;  // 20 km in an hour needs 5.6 m/s
  const Schedule s = OptimizeSpeedSchedule(v, p, Options());
  ASSERT_EQ(s.status, PlanStatus::kInfeasible);
  EXPECT_EQ(s.infeasibility.reason, "window");
  EXPECT_NE(s.infeasibility.message.find("leg 1 cannot be reached by 1.00 h"), std::string::npos)
      << s.infeasibility.message;
}

TEST(Infeasible, RoundTripGivesTheFarthestTurnAroundPointOnBothBackEnds) {
  const Vehicle v = testing::MakeTestTorpedo();
  SpeedProblem p = Route(Objective::kRoundTrip, 3.0, {40, 60});
  p.legs[1].current_along_mps = 0.2;  // with the vehicle out, against it home
  const Schedule a = OptimizeSpeedSchedule(v, p, Options());
  const Schedule b = OptimizeSpeedSchedule(v, p, Options(SolverKind::kNlopt));
  ASSERT_EQ(a.status, PlanStatus::kInfeasible);
  ASSERT_EQ(b.status, PlanStatus::kInfeasible);
  EXPECT_GT(a.infeasibility.farthest_m, 40e3);  // into leg 2
  EXPECT_LT(a.infeasibility.farthest_m, 100e3);
  EXPECT_NEAR(a.infeasibility.farthest_m / b.infeasibility.farthest_m, 1.0, 1e-5);
  EXPECT_NEAR(a.infeasibility.needed_J / b.infeasibility.needed_J, 1.0, 1e-6);
  EXPECT_NE(a.infeasibility.message.find("turn-around point"), std::string::npos)
      << a.infeasibility.message;
}

TEST(Infeasible, ABatteryAtItsReserveHasNothingToGive) {
  const Vehicle v = testing::MakeTestTorpedo();
  SpeedProblem p = Route(Objective::kMaxRange, 10.0, {20});
  p.legs[0].open = true;
  p.battery.reserve_fraction = 0.2;
  p.start.soc = 0.15;
  const Schedule s = OptimizeSpeedSchedule(v, p, Options());
  ASSERT_EQ(s.status, PlanStatus::kInfeasible);
  EXPECT_EQ(s.infeasibility.reason, "energy");
  EXPECT_NE(s.message.find("reserve"), std::string::npos) << s.message;
}

TEST(Infeasible, AMaxRangeThatCoversTheWholeRouteSaysSo) {
  const Vehicle v = testing::MakeTestTorpedo();
  const Schedule s = OptimizeSpeedSchedule(v, Route(Objective::kMaxRange, 10.0, {30, 20}), Options());
  ASSERT_EQ(s.status, PlanStatus::kOptimal) << s.message;
  EXPECT_NEAR(s.range_m, 50e3, 1e-6);
  ASSERT_FALSE(s.notes.empty());
  EXPECT_NE(s.notes.front().find("covers the whole route"), std::string::npos) << s.notes.front();
}

}  // namespace
}  // namespace simauv::optimize
