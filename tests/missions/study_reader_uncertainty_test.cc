// The study reader's uncertainty section (issue 16): the shipped risk study, the identified
// parameters read with their correlation from an identification's report.json, the navigation
// worlds' mission (issue 17), and one located message per kind of bad input.
#include <gtest/gtest.h>

#include <filesystem>

#include "missions/input_error.h"
#include "missions/study_reader.h"
#include "tests/missions/scratch_folder.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;
using testing::LineOf;
using testing::Replace;
using testing::ScratchFolder;

const char* kGood = R"(name: risk
vehicle: theseus
route_length_km: 300
uncertainty:
  seed: 9
  samples: 500
  capacity_kWh: {law: normal, cv: 0.02}
  hotel_W: {law: lognormal, mean: 2000, sd: 200}
  capacity_fraction: {law: uniform, min: 0.8, max: 1.0}
  legs:
    - {length_km: 100, current_mps: 0.2, direction_deg: 180, direction_sd_deg: 30}
    - {length_km: 200}
  identified: {from: ident}
)";

const char* kReport = R"({"kind": "identification", "status": "done", "vehicle": "Theseus",
 "fitted": [{"name": "Xuu", "unit": "", "value": -0.0011, "sigma": 0.0001},
            {"name": "pitch_ratio", "unit": "", "value": 0.9, "sigma": 0.01}],
 "correlation": {"parameters": ["Xuu", "pitch_ratio"], "matrix": [[1, -0.6], [-0.6, 1]]}})";

