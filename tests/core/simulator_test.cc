// The CVODE integrator against an independent fixed-step RK4 of the same right-hand side.
// The integrator keeps the mass model (mass matrix factors) while the tank fills and the
// payload stay the same, and forms its Newton matrix with its own dense operations; the RK4
// here calls the plain StateDerivative, which rebuilds the mass model at every call, so a
// stale mass model or a wrong Newton matrix would show as a different trajectory.
#include "core/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/hydroplanes.h"
#include "core/mission.h"
#include "missions/control_reader.h"
#include "missions/mission_reader.h"
#include "missions/vehicle_reader.h"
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

// A fast fin (REMUS 100's: 15 rad/s, zeta 0.8, 30 deg/s) under a command that flips by 4
// deg at every 0.1 s tick, so each tick starts a new 0.08 s transient: the deflection CVODE
// integrates with the whole vehicle against a fixed-step RK4 (h = 0.1 ms) of the fin's own
// equation (PlaneAcceleration; the fin's motion does not depend on the flow), at the default
// actuator tolerance and at the REMUS bench manoeuvre's 1e-2.  CVODE holds each step's local
// error to about the tolerance and a transient takes several steps: the bound is five times
// the tolerance (measured: 3.0e-4 rad at 1e-4, 3.0e-3 rad at 1e-2), and the loose run's error
// is the larger, or the tolerance would not be what is felt.
TEST(Integrator, FastFinMatchesRk4OfItsOwnEquationAtEachActuatorTolerance) {
  Vehicle v = testing::MakeTestTorpedo();
  for (PlaneT<double>& p : v.planes) {
    p.natural_frequency_radps = 15;
    p.damping_ratio = 0.8;
    p.max_rate_radps = 30 * M_PI / 180;
  }
  const Environment env;
  const StateVector<double> x0 = InitialState(v, 30.0, 2.0, 300.0);
  const double tick = 0.1, h = 1e-4, step_rad = 4 * M_PI / 180;
  double worst[2] = {0, 0};
  const double tols[2] = {IntegratorOptions{}.abs_tol_actuator, 1e-2};
  for (int run = 0; run < 2; ++run) {
    IntegratorOptions opt;
    opt.abs_tol_actuator = tols[run];
    Integrator integ(v, env, opt);
    integ.Reset(0.0, x0);
    ActuatorCommand cmd;
    cmd.rpm = 300;
    double d = 0, dd = 0;  // the RK4 fin
    for (int k = 0; k < 30; ++k) {
      cmd.plane_rad[0] = (k % 2 == 0 ? 0.5 : -0.5) * step_rad;
      integ.SetCommand(cmd);
      ASSERT_TRUE(integ.AdvanceTo((k + 1) * tick).ok);
      for (int i = 0; i < std::lround(tick / h); ++i) {
        auto f = [&](double a, double b) {
          return PlaneAcceleration<double>(v.planes[0], cmd.plane_rad[0], a, b);
        };
        const double k1d = dd, k1v = f(d, dd);
        const double k2d = dd + 0.5 * h * k1v, k2v = f(d + 0.5 * h * k1d, k2d);
        const double k3d = dd + 0.5 * h * k2v, k3v = f(d + 0.5 * h * k2d, k3d);
        const double k4d = dd + h * k3v, k4v = f(d + h * k3d, k4d);
        d += h / 6 * (k1d + 2 * k2d + 2 * k3d + k4d);
        dd += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      }
      worst[run] = std::max(worst[run], std::abs(integ.state()(I::kDelta) - d));
    }
    EXPECT_LT(worst[run], 5 * tols[run]) << "actuator tolerance " << tols[run];
  }
  EXPECT_GT(worst[1], worst[0]);
}

// The REMUS 100 bench manoeuvre's integrator block (actuator tolerance 1e-2) against a tight
// reference run (relative 1e-9; the actuator's 1e-7 is as tight as the shaft's torque-limit
// kink lets CVODE go) over its first 200 s (a 10 m depth step at 100 s): the looser
// tolerance moves the track by under 1 cm and the energy by under 2e-5 of itself (bench/
// README.md has the 1000 s figures: 3.5 mm and 5.6e-6).
TEST(Integrator, LooseActuatorToleranceKeepsTheRemusTrackAndEnergy) {
  MissionFile mf =
      ReadMission(std::string(SIMAUV_DATA_DIR) + "/../bench/missions/remus100_depth_heading_1000s.yaml");
  mf.spec.stop.max_time_s = 200;
  const Vehicle v = ReadVehicle(mf.vehicle_folder);
  ControllerGains gains = ReadControllerGains(mf.vehicle_folder, v);
  mf.controller.ApplyTo(&gains);
  ASSERT_EQ(mf.integrator.abs_tol_actuator, 1e-2) << "the bench mission's integrator block";
  IntegratorOptions tight;
  tight.relative_tolerance = 1e-9;
  tight.abs_tol_velocity = 1e-9;
  tight.abs_tol_position = 1e-8;
  tight.abs_tol_quaternion = 1e-11;
  tight.abs_tol_actuator = 1e-7;
  tight.abs_tol_tank = 1e-8;
  tight.abs_tol_energy = 1e-4;
  const MissionResult ref = RunMission(v, gains, mf.spec, tight);
  const MissionResult loose = RunMission(v, gains, mf.spec, mf.integrator);
  ASSERT_TRUE(ref.ok) << ref.message;
  ASSERT_TRUE(loose.ok) << loose.message;
  ASSERT_EQ(ref.samples.size(), loose.samples.size());
  double worst_m = 0;
  for (std::size_t k = 0; k < ref.samples.size(); ++k)
    worst_m = std::max(worst_m,
        (ref.samples[k].x.segment<3>(I::kNorth) - loose.samples[k].x.segment<3>(I::kNorth)).norm());
  EXPECT_LT(worst_m, 0.01);
  const double e_ref = ref.samples.back().x(I::kEnergy), e = loose.samples.back().x(I::kEnergy);
  EXPECT_LT(std::abs(e - e_ref), 2e-5 * e_ref);
  EXPECT_GT(ref.samples.back().x(I::kDown), 19.0) << "the depth step was flown";
  EXPECT_LT(loose.stats.steps, ref.stats.steps / 5) << "the loose run is the cheap one";
}

}  // namespace
}  // namespace simauv
