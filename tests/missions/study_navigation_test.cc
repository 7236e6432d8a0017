// The study's navigation mission read, flown once on the truth and replayed (issue 17): the
// worlds are the replays of ReplayNavigation over that flight, world 0 the mission's own seed.
#include "missions/study_navigation.h"

#include <gtest/gtest.h>

#include "missions/control_reader.h"
#include "missions/mission_reader.h"
#include "missions/vehicle_reader.h"
#include "tests/missions/scratch_folder.h"

namespace simauv {
namespace {

const char* kMission = R"(name: short_nav
vehicle: theseus
start: {north_m: 0, east_m: 0, depth_m: 50, heading_deg: 0, stw_mps: 2.0}
navigation:
  mode: pilot
  schedule:
    - {t_s: 0, depth_m: 50, heading_deg: 0, sog_mps: 2.0}
output: {interval_s: 100}
stop: {max_time_s: 300}
navigation_solution: estimated
navigation_seed: 4
recovery: {north_m: 600, east_m: 0, capture_radius_m: 5}
)";

TEST(StudyNavigation, FliesTheMissionOnTheTruthAndReplaysItsWorlds) {
  testing::ScratchFolder dir;
  endurance::NavigationUncertainty u;
  u.mission = dir.Write("m.yaml", kMission).string();
  u.samples = 3;
  u.seed = 4;
  const endurance::NavigationRisk r = RunStudyNavigation(u, 1);
  ASSERT_TRUE(r.flight_ok) << r.flight_message;
  EXPECT_EQ(r.mission_name, "short_nav");
  EXPECT_EQ(r.track_ticks, 601);  // 300 s at 2 Hz, and t = 0
  EXPECT_NEAR(r.track_length_m, 600, 5);
  EXPECT_EQ(r.spec.radii_m, (std::vector<double>{5}));  // the recovery point's capture radius
  ASSERT_EQ(r.scenarios.size(), 1u);                    // no fixes in this mission
  EXPECT_NEAR(r.flight_end_to_recovery_m, 0, 5);

  // World 0 is the mission's own seed: the closed loop's navigation error over that flight.
  const MissionFile mf = ReadMission(u.mission);
  const Vehicle v = ReadVehicle(mf.vehicle_folder);
  ControllerGains g = ReadControllerGains(mf.vehicle_folder, v);
  MissionSpec truth = mf.spec;
  truth.navigation_solution.source = NavigationSource::kTruth;
  TrueTrack track;
  ASSERT_TRUE(RunMission(v, g, truth, mf.integrator, {}, track.Recorder()).ok);
  const NavigationReplay rep = ReplayNavigation(track, mf.spec.navigation_solution);
  EXPECT_EQ(r.scenarios[0].worlds[0].error_m, rep.error_m);
  EXPECT_EQ(r.seeds[0], 4u);
}

}  // namespace
}  // namespace simauv
