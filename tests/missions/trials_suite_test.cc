// The trials suite: the shipped suite file read; its scoreboard's reference columns are the
// paper's tables and its simauv column is what `simulate` flies for the same mission; bad
// suite files are named by file, key and value.
#include "missions/trials_suite.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <nlohmann/json.hpp>

#include "core/units.h"
#include "missions/input_error.h"
#include "core/trim.h"
#include "missions/simulation_run.h"
#include "missions/vehicle_reader.h"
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
  // The simauv column is what simulate flies for the same mission file, Table 1 at the
  // speed the trials achieved (1.534 m/s) instead of the 1.5 m/s set point.
  std::ifstream in(s.level[0].mission);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const std::string key : {"stw_mps: 1.5}", "sog_mps: 1.5}"})
    for (std::size_t at = 0; (at = text.find(key, at)) != std::string::npos;)
      text.replace(at, key.size(), key.substr(0, 11) + "534}");
  const testing::ScratchFolder dir;
  const MissionRun level = FlyMissionFile(dir.Write("level_1p534.yaml", text));
  EXPECT_NEAR(level.summary.steady->sog_mps, 1.534, 1e-3);
  EXPECT_DOUBLE_EQ(*b.rows[1].simauv, level.summary.steady->rpm);
  EXPECT_DOUBLE_EQ(*b.rows[0].simauv, level.summary.steady->stw_mps);
  // At the achieved speed the closed loop turns the rpm of the trim table at 1.534 m/s
  // (173.32, a steady solve with the planes at zero) to within 1 rpm: the closed loop holds
  // 0.65 deg of pitch with its preset 1 deg pitch correction, whose plane and induced drag
  // cost about 0.4 %.  At the 1.5 m/s set point it turned 170.3, 2 % low.
  TrimOptions o;
  o.stw_mps = 1.534;
  const TrimResult trim = SolveTrim(ReadVehicle(kTheseus), Environment{}, o);
  ASSERT_TRUE(trim.converged);
  EXPECT_NEAR(*b.rows[1].simauv, trim.rpm, 1.0);
  EXPECT_NEAR(*b.rows[1].simauv, 173.9, 2.1) << "inside Table 1's one-sigma band";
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