void ExpectError(const fs::path& file, int line, const std::string& key, const std::string& expected) {
  try {
    ReadStudy(file);
    ADD_FAILURE() << "no error for " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST(StudyReaderUncertainty, ReadsLawsLegsAndTheIdentifiedCovariance) {
  ScratchFolder dir;
  dir.Write("ident/report.json", kReport);
  const StudyFile sf = ReadStudy(dir.Write("s.yaml", kGood));
  ASSERT_TRUE(sf.study.uncertainty.has_value());
  const endurance::Uncertainty& u = *sf.study.uncertainty;
  EXPECT_EQ(u.seed, 9u);
  EXPECT_EQ(u.samples, 500);
  ASSERT_TRUE(u.capacity_kWh && u.hotel_W && u.capacity_fraction);
  EXPECT_TRUE(std::isnan(u.capacity_kWh->mean));  // centred on each plan's capacity
  EXPECT_DOUBLE_EQ(u.capacity_kWh->cv, 0.02);
  EXPECT_EQ(u.hotel_W->law, endurance::Law::kLognormal);
  ASSERT_EQ(u.legs.size(), 2u);
  EXPECT_DOUBLE_EQ(u.legs[0].length_m, 100e3);
  EXPECT_NEAR(u.legs[0].direction_rad, M_PI, 1e-12);
  ASSERT_TRUE(u.identified.has_value());
  EXPECT_EQ(u.identified->names, (std::vector<std::string>{"Xuu", "pitch_ratio"}));
  EXPECT_DOUBLE_EQ(u.identified->correlation[0][1], -0.6);
  EXPECT_DOUBLE_EQ(u.identified->sigma[1], 0.01);
}

TEST(StudyReaderUncertainty, ShippedRiskStudy) {
  const StudyFile sf =
      ReadStudy(fs::path(SIMAUV_DATA_DIR).parent_path() / "missions" / "theseus" / "risk_study.yaml");
  ASSERT_TRUE(sf.study.uncertainty.has_value());
  EXPECT_EQ(sf.study.uncertainty->legs.size(), 2u);
  EXPECT_TRUE(sf.study.uncertainty->sobol);
}

TEST(StudyReaderUncertainty, BadInputNamesFileLineKeyAndExpectation) {
  ScratchFolder dir;
  dir.Write("ident/report.json", kReport);
  const std::string good = kGood;
  struct Case {
    std::string from, to, line_of, key, expected;
  };
  const Case cases[] = {
      {"law: normal, cv: 0.02", "law: gauss, cv: 0.02", "law: gauss", "uncertainty.capacity_kWh.law",
          "normal | uniform | lognormal"},
      {"mean: 2000, sd: 200", "mean: 2000, sd: 200, cv: 0.1", "cv: 0.1", "uncertainty.hotel_W.cv",
          "one of sd (absolute) or cv"},
      {"min: 0.8, max: 1.0", "min: 0.8", "min: 0.8}", "uncertainty.capacity_fraction.max",
          "min and max"},
      {"samples: 500", "samples: 1.5", "samples: 1.5", "uncertainty.samples", "a whole number"},
      {"- {length_km: 200}", "- {length_km: 150}", "legs:", "uncertainty.legs",
          "adding up to route_length_km"},
      {"{from: ident}", "{from: ident, parameters: [Zw]}",
          "identified:", "uncertainty.identified.parameters", "'Zw' is not one"},
      {"{from: ident}", "{from: nowhere}", "identified:", "uncertainty.identified.from", "report.json"},
      {"seed: 9", "sed: 9", "sed: 9", "uncertainty.sed", "did you mean 'seed'"},
  };
  for (const Case& c : cases) {
    const std::string text = Replace(good, c.from, c.to);
    const fs::path file = dir.Write("bad.yaml", text);
    ExpectError(file, LineOf(text, c.line_of), c.key, c.expected);
  }
}

// The shipped Alert study: its navigation mission, worlds, seed and radii.
TEST(StudyReaderUncertainty, ShippedAlertStudyNamesItsNavigationMission) {
  const fs::path folder = fs::path(SIMAUV_DATA_DIR).parent_path() / "missions" / "theseus";
  const StudyFile sf = ReadStudy(folder / "alert_risk_study.yaml");
  ASSERT_TRUE(sf.study.uncertainty && sf.study.uncertainty->navigation);
  const endurance::NavigationUncertainty& n = *sf.study.uncertainty->navigation;
  EXPECT_EQ(fs::path(n.mission).filename(), "alert_1996_navigation.yaml");
  EXPECT_TRUE(fs::exists(n.mission));
  EXPECT_EQ(n.samples, 1000);
  EXPECT_EQ(n.seed, 1u);
  EXPECT_EQ(n.radii_m, (std::vector<double>{10, 1}));
}

TEST(StudyReaderUncertainty, BadNavigationNamesTheKey) {
  ScratchFolder dir;
  const fs::path folder = fs::path(SIMAUV_DATA_DIR).parent_path() / "missions" / "theseus";
  const std::string mission = (folder / "alert_1996_navigation.yaml").string();
  const std::string truth = (folder / "alert_1996.yaml").string();
  const std::string good = std::string(R"(name: nav
vehicle: theseus
route_length_km: 300
uncertainty:
  navigation:
    mission: )") + mission +
                           R"(
    samples: 20
    radii_m: [10, 1]
)";
  const StudyFile sf = ReadStudy(dir.Write("nav.yaml", good));
  ASSERT_TRUE(sf.study.uncertainty->navigation);
  EXPECT_EQ(sf.study.uncertainty->navigation->seed, 1u);  // the uncertainty's seed by default
  struct Case {
    std::string from, to, line_of, key, expected;
  };
  const Case cases[] = {
      {"samples: 20", "samples: 0", "samples: 0", "uncertainty.navigation.samples", "a whole number"},
      {"radii_m: [10, 1]", "radii_m: [10, -1]", "radii_m", "uncertainty.navigation.radii_m", "radii in"},
      {"radii_m: [10, 1]", "radius_m: 10", "radius_m", "uncertainty.navigation.radius_m",
          "did you mean"},
      {mission, truth, "mission:", "uncertainty.navigation.mission", "navigation_solution: estimated"},
      {mission, "nowhere.yaml", "mission:", "uncertainty.navigation.mission", "a mission file"},
  };
  for (const Case& c : cases) {
    const std::string text = Replace(good, c.from, c.to);
    const fs::path file = dir.Write("bad.yaml", text);
    ExpectError(file, LineOf(text, c.line_of), c.key, c.expected);
  }
}

}  // namespace
}  // namespace simauv
