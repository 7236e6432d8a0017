// The SLSQP problem's size, counted before the solve (optimize/nlopt_solver.h
// ReducedNloptSize), is the size the solve reports: what the CLI's step-time limit
// (missions/run_limits.h EstimateSlsqp) is computed from.
#include "optimize/nlopt_solver.h"

#include <gtest/gtest.h>

#include "optimize/planning_problem.h"
#include "optimize/speed_optimizer.h"
#include "tests/core/test_vehicle.h"

namespace simauv::optimize {
namespace {

SpeedProblem ThreeLegs(Objective objective) {
  SpeedProblem p;
  p.objective = objective;
  p.stw_min_mps = 0.3;
  p.stw_max_mps = 2.6;
  p.battery.capacity_J = 10e3 * 3600;
  p.battery.initial_soc = 1.0;
  p.battery.reserve_fraction = 0.1;
  for (double length : {40e3, 60e3, 30e3}) {
    Leg leg;
    leg.length_m = length;
    leg.hotel_W = 100;
    p.legs.push_back(leg);
  }
  return p;
}

void ExpectSizeAsSolved(const SpeedProblem& p, int pieces, int variables, int rows) {
  const Vehicle v = testing::MakeTestTorpedo();
  OptimizeOptions o;
  o.solver = SolverKind::kNlopt;
  o.nlopt.pieces_per_segment = pieces;
  const NloptSize size = ReducedNloptSize(BuildPlanningProblem(v, p), o.nlopt);
  EXPECT_EQ(size.variables, variables);
  EXPECT_EQ(size.constraints, rows);
  const Schedule s = OptimizeSpeedSchedule(v, p, o);
  ASSERT_TRUE(s.HasAnswer()) << s.message;
  EXPECT_EQ(s.solver.variables, size.variables);
  EXPECT_EQ(s.solver.constraints, size.constraints);
}

TEST(NloptSize, LeastEnergyWithAWindowAndATimeLimit) {
  SpeedProblem p = ThreeLegs(Objective::kMinEnergy);
  p.legs[1].arrive_by_s = 19 * 3600.0;
  p.time_limit_s = 40 * 3600.0;
  // 3 legs x 4 pieces; leg 2's window and the time limit (a least-energy plan has no budget
  // row: the energy is its goal, planning_problem.cc).
  ExpectSizeAsSolved(p, 4, 12, 2);
}

TEST(NloptSize, MaxRangeHasOnePieceAndTheLengthOnTheFreeLeg) {
  SpeedProblem p = ThreeLegs(Objective::kMaxRange);
  p.legs.back().length_m = 0;
  p.legs.back().open = true;
  // 2 fixed legs x 5 pieces, the free leg's one speed and its length; the energy budget.
  ExpectSizeAsSolved(p, 5, 12, 1);
}

}  // namespace
}  // namespace simauv::optimize
