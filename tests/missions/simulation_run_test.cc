// End to end through the readers: a tiny waypoint mission of the test vehicle, flown by
// FlyMissionFile (what `simauv simulate` calls) and written as the CLI writes it.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <sstream>

#include "core/mission.h"
#include "missions/control_reader.h"
#include "missions/mission_reader.h"
#include "missions/simulation_run.h"
#include "missions/time_series_log.h"
#include "missions/vehicle_reader.h"
#include "tests/missions/scratch_folder.h"
#include "tests/missions/tiny_mission.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;

using testing::TinyMission;

// Generous bounds for the fixture's untuned loops: the claim is that the mission is flown
// to its end, not how well.
constexpr double kMaxCrossTrackM = 10;
constexpr double kDepthToleranceM = 1.0;

TEST(MissionRun, TinyWaypointMissionReachesItsLastWaypoint) {
  testing::ScratchFolder scratch;
  const MissionRun run = FlyMissionFile(scratch.Write("tiny.yaml", TinyMission()));
  const MissionResult& r = run.result;
  ASSERT_TRUE(r.ok) << r.stop_reason << ": " << r.message;
  EXPECT_EQ(r.stop_reason, "last waypoint");
  ASSERT_FALSE(r.samples.empty());
  const MissionSample& last = r.samples.back();
  EXPECT_LT(last.t_s, 300);
  EXPECT_NEAR(last.x(StateIndex::kDown), 12, kDepthToleranceM);
  double max_xte = 0;
  for (const MissionSample& s : r.samples) max_xte = std::max(max_xte, std::abs(s.cross_track_m));
  EXPECT_LT(max_xte, kMaxCrossTrackM);

  // The summary the command prints and stores: both waypoints, the same extremes.
  EXPECT_TRUE(run.summary.ok);
  EXPECT_EQ(run.summary.waypoints_reached, 2);
  EXPECT_DOUBLE_EQ(run.summary.extremes.max_abs_cross_track_m, max_xte);
  EXPECT_DOUBLE_EQ(run.summary.duration_s, last.t_s);
  ASSERT_TRUE(run.frame.has_value());

  const std::string csv = TimeSeriesCsv(run.vehicle, run.mission.spec.environment, r, &*run.frame);
  std::stringstream lines(csv);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) ++n;
  EXPECT_EQ(n, static_cast<int>(r.samples.size()) + 1) << "a header and a row per sample";

  // The same mission twice gives the same output.
  const MissionResult again = RunMission(run.vehicle, run.gains, run.mission.spec);
  EXPECT_EQ(TimeSeriesCsv(run.vehicle, run.mission.spec.environment, again, &*run.frame), csv);
}

}  // namespace
}  // namespace simauv
