// The control computer's speed feed-forward: in a current it looks up the still-water rpm
// table at the through-water speed the speed-over-ground set point implies.
#include "core/controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/trim.h"
#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"

namespace simauv {
namespace {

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
  o.speed_mps = 2.0;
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
  sp.speed_mps = m.sog_mps;  // holding the speed over ground it makes: no PID error
  c.Reset(m, sp);
  ActuatorCommand cmd;
  c.Update(m, sp, 1.0 / gains.rate_hz, &cmd);
  // With zero error and zero integral the command is the feed-forward alone.
  const double before = c.FeedForwardRpm(sp.speed_mps) - t.rpm;  // the old lookup: at the SOG set point
  const double after = cmd.rpm - t.rpm;
  std::printf("feed-forward error at SOG %.3f m/s in a 0.3 m/s head current (trim %.2f rpm): before %.2f rpm, after %.2f rpm\n",
              m.sog_mps, t.rpm, before, after);
  EXPECT_LT(std::abs(after), kFeedForwardTolerance * t.rpm);
  EXPECT_GT(std::abs(before), 0.1 * t.rpm);  // 0.3 / 2.0 m/s of a near-linear rpm law
}

TEST(Controller, StillWaterFeedForwardIsTheTableAtTheSetPoint) {
  const fs::path dir = fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus";
  const Vehicle v = ReadVehicle(dir);
  const ControllerGains gains = ReadControllerGains(dir, v);
  const Environment env;
  TrimOptions o;
  o.speed_mps = 1.6;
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
  sp.speed_mps = m.sog_mps;
  c.Reset(m, sp);
  ActuatorCommand cmd;
  c.Update(m, sp, 1.0 / gains.rate_hz, &cmd);
  EXPECT_DOUBLE_EQ(cmd.rpm, c.FeedForwardRpm(sp.speed_mps));
}

}  // namespace
}  // namespace simauv
