// risk.json's navigation part and navigation_samples.csv (issue 17): written from the typed
// result and read back as report/ reads them.
#include "missions/study_risk_io.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/missions/scratch_folder.h"

namespace simauv {
namespace {

using I = StateIndex;

TEST(StudyRiskIo, NavigationRoundTripsThroughRiskJson) {
  TrueTrack track;
  StateVector<double> x = StateVector<double>::Zero();
  x(I::kU) = 2;
  x(I::kQw) = 1;
  for (int k = 0; k <= 200; ++k) {
    x(I::kNorth) = k;
    track.Add(0.5 * k, x, Environment{});
  }
  NavigationSolutionSpec nav;
  nav.sensors.dvl_scale_error = 0.01;
  nav.sensors.beacon_fix_noise_m = 1;
  nav.fixes.beacon = true;
  nav.fixes.beacon_ned_m = Eigen::Vector3d(200, 0, 0);
  nav.fixes.beacon_range_m = 20;
  nav.recovery = RecoveryPoint{195, 0, 10};
  endurance::NavigationUncertainty u;
  u.mission = "m.yaml";
  u.samples = 30;
  u.radii_m = {1, 2};
  const endurance::NavigationRisk risk = endurance::RunNavigationRisk(track, nav, u, 1);

  StudyFile sf;
  sf.study.options.name = "nav";
  sf.study.uncertainty = endurance::Uncertainty{};
  testing::ScratchFolder dir;
  WriteRiskRun(dir.dir(), sf, endurance::RiskResult{}, {}, &risk);
  const StoredRisk stored = ReadRiskRun(dir.dir());
  ASSERT_TRUE(stored.navigation.has_value());
  const StoredNavigation& n = *stored.navigation;
  EXPECT_EQ(n.samples, 30);
  EXPECT_NEAR(n.track_length_km, 0.2, 1e-12);
  EXPECT_NEAR(n.flight_end_to_recovery_m, 5, 1e-12);
  ASSERT_EQ(n.scenarios.size(), 2u);
  for (std::size_t s = 0; s < 2; ++s) {
    const endurance::NavigationScenario& a = risk.scenarios[s];
    const StoredNavigationScenario& b = n.scenarios[s];
    EXPECT_EQ(b.name, a.name);
    EXPECT_DOUBLE_EQ(b.p50_m, a.error_m.p50.value);
    EXPECT_DOUBLE_EQ(b.mean_error_m, a.mean_error_m);
    ASSERT_EQ(b.within.size(), 2u);
    ASSERT_EQ(b.captured.size(), 2u);
    EXPECT_EQ(b.within[1].hits, a.within[1].hits);
    EXPECT_DOUBLE_EQ(b.captured[0].hi, a.captured[0].interval.hi);
  }
  // navigation_samples.csv: a header and one row per world, the return errors as computed.
  std::ifstream in(dir.dir() / "navigation_samples.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_NE(line.find("dr_end_to_recovery_m"), std::string::npos);
  EXPECT_NE(line.find("fix_count"), std::string::npos);
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 30);
  // Without navigation the key is null and nothing is read back.
  testing::ScratchFolder plain;
  WriteRiskRun(plain.dir(), sf, endurance::RiskResult{}, {});
  EXPECT_FALSE(ReadRiskRun(plain.dir()).navigation.has_value());
  EXPECT_FALSE(std::filesystem::exists(plain.dir() / "navigation_samples.csv"));
}

}  // namespace
}  // namespace simauv
