// The control computer's plane law {delta} = [G]{dY} + [I]{integral of dY} + [F]{Yp} against
// hand computations, its conditional-integration anti-windup, and its discrete rate.
#include "core/controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mission.h"
#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"

namespace simauv {
namespace {

// One plane, driven 1:1 by the virtual sternplane command in mode 0, with a wide travel so
// the plane clamp never hides the virtual command.
Vehicle OneSternplane() {
  Vehicle v;
  PlaneT<double> p;
  p.name = "stern";
  p.max_deflection_rad = 1.0;
  v.planes.push_back(p);
  v.mixing[0].setZero();
  v.mixing[0](0, kSternplane) = 1.0;
  return v;
}

ControllerGains QuietGains(double rate_hz) {
  ControllerGains g;
  g.rate_hz = rate_hz;
  g.mode = 0;
  g.virtual_limit_rad = 0.9;
  g.integrator_limit = 100.0;
  return g;
}

Measurements Level(double pitch_rad, double q_radps) {
  Measurements m{};
  m.depth_m = 10.0;
  m.pitch_rad = pitch_rad;
  m.q_radps = q_radps;
  m.sog_mps = 2.0;
  return m;
}

SetPoints PitchSetPoint(double pitch_rad) {
  SetPoints sp;
  sp.depth_m = 10.0;  // = measured depth, heading 0 = measured: only the pitch loop acts
  sp.pitch_rad = pitch_rad;
  sp.speed_mps = 2.0;
  return sp;
}

const std::vector<double> kFfSpeed{0.0, 10.0}, kFfRpm{0.0, 1000.0};

// delta_k = G_th e_k + G_q q_k + I_th dt sum_{j<=k} e_j + F_th theta_set, with
// G_th = 2, G_q = 0.5, I_th = 0.3 /s, F_th = 0.1, dt = 0.2 s, theta_set = 0.05 rad and the
// pitch errors e = 0.1, 0.05, -0.02 rad with pitch rates q = 0.01, -0.02, 0 rad/s:
//   k=0: 0.2   + 0.005 + 0.06 * 0.10 + 0.005 =  0.216
//   k=1: 0.1   - 0.01  + 0.06 * 0.15 + 0.005 =  0.104
//   k=2: -0.04 + 0     + 0.06 * 0.13 + 0.005 = -0.0272
TEST(Controller, SetPointLawMatchesHandComputationOverAnErrorHistory) {
  const Vehicle v = OneSternplane();
  ControllerGains g = QuietGains(5.0);
  g.feedback(kSternplane, kPitch) = 2.0;
  g.feedback(kSternplane, kPitchRate) = 0.5;
  g.integral(kSternplane, kPitch) = 0.3;
  g.feedforward(kSternplane, kPitch) = 0.1;
  Controller c(v, g, kFfSpeed, kFfRpm);
  const double theta_set = 0.05, dt = 0.2;
  const SetPoints sp = PitchSetPoint(theta_set);
  c.Reset(Level(theta_set, 0.0), sp);
  const double e[] = {0.1, 0.05, -0.02}, q[] = {0.01, -0.02, 0.0};
  const double expected[] = {0.216, 0.104, -0.0272};
  for (int k = 0; k < 3; ++k) {
    ActuatorCommand cmd;
    c.Update(Level(theta_set + e[k], q[k]), sp, dt, &cmd);
    EXPECT_NEAR(c.virtual_command()(kSternplane), expected[k], 1e-12) << "tick " << k;
    EXPECT_NEAR(cmd.plane_rad[0], expected[k], 1e-12) << "tick " << k;
    EXPECT_NEAR(c.virtual_command()(kRudder), 0.0, 1e-15);
    EXPECT_NEAR(c.virtual_command()(kBowplane), 0.0, 1e-15);
  }
}

// Pure integral action I = 1 /s on a constant error 0.5 rad at dt = 0.25 s adds 0.125 rad a
// tick; the virtual limit 0.375 rad is reached at tick 3.  While saturated the integrator
// holds, so after 20 more saturated ticks one tick of reversed error brings the command off
// the limit at once: 0.375 - 0.125 = 0.25 rad (a free integrator would hold 2.875 rad and
// stay saturated for 20 ticks).
TEST(Controller, IntegratorStopsAtThePlaneLimit) {
  const Vehicle v = OneSternplane();
  ControllerGains g = QuietGains(4.0);
  g.integral(kSternplane, kPitch) = 1.0;
  g.virtual_limit_rad = 0.375;
  Controller c(v, g, kFfSpeed, kFfRpm);
  const SetPoints sp = PitchSetPoint(0.0);
  c.Reset(Level(0.0, 0.0), sp);
  ActuatorCommand cmd;
  const double dt = 0.25;
  for (int k = 1; k <= 3; ++k) {
    c.Update(Level(0.5, 0.0), sp, dt, &cmd);
    EXPECT_DOUBLE_EQ(cmd.plane_rad[0], 0.125 * k);
  }
  for (int k = 0; k < 20; ++k) {
    c.Update(Level(0.5, 0.0), sp, dt, &cmd);
    EXPECT_DOUBLE_EQ(cmd.plane_rad[0], 0.375);
  }
  c.Update(Level(-0.5, 0.0), sp, dt, &cmd);
  EXPECT_DOUBLE_EQ(cmd.plane_rad[0], 0.25);
}

// The integral term is rate-independent: after the same 1 s of constant error, 2 Hz and 5 Hz
// control computers command the same I e t.
TEST(Controller, IntegralTermDependsOnElapsedTimeNotOnTheRate) {
  const Vehicle v = OneSternplane();
  for (double rate : {2.0, 5.0}) {
    ControllerGains g = QuietGains(rate);
    g.integral(kSternplane, kPitch) = 0.4;
    Controller c(v, g, kFfSpeed, kFfRpm);
    const SetPoints sp = PitchSetPoint(0.0);
    c.Reset(Level(0.0, 0.0), sp);
    ActuatorCommand cmd;
    for (int k = 0; k < static_cast<int>(rate); ++k) c.Update(Level(0.1, 0.0), sp, 1.0 / rate, &cmd);
    EXPECT_NEAR(cmd.plane_rad[0], 0.4 * 0.1 * 1.0, 1e-12) << rate << " Hz";
  }
}

// A mission's control computer runs at its rate: 20 s at 2 Hz is 40 ticks, at 5 Hz 100, and
// every output sample (and so every command change) falls on a tick, t = k / rate.
TEST(Controller, CommandsChangeOnlyAtTheControlComputersTicks) {
  const std::string theseus = std::string(SIMAUV_DATA_DIR) + "/vehicles/theseus";
  const Vehicle v = ReadVehicle(theseus);
  for (double rate : {2.0, 5.0}) {
    ControllerGains g = ReadControllerGains(theseus, v);
    g.rate_hz = rate;
    MissionSpec m;
    m.start_depth_m = 10;
    m.start_speed_mps = 2.0;
    m.mode = NavigationMode::kPilot;
    SetPoints sp;
    sp.depth_m = 12;
    sp.speed_mps = 2.0;
    m.schedule = {{0.0, sp}};
    m.stop.max_time_s = 20;
    m.output_interval_s = 0.1;  // finer than the ticks: samples still come only at ticks
    const MissionResult r = RunMission(v, g, m);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(r.controller_ticks, static_cast<long>(20 * rate));
    ASSERT_EQ(r.samples.size(), static_cast<std::size_t>(20 * rate + 1));
    for (std::size_t k = 0; k < r.samples.size(); ++k)
      EXPECT_NEAR(r.samples[k].t_s, k / rate, 1e-9) << rate << " Hz, sample " << k;
  }
}

}  // namespace
}  // namespace simauv
