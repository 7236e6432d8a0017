// Ipopt (collocation) and NLopt (piecewise-constant SLSQP) agree on multi-leg problems.
#include <gtest/gtest.h>

#include <cmath>

#include "optimize/speed_optimizer.h"
#include "tests/core/test_vehicle.h"

namespace simauv::optimize {
namespace {

// With piecewise-constant currents the optimum is one speed per leg (optimize/README.md §1),
// which both parametrisations represent exactly: they must agree to the solvers' tolerances.
constexpr double kSpeedAgreement = 1e-4;      // m/s
constexpr double kObjectiveAgreement = 1e-6;  // relative

SpeedProblem MultiLeg(Objective objective) {
  SpeedProblem p;
  p.objective = objective;
  p.stw_min_mps = 0.3;
  p.stw_max_mps = 2.6;
  p.battery.capacity_J = 10e3 * 3600;
  p.battery.initial_soc = 1.0;
  p.battery.reserve_fraction = 0.1;
  const double along[4] = {-0.3, 0.25, 0.0, -0.1};
  const double cross[4] = {0.0, 0.2, 0.0, 0.3};
  const double hotel[4] = {100, 250, 60, 100};
  const double length[4] = {40e3, 60e3, 30e3, 50e3};
  for (int i = 0; i < 4; ++i) {
    Leg leg;
    leg.length_m = length[i];
    leg.current_along_mps = along[i];
    leg.current_cross_mps = cross[i];
    leg.hotel_W = hotel[i];
    p.legs.push_back(leg);
  }
  if (objective == Objective::kMaxRange) {
    p.legs.back().length_m = 0;
    p.legs.back().open = true;
  }
  return p;
}

// Through-water speed of each segment (the schedule's first row in it).
std::vector<double> SegmentSpeeds(const Schedule& s) {
  std::vector<double> v;
  int seg = -1;
  for (const ScheduleNode& n : s.nodes)
    if (n.segment != seg) v.push_back(n.stw_mps), seg = n.segment;
  return v;
}

void ExpectAgree(const SpeedProblem& p) {
  const Vehicle v = testing::MakeTestTorpedo();
  OptimizeOptions ipopt;
  ipopt.collocation.nodes = 80;
  OptimizeOptions nlopt;
  nlopt.solver = SolverKind::kNlopt;
  const Schedule a = OptimizeSpeedSchedule(v, p, ipopt);
  const Schedule b = OptimizeSpeedSchedule(v, p, nlopt);
  ASSERT_EQ(a.status, PlanStatus::kOptimal) << a.message << a.infeasibility.message;
  ASSERT_TRUE(b.HasAnswer()) << b.message;
  const std::vector<double> va = SegmentSpeeds(a), vb = SegmentSpeeds(b);
  ASSERT_EQ(va.size(), vb.size());
  for (std::size_t i = 0; i < va.size(); ++i)
    EXPECT_NEAR(va[i], vb[i], kSpeedAgreement) << "segment " << i;
  EXPECT_NEAR(a.range_m / b.range_m, 1.0, kObjectiveAgreement);
  EXPECT_NEAR(a.energy_J / b.energy_J, 1.0, kObjectiveAgreement);
  EXPECT_NEAR(a.duration_s / b.duration_s, 1.0, kObjectiveAgreement);
  // Within a leg the collocation's speed is constant too.
  for (const ScheduleNode& n : a.nodes) EXPECT_NEAR(n.stw_mps, va[n.segment], kSpeedAgreement);
}

TEST(BackendAgreement, IpoptAndNloptAgreeOnMultiLegMaxRange) {
  ExpectAgree(MultiLeg(Objective::kMaxRange));
}

TEST(BackendAgreement, IpoptAndNloptAgreeOnMultiLegLeastEnergyWithWindows) {
  SpeedProblem p = MultiLeg(Objective::kMinEnergy);
  p.legs[1].arrive_by_s = 19 * 3600.0;  // binding: faster than the least-energy speeds
  p.time_limit_s = 40 * 3600.0;
  ExpectAgree(p);
}

TEST(BackendAgreement, IpoptAndNloptAgreeOnMultiLegLeastTime) {
  ExpectAgree(MultiLeg(Objective::kMinTime));
}

TEST(BackendAgreement, IpoptAndNloptAgreeOnARoundTrip) {
  SpeedProblem p = MultiLeg(Objective::kRoundTrip);
  p.legs.resize(2);
  p.battery.capacity_J = 15e3 * 3600;  // 200 km out and back needs 10.6 kWh
  ExpectAgree(p);
}

TEST(BackendAgreement, SchemesAgreeWhereTheCurrentVaries) {
  // A current profile along the leg: the optimum varies continuously; trapezoidal and
  // Hermite-Simpson converge to the same schedule, NLopt with many pieces close to it.
  const Vehicle v = testing::MakeTestTorpedo();
  SpeedProblem p = MultiLeg(Objective::kMinEnergy);
  p.legs.resize(1);
  p.legs[0].profile.distance_m = {0, 20e3, 40e3};
  p.legs[0].profile.along_mps = {0.3, -0.4, 0.3};
  p.legs[0].profile.cross_mps = {0, 0, 0};
  OptimizeOptions t, h, n;
  t.collocation.scheme = Scheme::kTrapezoidal;
  t.collocation.nodes = h.collocation.nodes = 400;
  n.solver = SolverKind::kNlopt;
  n.nlopt.pieces_per_segment = 40;
  const Schedule st = OptimizeSpeedSchedule(v, p, t), sh = OptimizeSpeedSchedule(v, p, h),
                 sn = OptimizeSpeedSchedule(v, p, n);
  ASSERT_TRUE(st.HasAnswer() && sh.HasAnswer() && sn.HasAnswer())
      << st.message << sh.message << sn.message;
  EXPECT_NEAR(st.energy_J / sh.energy_J, 1.0, 1e-5);
  EXPECT_NEAR(sn.energy_J / sh.energy_J, 1.0, 1e-4);
  // Faster where the current is against, slower where it is with.
  double v_head = 0, v_follow = 0;
  for (const ScheduleNode& n2 : sh.nodes) {
    if (std::abs(n2.distance_m - 20e3) < 200) v_head = n2.stw_mps;
    if (n2.distance_m < 200) v_follow = n2.stw_mps;
  }
  EXPECT_GT(v_head, v_follow + 0.1);
  // Hermite-Simpson's re-integration defect is far below the trapezoid's (4th vs 2nd order).
  EXPECT_LT(sh.defect.max_energy_defect_J, 0.1 * st.defect.max_energy_defect_J);
}

}  // namespace
}  // namespace simauv::optimize
