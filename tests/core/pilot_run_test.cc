// The open-loop pilot run: holding the trim is steady flight; bad runs throw, numerical
// outcomes are statuses.
#include "core/pilot_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tests/core/test_vehicle.h"

namespace simauv {
namespace {

// Holding the trimmed command is an equilibrium: only integration error moves the vehicle.
constexpr double kDepthDriftM = 0.05;
constexpr double kSpeedRelative = 1e-3;

TEST(PilotRun, HoldingTheTrimIsSteadyLevelFlight) {
  const Vehicle v = testing::MakeTestTorpedo();
  PilotRun run;
  run.start_stw_mps = 2.0;
  run.depth_m = 20;
  run.heading_rad = M_PI / 2;  // east
  run.duration_s = 60;
  run.output_interval_s = 0.5;
  const PilotResult r = FlyPilot(v, run);
  ASSERT_EQ(r.status, PilotStatus::kDone) << r.message;
  ASSERT_TRUE(r.trim.converged);
  EXPECT_EQ(r.simulation.samples.size(), 121u);
  const RunSummary& s = r.summary;
  EXPECT_TRUE(s.ok);
  EXPECT_DOUBLE_EQ(s.duration_s, 60);
  EXPECT_NEAR(s.extremes.max_depth_m, 20, kDepthDriftM);
  EXPECT_NEAR(s.extremes.min_depth_m, 20, kDepthDriftM);
  // 2 m/s for 60 s through the water; level flight in still water: all of it horizontal,
  // towards east.
  EXPECT_NEAR(s.distance_through_water_m, 120, 120 * kSpeedRelative);
  EXPECT_NEAR(s.distance_over_ground_m, 120, 120 * kSpeedRelative);
  EXPECT_NEAR(s.final_state.east_m, s.distance_over_ground_m, 120 * kSpeedRelative);
  EXPECT_NEAR(s.extremes.max_pitch_rad, r.trim.pitch_rad, 1e-3);
}

TEST(PilotRun, InvalidRunThrows) {
  const Vehicle v = testing::MakeTestTorpedo();
  PilotRun run;
  run.duration_s = 0;
  EXPECT_THROW(FlyPilot(v, run), std::invalid_argument);
  run.duration_s = 10;
  run.schedule.t_s = {0.0};  // a time without a command
  EXPECT_THROW(FlyPilot(v, run), std::invalid_argument);
}

}  // namespace
}  // namespace simauv
