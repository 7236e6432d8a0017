// The plan's segment summaries: distance means by the trapezoidal rule, exact for a speed
// linear in distance; durations and energies as differences across each segment.
#include "optimize/plan.h"

#include <gtest/gtest.h>

namespace simauv::optimize {
namespace {

// Exact up to rounding: the trapezoidal rule integrates a linear function exactly.
constexpr double kRounding = 1e-12;

Schedule LinearSchedule() {
  // Segment 0: 0..10 km, stw 1.5 -> 2.5 m/s linear; segment 1: 10..30 km at 2 m/s; the
  // segment end row is duplicated, as the optimiser writes it.
  Schedule s;
  auto add = [&](int segment, double x_m, double stw, double t_s, double e_J) {
    ScheduleNode n;
    n.segment = n.leg = segment;
    n.outbound = segment == 0;
    n.distance_m = x_m;
    n.stw_mps = n.sog_mps = stw;
    n.rpm = 100 * stw;
    n.power_W = 1000 * stw;
    n.time_s = t_s;
    n.energy_J = e_J;
    s.nodes.push_back(n);
  };
  for (int k = 0; k <= 10; ++k) add(0, 1000.0 * k, 1.5 + 0.1 * k, 500.0 * k, 1e6 * k);
  for (int k = 0; k <= 4; ++k) add(1, 10e3 + 5000.0 * k, 2.0, 5000 + 2500.0 * k, 10e6 + 2e6 * k);
  return s;
}

TEST(Plan, SegmentMeansAreDistanceMeansAndTotalsAreDifferences) {
  const std::vector<SegmentSummary> g = SummarizeSegments(LinearSchedule());
  ASSERT_EQ(g.size(), 2u);
  EXPECT_NEAR(g[0].stw_mps, 2.0, kRounding);  // mean of a linear 1.5 -> 2.5
  EXPECT_NEAR(g[0].rpm, 200.0, 100 * kRounding);
  EXPECT_NEAR(g[0].power_W, 2000.0, 1000 * kRounding);
  EXPECT_DOUBLE_EQ(g[0].stw_min_mps, 1.5);
  EXPECT_NEAR(g[0].stw_max_mps, 2.5, kRounding);
  EXPECT_DOUBLE_EQ(g[0].from_m, 0);
  EXPECT_DOUBLE_EQ(g[0].to_m, 10e3);
  EXPECT_DOUBLE_EQ(g[0].duration_s, 5000);
  EXPECT_DOUBLE_EQ(g[0].energy_J, 10e6);
  EXPECT_TRUE(g[0].outbound);
  EXPECT_EQ(g[1].leg, 1);
  EXPECT_FALSE(g[1].outbound);
  EXPECT_NEAR(g[1].stw_mps, 2.0, kRounding);
  EXPECT_DOUBLE_EQ(g[1].duration_s, 10000);
  EXPECT_DOUBLE_EQ(g[1].energy_J, 8e6);
}

TEST(Plan, TheClosedLoopCheckNeedsTheControllerGains) {
  PlanOptions o;
  o.fly = FlightCheckChoice::kController;
  EXPECT_THROW(PlanSchedule(Vehicle{}, SpeedProblem{}, o), std::invalid_argument);
}

}  // namespace
}  // namespace simauv::optimize
