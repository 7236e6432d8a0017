// The trials suite: the shipped suite file read; its scoreboard's reference columns are the
// paper's tables and its simauv column is what `simulate` flies for the same mission; bad
// suite files are named by file, key and value.
#include "missions/trials_suite.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/units.h"
#include "missions/input_error.h"
#include "missions/simulation_run.h"
#include "scratch_folder.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;

const fs::path kSuite = fs::path(SIMAUV_DATA_DIR).parent_path() / "missions" / "theseus" / "trials.yaml";
const fs::path kTheseus = fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus";

TEST(TrialsSuite, ShippedSuiteReads) {
  const TrialsSuite s = ReadTrialsSuite(kSuite);
  EXPECT_EQ(s.level.size(), 2u);
  ASSERT_EQ(s.dive_climb.size(), 3u);
  EXPECT_TRUE(s.level_calibration);
  EXPECT_FALSE(s.dive_climb_calibration);
  EXPECT_TRUE(s.figure3.has_value());
  EXPECT_DOUBLE_EQ(s.dive_climb[2].sog_setpoint_mps, 2.3);
  EXPECT_NEAR(s.fit.sigmas.trajectory_rad * kDegPerRad, 0.3, 1e-12);
  EXPECT_FALSE(s.fit.candidates.empty());
  // Table 2's trials figures become the fit's measurements in SI (paper: 2.0 m/s climb 7.1 deg).
  const std::vector<identify::ManoeuvreCase> cases = TrialsManoeuvreCases(s);
  ASSERT_EQ(cases.size(), 3u);
  EXPECT_NEAR(cases[1].measured[identify::kClimbTrajectory] * kDegPerRad, 7.1, 1e-12);
  EXPECT_NEAR(cases[0].measured[identify::kDiveRate], -0.07, 1e-12);
}

TEST(TrialsSuite, ScoreboardAgainstThePaperAndSimulate) {
  TrialsSuite s = ReadTrialsSuite(kSuite);
  s.level.resize(1);  // keep the test short: one level case, one dive-climb case
  s.dive_climb.resize(1);
  s.figure3.reset();
  const TrialsScoreboard b = RunTrialsSuite(s, kTheseus);
  ASSERT_TRUE(b.ok) << b.message;
  ASSERT_EQ(b.rows.size(), 3u + 6u);
  // Reference columns: the paper's Table 1 (1.5 m/s: 173.9 +- 2.1 rpm, SIMAUV 175.47) and Table 2.
  EXPECT_DOUBLE_EQ(*b.rows[1].trials, 173.9);
  EXPECT_DOUBLE_EQ(*b.rows[1].trials_sigma, 2.1);
  EXPECT_DOUBLE_EQ(*b.rows[1].paper, 175.47);
  EXPECT_TRUE(b.rows[1].calibration);
  EXPECT_EQ(b.rows[3].quantity, "max_dive_rate");
  EXPECT_DOUBLE_EQ(*b.rows[3].trials, -0.07);
  EXPECT_DOUBLE_EQ(*b.rows[8].paper, 3.90);
  EXPECT_FALSE(b.rows[8].calibration);
  // The simauv column is what simulate flies for the same mission file.
  const MissionRun level = FlyMissionFile(s.level[0].mission);
  EXPECT_DOUBLE_EQ(*b.rows[1].simauv, level.summary.steady->rpm);
  const MissionRun dive = FlyMissionFile(s.dive_climb[0].mission);
  EXPECT_DOUBLE_EQ(*b.rows[7].simauv, dive.summary.dive_climb->metrics.max_dive_pitch_rad * kDegPerRad);
  // summary.json declares its kind and carries the rows.
  const nlohmann::json j = nlohmann::json::parse(TrialsJsonText(b));
  EXPECT_EQ(j["kind"], "trials");
  EXPECT_EQ(j["rows"].size(), 9u);
  EXPECT_TRUE(j["compare"].is_null());
}

TEST(TrialsSuite, BadSuiteNamesFileKeyAndValue) {
  const testing::ScratchFolder dir;
  const fs::path f = dir.Write("suite.yaml",
      "name: x\nlevel_flight:\n  table: no_such.csv\n  calibration: true\n  cases: []\n"
      "dive_climb: {table: no.csv, calibration: false, cases: []}\n");
  try {
    ReadTrialsSuite(f);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("suite.yaml"), std::string::npos) << w;
    EXPECT_NE(w.find("level_flight.table"), std::string::npos) << w;
    EXPECT_NE(w.find("no_such.csv"), std::string::npos) << w;
  }
}

}  // namespace
}  // namespace simauv
