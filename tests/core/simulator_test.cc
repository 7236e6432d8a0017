// The CVODE integrator against an independent fixed-step RK4 of the same right-hand side.
// The integrator keeps the mass model (mass matrix factors) while the tank fills and the
// payload stay the same, and forms its Newton matrix with its own dense operations; the RK4
// here calls the plain StateDerivative, which rebuilds the mass model at every call, so a
// stale mass model or a wrong Newton matrix would show as a different trajectory.
#include "core/simulator.h"

#include <gtest/gtest.h>

#include "tests/core/test_vehicle.h"

namespace simauv {
namespace {

using I = StateIndex;

StateVector<double> Rk4(const Vehicle& v, const Environment& env, StateVector<double> x,
    const ActuatorCommand& cmd, double t0, double t1, double h) {
  const long n = std::lround((t1 - t0) / h);
  for (long k = 0; k < n; ++k) {
    const StateVector<double> k1 = StateDerivative<double>(v, env, x, cmd);
    const StateVector<double> k2 = StateDerivative<double>(v, env, x + 0.5 * h * k1, cmd);
    const StateVector<double> k3 = StateDerivative<double>(v, env, x + 0.5 * h * k2, cmd);
    const StateVector<double> k4 = StateDerivative<double>(v, env, x + h * k3, cmd);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

// 20 s from 2 m/s with the fore tank filling at its pump rate (the mass model changes at
// every call), a 3 deg plane step, and a 5 kg payload taken aboard at 10 s (a jump of the
// payload key of the mass model).  Commands change at 0.5 s ticks, as the control computer's.
TEST(Integrator, MatchesRk4WhileTanksFillAndThePayloadChanges) {
  const Vehicle v = testing::MakeTestTorpedo();
  const Environment env;
  StateVector<double> x0 = InitialState(v, 30.0, 2.0, 300.0);
  x0(I::kFore) = 1.0;
  x0(I::kAft) = 1.0;
  ActuatorCommand cmd;
  cmd.rpm = 300;
  cmd.fore_fill_kg = 8.0;  // (8 - 1) / 10 s = 0.7 kg/s wanted: held at the 0.1 kg/s pump rate
  cmd.aft_fill_kg = 1.0;
  cmd.payload_kg = 0.0;
  IntegratorOptions opt;
  opt.relative_tolerance = 1e-8;
  opt.abs_tol_velocity = 1e-8;
  opt.abs_tol_position = 1e-6;
  opt.abs_tol_quaternion = 1e-10;
  opt.abs_tol_actuator = 1e-8;
  opt.abs_tol_tank = 1e-8;
  opt.abs_tol_energy = 1e-3;
  Integrator integ(v, env, opt);
  integ.Reset(0.0, x0);
  StateVector<double> x_rk = x0;
  const double tick = 0.5;
  for (int k = 0; k < 40; ++k) {
    const double t0 = k * tick, t1 = (k + 1) * tick;
    cmd.payload_kg = t0 >= 10.0 ? 5.0 : 0.0;
    cmd.plane_rad[0] = t0 >= 2.0 ? 3.0 * M_PI / 180 : 0.0;
    integ.SetCommand(cmd);
    const AdvanceResult r = integ.AdvanceTo(t1);
    ASSERT_TRUE(r.ok) << r.message;
    x_rk = Rk4(v, env, x_rk, cmd, t0, t1, 1e-3);
  }
  const StateVector<double>& x = integ.state();
  EXPECT_NEAR(x(I::kFore), 3.0, 1e-6);  // 1 kg + 20 s x 0.1 kg/s: the pump-rate limit
  EXPECT_NEAR(x(I::kFore), x_rk(I::kFore), 1e-6);
  for (int i : {I::kU, I::kV, I::kW, I::kP, I::kQ, I::kR}) EXPECT_NEAR(x(i), x_rk(i), 1e-5) << i;
  for (int i : {I::kNorth, I::kEast, I::kDown}) EXPECT_NEAR(x(i), x_rk(i), 1e-4) << i;
  EXPECT_NEAR(x(I::kEnergy), x_rk(I::kEnergy), 1e-5 * std::abs(x_rk(I::kEnergy)));
  // The payload is felt: the same RK4 run without it ends measurably elsewhere, so the
  // agreement above is not between two runs that both ignore the payload change.
  StateVector<double> x_light = x0;
  cmd.payload_kg = 0.0;
  for (int k = 0; k < 40; ++k) {
    cmd.plane_rad[0] = k * tick >= 2.0 ? 3.0 * M_PI / 180 : 0.0;
    x_light = Rk4(v, env, x_light, cmd, k * tick, (k + 1) * tick, 1e-3);
  }
  EXPECT_GT(std::abs(x_light(I::kDown) - x_rk(I::kDown)), 1e-3);
}

}  // namespace
}  // namespace simauv
