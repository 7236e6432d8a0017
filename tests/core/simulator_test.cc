// The CVODE integrator against an independent fixed-step RK4 of the same right-hand side.
// The integrator keeps the mass model (mass matrix factors) while the tank fills and the
// payload stay the same, and forms its Newton matrix with its own dense operations; the RK4
// here calls the plain StateDerivative, which rebuilds the mass model at every call, so a
// stale mass model or a wrong Newton matrix would show as a different trajectory.
#include "core/simulator.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "core/hydroplanes.h"
#include "core/manoeuvre_metrics.h"
#include "core/mission.h"
#include "missions/control_reader.h"
#include "missions/mission_reader.h"
#include "missions/vehicle_reader.h"
#include "tests/core/test_vehicle.h"
#include "tests/heavy_test.h"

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
  // Both Jacobians (CVODE's differences, the exact one on dual numbers) fly the same.
  StateVector<double> x_rk = x0;
  const double tick = 0.5;
  for (JacobianMethod method : {JacobianMethod::kDifferences, JacobianMethod::kExact}) {
    SCOPED_TRACE(JacobianMethodName(method));
    opt.jacobian = method;
    Integrator integ(v, env, opt);
    integ.Reset(0.0, x0);
    x_rk = x0;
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
    const IntegratorStats st = integ.Stats();
    EXPECT_GT(st.jacobian_evals, 0);
    if (method == JacobianMethod::kExact) {
      EXPECT_EQ(st.jacobian_rhs_evals, 0);
    } else {
      EXPECT_GT(st.jacobian_rhs_evals, 0);
    }
  }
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

// The exact Jacobian (the right-hand side on dual numbers) against central differences of
// the double right-hand side (the plain StateDerivative, which rebuilds the mass model at
// every call, so the tanks' effect through the mass matrix is differenced too), entry by
// entry, on Theseus at states away from trim: every velocity and rate nonzero, the attitude
// rolled, pitched and yawed with a quaternion off unit norm, the fins moving, the shaft
// accelerating, the fore tank filling below its pump rate, and the planes (a) in attached
// flow, (b) just below their stall angle and (c) in the blend past it (stall + 0.05 rad).
TEST(Integrator, ExactJacobianMatchesCentralDifferences) {
  const Vehicle v = ReadVehicle(std::string(SIMAUV_DATA_DIR) + "/vehicles/theseus");
  Environment env;
  env.current_N_mps = Vec3(0.3, -0.2, 0.0);
  const int np = static_cast<int>(v.planes.size());
  ASSERT_GE(np, 4);
  for (int scenario = 0; scenario < 3; ++scenario) {
    SCOPED_TRACE("scenario " + std::to_string(scenario));
    StateVector<double> x = InitialState(v, 80.0, 1.9, 250.0, 0.4);
    x(I::kV) = 0.12;
    x(I::kW) = -0.07;
    x(I::kP) = 0.02;
    x(I::kQ) = -0.015;
    x(I::kR) = 0.03;
    x.segment<4>(I::kQw) = 1.0002 * QuaternionFromEuler(0.05, -0.08, 0.4);
    x(I::kPropNDot) = 0.3;
    x(I::kFore) = v.mass.fore.initial_fill_kg + 1.0;
    x(I::kEnergy) = 1e6;
    for (int i = 0; i < np; ++i) {
      const double stall = v.planes[i].stall_rad;
      const double base = scenario == 0 ? 0.05 : scenario == 1 ? stall - 0.03 : stall + 0.05;
      x(I::kDelta + i) = (i % 2 ? -1.0 : 1.0) * base;
      x(I::kDeltaDot + i) = 0.01 * (i + 1);
    }
    ActuatorCommand cmd;
    cmd.rpm = 300;
    for (int i = 0; i < np; ++i) cmd.plane_rad[i] = 0.02 * (i - 2);
    cmd.fore_fill_kg = x(I::kFore) + 0.2;  // (0.2 kg / 10 s): below the pump's rate limit
    cmd.aft_fill_kg = x(I::kAft);
    cmd.payload_kg = 10.0;
    const StateJacobianMatrix J = StateJacobian(v, env, x, cmd);
    ASSERT_TRUE(J.allFinite());
    StateJacobianMatrix Jd;
    for (int j = 0; j < I::kSize; ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(x(j)));
      StateVector<double> up = x, dn = x;
      up(j) += h;
      dn(j) -= h;
      Jd.col(j) = (StateDerivative<double>(v, env, up, cmd) - StateDerivative<double>(v, env, dn, cmd)) /
                  (up(j) - dn(j));
    }
    int nonzero = 0;
    for (int i = 0; i < I::kSize; ++i) {
      const double row = Jd.row(i).cwiseAbs().maxCoeff();
      for (int j = 0; j < I::kSize; ++j) {
        EXPECT_NEAR(J(i, j), Jd(i, j), 1e-6 * std::abs(Jd(i, j)) + 1e-7 * row + 1e-9)
            << "d f" << i << " / d x" << j;
        if (std::abs(Jd(i, j)) > 1e-9) ++nonzero;
      }
    }
    // The comparison has content: the couplings a wrong derivative would show in.
    EXPECT_GT(nonzero, 150);
    EXPECT_GT(std::abs(Jd(I::kW, I::kFore)), 1e-4) << "the tank's weight and mass";
    EXPECT_GT(std::abs(Jd(I::kQ, I::kDelta + 2)), 1e-3) << "a tail plane's pitch moment";
    EXPECT_GT(std::abs(Jd(I::kEnergy, I::kU)), 1e-3) << "the screw's load in the power drawn";
  }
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

