// The collocation's Jet Jacobian and second-order Hessian against finite differences.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

#include "optimize/collocation.h"
#include "optimize/constant_speed.h"
#include "optimize/ipopt_solver.h"
#include "optimize/planning_problem.h"
#include "optimize/steady_point.h"
#include "tests/core/test_vehicle.h"

namespace simauv::optimize {
namespace {

// Central differences with step h ~ 1e-6 on O(1) scaled variables: truncation ~1e-12, roundoff
// ~1e-10 of the row's size; 1e-6 relative (with an absolute floor) leaves a wide margin.
constexpr double kStep = 1e-6;
constexpr double kRelTolerance = 1e-6;
constexpr double kAbsTolerance = 1e-6;

struct Case {
  const char* name;
  Scheme scheme;
  BatteryModel battery;
  bool max_range;
  bool profile;
  MotorLimit motor;
};

PlanningProblem MakePlan(const Vehicle& v, const Case& c) {
  SpeedProblem p;
  p.objective = c.max_range ? Objective::kMaxRange : Objective::kMinTime;
  p.stw_min_mps = 0.3;
  p.stw_max_mps = 3.5;  // beyond the motor's top speed: the rows or the bound matter
  p.battery.capacity_J = 5e3 * 3600;
  p.battery.model = c.battery;
  p.battery.peukert_exponent = 1.15;
  p.battery.reference_power_W = 200;
  p.battery.open_circuit_V = 48;
  p.battery.resistance_ohm = 0.3;
  Leg a;
  a.length_m = 20e3;
  a.current_along_mps = -0.2;
  a.current_cross_mps = 0.3;
  if (c.profile) {
    a.profile.distance_m = {0, 8e3, 20e3};
    a.profile.along_mps = {-0.2, 0.3, -0.1};
    a.profile.cross_mps = {0.1, 0.0, 0.2};
  }
  Leg b;
  b.length_m = 15e3;
  b.hotel_W = 200;
  b.current_along_mps = 0.2;
  b.open = c.max_range;
  if (b.open) b.length_m = 0;
  b.arrive_by_s = c.max_range ? kInf : 30 * 3600.0;
  p.legs = {a, b};
  return BuildPlanningProblem(v, p);
}

// A point off the guess (so no derivative is accidentally symmetric), inside the bounds.
std::vector<double> Perturbed(const CollocationProblem& nlp, unsigned seed) {
  const int n = nlp.NumVariables(), m = nlp.NumConstraints();
  std::vector<double> x(n), xl(n), xu(n), gl(m), gu(m);
  nlp.InitialPoint(x.data());
  nlp.Bounds(xl.data(), xu.data(), gl.data(), gu.data());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  for (int i = 0; i < n; ++i) {
    x[i] *= 1 + u(rng);
    x[i] += 0.1 * u(rng);
    const double lo = std::isfinite(xl[i]) ? xl[i] + 1e-4 : -1e300,
                 hi = std::isfinite(xu[i]) ? xu[i] - 1e-4 : 1e300;
    if (lo <= hi) x[i] = std::clamp(x[i], lo, hi);
  }
  return x;
}

Eigen::MatrixXd DenseJacobian(const CollocationProblem& nlp, const std::vector<double>& x) {
  const int nnz = nlp.JacobianNonzeros();
  std::vector<int> r(nnz), c(nnz);
  std::vector<double> val(nnz);
  nlp.JacobianStructure(r.data(), c.data());
  EXPECT_TRUE(nlp.JacobianValues(x.data(), val.data()));
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(nlp.NumConstraints(), nlp.NumVariables());
  for (int e = 0; e < nnz; ++e) J(r[e], c[e]) += val[e];
  return J;
}

class CollocationDerivatives : public ::testing::TestWithParam<Case> {};

TEST_P(CollocationDerivatives, JacobianMatchesCentralDifferences) {
  const Vehicle v = testing::MakeTestTorpedo();
  const PlanningProblem plan = MakePlan(v, GetParam());
  const SteadyModel steady(v, plan.env);
  CollocationOptions o;
  o.nodes = 16;
  o.scheme = GetParam().scheme;
  o.motor_limit = GetParam().motor;
  CollocationGuess g;
  g.stw_mps.assign(plan.segments.size(), 1.2);
  g.free_length_m = 30e3;
  const CollocationProblem nlp(plan, o, g);
  const std::vector<double> x = Perturbed(nlp, 7);
  const Eigen::MatrixXd J = DenseJacobian(nlp, x);
  const int n = nlp.NumVariables(), m = nlp.NumConstraints();
  std::vector<double> xp = x, gp(m), gm(m);
  int checked = 0;
  for (int j = 0; j < n; ++j) {
    const double h = kStep * std::max(1.0, std::abs(x[j]));
    xp[j] = x[j] + h;
    ASSERT_TRUE(nlp.Constraints(xp.data(), gp.data()));
    xp[j] = x[j] - h;
    ASSERT_TRUE(nlp.Constraints(xp.data(), gm.data()));
    xp[j] = x[j];
    for (int i = 0; i < m; ++i) {
      const double fd = (gp[i] - gm[i]) / (2 * h);
      ASSERT_NEAR(J(i, j), fd, kAbsTolerance + kRelTolerance * std::abs(fd))
          << "row " << i << " column " << j;
      checked += fd != 0.0;
    }
  }
  EXPECT_GT(checked, 2 * n);  // the check saw the nonzeros
}

TEST_P(CollocationDerivatives, HessianMatchesDifferencesOfTheJacobian) {
  const Vehicle v = testing::MakeTestTorpedo();
  const PlanningProblem plan = MakePlan(v, GetParam());
  CollocationOptions o;
  o.nodes = 12;
  o.scheme = GetParam().scheme;
  o.motor_limit = GetParam().motor;
  CollocationGuess g;
  g.stw_mps.assign(plan.segments.size(), 1.2);
  g.free_length_m = 30e3;
  const CollocationProblem nlp(plan, o, g);
  const std::vector<double> x = Perturbed(nlp, 11);
  const int n = nlp.NumVariables(), m = nlp.NumConstraints();
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  Eigen::VectorXd lambda(m);
  for (int i = 0; i < m; ++i) lambda(i) = normal(rng);
  // Exact: the lower-triangle triplets, summed and mirrored.
  const int nnz = nlp.HessianNonzeros();
  std::vector<int> r(nnz), c(nnz);
  std::vector<double> val(nnz);
  nlp.HessianStructure(r.data(), c.data());
  ASSERT_TRUE(nlp.HessianValues(x.data(), 1.0, lambda.data(), val.data()));
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  for (int e = 0; e < nnz; ++e) {
    ASSERT_GE(r[e], c[e]) << "entry " << e << " is above the diagonal";
    H(r[e], c[e]) += val[e];
    if (r[e] != c[e]) H(c[e], r[e]) += val[e];
  }
  // Differences of the Lagrangian gradient lambda' J (the objective is linear).
  std::vector<double> xp = x;
  for (int j = 0; j < n; ++j) {
    const double h = kStep * std::max(1.0, std::abs(x[j]));
    xp[j] = x[j] + h;
    const Eigen::VectorXd gp = DenseJacobian(nlp, xp).transpose() * lambda;
    xp[j] = x[j] - h;
    const Eigen::VectorXd gm = DenseJacobian(nlp, xp).transpose() * lambda;
    xp[j] = x[j];
    const Eigen::VectorXd fd = (gp - gm) / (2 * h);
    for (int i = 0; i < n; ++i)
      ASSERT_NEAR(H(i, j), fd(i), 1e-5 + 1e-5 * std::abs(fd(i))) << "entry (" << i << ", " << j << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, CollocationDerivatives,
    ::testing::Values(Case{"TrapezoidalIdeal", Scheme::kTrapezoidal, BatteryModel::kIdeal, false, false,
                          MotorLimit::kRows},
        Case{"HermiteSimpsonIdeal", Scheme::kHermiteSimpson, BatteryModel::kIdeal, false, true,
            MotorLimit::kRows},
        Case{"TrapezoidalFreeEndPeukert", Scheme::kTrapezoidal, BatteryModel::kPeukert, true, true,
            MotorLimit::kSpeedBound},
        Case{"HermiteSimpsonFreeEndOcv", Scheme::kHermiteSimpson, BatteryModel::kOcvResistance, true,
            false, MotorLimit::kRows}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

TEST(CollocationMotorLimit, RowsAndSpeedBoundGiveTheSameFastestSchedule) {
  // Least time with energy to spare: the motor's torque-speed limit (core MotorTorqueAvailable:
  // the taper to the top speed) binds; as four rows or as the equivalent speed bound.
  const Vehicle v = testing::MakeTestTorpedo();
  SpeedProblem p;
  p.objective = Objective::kMinTime;
  p.stw_max_mps = 3.5;
  p.battery.capacity_J = 50e3 * 3600;
  Leg leg;
  leg.length_m = 20e3;
  leg.current_along_mps = -0.2;
  p.legs = {leg};
  const PlanningProblem plan = BuildPlanningProblem(v, p);
  const SteadyModel steady(v, plan.env);
  const double v_top = steady.TopSpeed(0.3, 3.5, 0.0, kInf);
  std::vector<double> speeds;
  for (MotorLimit motor : {MotorLimit::kRows, MotorLimit::kSpeedBound}) {
    CollocationOptions o;
    o.nodes = 30;
    o.motor_limit = motor;
    CollocationGuess g;
    g.stw_mps = {1.5};
    const CollocationProblem nlp(plan, o, g);
    EXPECT_EQ(nlp.NumMotorLimitPoints() > 0, motor == MotorLimit::kRows);
    // The speed bound's multiplier is small in a least-time problem, so Ipopt's default 1e-8
    // leaves the barrier's distance from it near 1e-6 m/s; the claim is the models' agreement.
    IpoptSettings tight;
    tight.tol = 1e-11;
    const IpoptOutcome r = SolveIpopt(nlp, tight);
    ASSERT_EQ(r.status, PlanStatus::kOptimal) << r.message;
    Schedule s;
    nlp.Extract(r.x.data(), &s);
    speeds.push_back(s.nodes.front().stw_mps);
    const SteadyPoint sp = steady.At(s.nodes.front().stw_mps);
    EXPECT_NEAR(sp.motor_torque_Nm, sp.torque_available_Nm, 1e-3 * sp.torque_available_Nm);
  }
  EXPECT_NEAR(speeds[0], speeds[1], 1e-6);
  EXPECT_NEAR(speeds[0], v_top, 1e-6);
}

}  // namespace
}  // namespace simauv::optimize
