// The control computer's plane law {delta} = [G]{dY} + [I]{integral of dY} + [F]{Yp} against
// hand computations, its conditional-integration anti-windup, its discrete rate, and the speed
// feed-forward in a current (the still-water rpm table looked up at the through-water speed).
#include "core/controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/mission.h"
#include "core/trim.h"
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
  sp.sog_mps = 2.0;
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
    m.start_stw_mps = 2.0;
    m.mode = NavigationMode::kPilot;
    SetPoints sp;
    sp.depth_m = 12;
    sp.sog_mps = 2.0;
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

// --- The speed feed-forward in a current -------------------------------------------------

namespace fs = std::filesystem;

// The still-water table comes from the zero-incidence powering (SpeedFeedForward), the
// oracle from trim: they differ by well under 1 % of rpm above 1 m/s.
constexpr double kFeedForwardTolerance = 0.01;  // of the trimmed rpm

TEST(Controller, FeedForwardInAHeadCurrentIsTheRpmOfTheSpeedThroughTheWater) {
  const fs::path dir = fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus";
  const Vehicle v = ReadVehicle(dir);
  const ControllerGains gains = ReadControllerGains(dir, v);
  Environment env;
  env.current_N_mps = Eigen::Vector3d(-0.3, 0.0, 0.0);  // head current, heading north
  TrimOptions o;
  o.stw_mps = 2.0;
  const TrimResult t = SolveTrim(v, env, o);
  ASSERT_TRUE(t.converged) << t.message;
  std::vector<double> ff_v, ff_rpm;
  SpeedFeedForward(v, env, &ff_v, &ff_rpm);
  Controller c(v, gains, ff_v, ff_rpm);
  const Measurements m = Measure(t.state, env);
  EXPECT_NEAR(m.stw_mps - m.sog_mps, 0.3, 1e-3);
  SetPoints sp;
  sp.depth_m = m.depth_m;
  sp.heading_rad = m.heading_rad;
  sp.speed_control = true;
  sp.sog_mps = m.sog_mps;  // holding the speed over ground it makes: no PID error
  c.Reset(m, sp);
  ActuatorCommand cmd;
  c.Update(m, sp, 1.0 / gains.rate_hz, &cmd);
  // With zero error and zero integral the command is the feed-forward alone.
  const double before = c.FeedForwardRpm(sp.sog_mps) - t.rpm;  // the old lookup: at the SOG set point
  const double after = cmd.rpm - t.rpm;
  std::printf(
      "feed-forward error at SOG %.3f m/s in a 0.3 m/s head current (trim %.2f rpm): before %.2f rpm, "
      "after %.2f rpm\n",
      m.sog_mps, t.rpm, before, after);
  EXPECT_LT(std::abs(after), kFeedForwardTolerance * t.rpm);
  EXPECT_GT(std::abs(before), 0.1 * t.rpm);  // 0.3 / 2.0 m/s of a near-linear rpm law
}

// The same flown: a 0.3 m/s head current, the speed loop holding 1.7 m/s over ground, so
// 2.0 m/s through the water.  The rpm the loop settles on is the still-water rpm of the
// through-water speed, by an independent model (the closed-loop trim of the same control
// computer in still water at the run's mean through-water speed), and the feed-forward looked
// up at the through-water speed is already within 1 % of it (the integrator carries little),
// where a lookup at the over-ground set point would be about 15 % low.
TEST(Controller, InAHeadCurrentTheLoopSettlesOnTheStillWaterRpmOfTheSpeedThroughTheWater) {
  const fs::path dir = fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus";
  const Vehicle v = ReadVehicle(dir);
  const ControllerGains gains = ReadControllerGains(dir, v);
  constexpr double kCurrent_mps = 0.3, kSog_mps = 1.7, kDepth_m = 50;
  MissionSpec m;
  m.mode = NavigationMode::kPilot;
  m.environment.current_N_mps = Eigen::Vector3d(-kCurrent_mps, 0.0, 0.0);  // heading north: head on
  m.start_depth_m = kDepth_m;
  m.start_stw_mps = kSog_mps + kCurrent_mps;
  SetPoints sp;
  sp.depth_m = kDepth_m;
  sp.sog_mps = kSog_mps;
  m.schedule = {{0.0, sp}};
  m.stop.max_time_s = 1500;
  m.output_interval_s = 1.0;
  const MissionResult r = RunMission(v, gains, m);
  ASSERT_TRUE(r.ok) << r.message;
  // Means over the last 500 s (the integrators settle in the first few hundred).
  double rpm = 0, sog = 0, stw = 0;
  int n = 0;
  for (const MissionSample& s : r.samples) {
    if (s.t_s < 1000) continue;
    const Measurements meas = Measure(s.x, m.environment);
    rpm += s.command.rpm, sog += meas.sog_mps, stw += meas.stw_mps, ++n;
  }
  ASSERT_GT(n, 100);
  rpm /= n, sog /= n, stw /= n;
  EXPECT_NEAR(sog, kSog_mps, 2e-3);
  EXPECT_NEAR(stw, kSog_mps + kCurrent_mps, 5e-3);
  TrimOptions o;
  o.stw_mps = stw;
  o.depth_m = kDepth_m;
  o.controller = &gains;
  const TrimResult t = SolveTrim(v, Environment{}, o);
  ASSERT_TRUE(t.converged) << t.message;
  std::vector<double> ff_v, ff_rpm;
  SpeedFeedForward(v, Environment{}, &ff_v, &ff_rpm);
  Controller c(v, gains, ff_v, ff_rpm);
  std::printf(
      "head current %.1f m/s, %.3f m/s over ground, %.4f through the water: loop %.2f rpm, "
      "still-water closed-loop trim %.2f rpm, feed-forward at STW %.2f, at SOG %.2f\n",
      kCurrent_mps, sog, stw, rpm, t.rpm, c.FeedForwardRpm(stw), c.FeedForwardRpm(sog));
  EXPECT_NEAR(rpm, t.rpm, 2e-3 * t.rpm);
  EXPECT_NEAR(c.FeedForwardRpm(stw), rpm, kFeedForwardTolerance * rpm);
  EXPECT_LT(c.FeedForwardRpm(sog), 0.9 * rpm);
}

TEST(Controller, StillWaterFeedForwardIsTheTableAtTheSetPoint) {
  const fs::path dir = fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus";
  const Vehicle v = ReadVehicle(dir);
  const ControllerGains gains = ReadControllerGains(dir, v);
  const Environment env;
  TrimOptions o;
  o.stw_mps = 1.6;
  const TrimResult t = SolveTrim(v, env, o);
  ASSERT_TRUE(t.converged);
  std::vector<double> ff_v, ff_rpm;
  SpeedFeedForward(v, env, &ff_v, &ff_rpm);
  Controller c(v, gains, ff_v, ff_rpm);
  const Measurements m = Measure(t.state, env);
  EXPECT_EQ(m.sog_mps, m.stw_mps);
  SetPoints sp;
  sp.depth_m = m.depth_m;
  sp.speed_control = true;
  sp.sog_mps = m.sog_mps;
  c.Reset(m, sp);
  ActuatorCommand cmd;
  c.Update(m, sp, 1.0 / gains.rate_hz, &cmd);
  EXPECT_DOUBLE_EQ(cmd.rpm, c.FeedForwardRpm(sp.sog_mps));
}

}  // namespace
}  // namespace simauv