// Table 2's metrics are the extremes and crossings of a sampled closed-loop transient, so at
// the default tolerances they carry the integration's error, about 1e-3 of themselves
// (bench/README.md, "Same answers": rtol x (1 + 1e-13) moves them by as much).  Against an
// independent reference, the same row flown at tight tolerances (relative 1e-11; the
// actuator's 1e-7 is as tight as CVODE gets past the dive order), the defaults' metrics
// are within the band bench/README.md states (measured worst over the three speeds: 1.1e-3,
// the 2.0 m/s dive's transient pitch; rates and trajectories 4.9e-4); and at the tight
// setting the same rounding change moves them by under 1e-5 (measured 1.9e-6), so there
// the metrics are defined to the 1e-6 level the issue asks of them.
TEST(Integrator, TableTwoRowAtDefaultTolerancesIsWithinItsBandOfATightRun) {
  // Three flights of 540 s, one at a tight tolerance (about 1 s optimised); the mission loop
  // and the integrator run under the sanitizers in the other tests of this file.
  SIMAUV_HEAVY_TEST();
  MissionFile mf =
      ReadMission(std::string(SIMAUV_DATA_DIR) + "/../missions/theseus/dive_climb_2p0.yaml");
  ASSERT_TRUE(mf.dive_climb.has_value());
  const Vehicle v = ReadVehicle(mf.vehicle_folder);
  ControllerGains gains = ReadControllerGains(mf.vehicle_folder, v);
  mf.controller.ApplyTo(&gains);
  IntegratorOptions tight;
  tight.relative_tolerance = 1e-11;
  tight.abs_tol_velocity = 1e-11;
  tight.abs_tol_position = 1e-10;
  tight.abs_tol_quaternion = 1e-13;
  tight.abs_tol_actuator = 1e-7;
  tight.abs_tol_tank = 1e-10;
  tight.abs_tol_energy = 1e-6;
  IntegratorOptions nudged = tight;
  nudged.relative_tolerance *= 1 + 1e-13;
  auto fly = [&](const IntegratorOptions& o) {
    const MissionResult r = RunMission(v, gains, mf.spec, o);
    EXPECT_TRUE(r.ok) << r.message;
    const DiveClimbAnalysis a = AnalyseDiveClimb(r.samples, *mf.dive_climb);
    EXPECT_TRUE(a.metrics.valid) << a.metrics.message;
    const DiveClimbMetrics& m = a.metrics;
    return std::array<double, 6>{m.dive_rate_mps, m.climb_rate_mps, m.dive_trajectory_rad,
        m.climb_trajectory_rad, m.max_dive_pitch_rad, m.max_climb_pitch_rad};
  };
  const std::array<double, 6> ref = fly(tight), ref2 = fly(nudged), dflt = fly(IntegratorOptions{});
  const char* names[] = {
      "dive rate", "climb rate", "dive trajectory", "climb trajectory", "dive pitch", "climb pitch"};
  for (int i = 0; i < 6; ++i) {
    const double band = i < 4 ? 1e-3 : 2e-3;
    EXPECT_NEAR(dflt[i], ref[i], band * std::abs(ref[i])) << names[i];
    EXPECT_NEAR(ref2[i], ref[i], 1e-5 * std::abs(ref[i])) << names[i];
  }
}

}  // namespace
}  // namespace simauv
