// Steady level flight: residuals vanish, and an open-loop run from trim stays on it.
#include "core/trim.h"

#include <gtest/gtest.h>

#include "core/powering.h"
#include "core/simulator.h"
#include "tests/core/test_vehicle.h"

namespace simauv {
namespace {

using I = StateIndex;

TEST(Trim, ResidualsVanishOverSpeedRange) {
  const Vehicle v = testing::MakeTestTorpedo(0.02);
  Environment env;
  for (double U : {0.5, 1.0, 1.5, 2.0, 2.5}) {
    TrimOptions o;
    o.stw_mps = U;
    const TrimResult r = SolveTrim(v, env, o);
    ASSERT_TRUE(r.converged) << U << ": " << r.message;
    const StateVector<double> xd = StateDerivative<double>(v, env, r.state, r.command);
    EXPECT_LT(xd.segment<6>(I::kU).norm(), 1e-8) << "speed " << U;
    // Level: no vertical velocity over ground; speed through water as asked.
    EXPECT_NEAR(xd(I::kDown), 0.0, 1e-9);
    EXPECT_NEAR(r.state.segment<3>(I::kU).norm(), U, 1e-9);
    // Steady thrust balances resistance: (1 - t) T = drag.
    EXPECT_NEAR(r.drag_N, (1 - v.propulsion.thrust_deduction) * r.thrust_N, 1e-9);
  }
}

TEST(Trim, PropellerSpeedGrowsWithSpeedAtNearlyConstantAdvanceRatio) {
  const Vehicle v = testing::MakeTestTorpedo(0.02);
  Environment env;
  TrimOptions a, b;
  a.stw_mps = 1.0;
  b.stw_mps = 2.0;
  const TrimResult ra = SolveTrim(v, env, a), rb = SolveTrim(v, env, b);
  EXPECT_GT(rb.rpm, ra.rpm);
  // Resistance ~ U^2 (quadratic drag dominates) so J is almost the same at both speeds.
  EXPECT_NEAR(ra.advance_ratio, rb.advance_ratio, 0.02);
}

// The quick axial powering model (optimiser) and the full trim agree when trim angles are
// small: same resistance law, same propeller and power chain.
TEST(Trim, QuickPoweringModelAgreesWithFullTrim) {
  const Vehicle v = testing::MakeTestTorpedo(0.02);
  Environment env;
  TrimOptions o;
  o.stw_mps = 1.8;
  const TrimResult r = SolveTrim(v, env, o);
  double n = 0, p = 0;
  ASSERT_TRUE(SteadyPropellerSpeed(v, env, 1.8, &n, &p));
  EXPECT_NEAR(n * 60, r.rpm, 0.01 * r.rpm);
  EXPECT_NEAR(p, r.electrical_power_W, 0.02 * r.electrical_power_W);
}

// From the trim point with trim commands held, 600 s of open-loop flight stays on it.
TEST(Trim, OpenLoopRunFromTrimStaysOnIt) {
  const Vehicle v = testing::MakeTestTorpedo(0.02);
  Environment env;
  TrimOptions o;
  o.stw_mps = 1.5;
  const TrimResult r = SolveTrim(v, env, o);
  ASSERT_TRUE(r.converged);
  PilotSchedule s{{0.0}, {r.command}};
  const SimulationResult sim = SimulatePilot(v, env, r.state, s, 600.0, 10.0);
  ASSERT_TRUE(sim.ok) << sim.message;
  const StateVector<double>& xf = sim.samples.back().x;
  EXPECT_NEAR(xf(I::kU), r.state(I::kU), 1e-5);
  EXPECT_NEAR(xf(I::kW), r.state(I::kW), 1e-5);
  EXPECT_NEAR(xf(I::kDown), r.state(I::kDown), 0.01);  // 1 cm after 900 m
  EXPECT_NEAR(xf(I::kPropN), r.state(I::kPropN), 1e-6);
  const Eigen::Vector3d e0 =
      EulerFromQuaternion<double>(r.state(9), r.state(10), r.state(11), r.state(12));
  const Eigen::Vector3d ef = EulerFromQuaternion<double>(xf(9), xf(10), xf(11), xf(12));
  EXPECT_NEAR(ef(0), e0(0), 1e-5);
  EXPECT_NEAR(ef(1), e0(1), 1e-5);
  // Energy drawn equals the integral of electrical power (constant here).
  EXPECT_NEAR(xf(I::kEnergy), 600.0 * r.electrical_power_W, 1e-4 * 600.0 * r.electrical_power_W);
}

TEST(Trim, InvalidOptionsThrow) {
  const Vehicle v = testing::MakeTestTorpedo(0.02);
  TrimOptions o;
  o.stw_mps = -1;
  EXPECT_THROW(SolveTrim(v, Environment{}, o), std::invalid_argument);
}

}  // namespace
}  // namespace simauv
