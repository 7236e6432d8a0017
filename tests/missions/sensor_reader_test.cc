// Tests of the sensors.yaml reader: the shipped files (every row of the table read, units
// converted, every number with a source), and one message per kind of bad input; the
// Alert navigation mission reads its aids and recovery point.
#include "missions/sensor_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/quantity_table.h"
#include "missions/input_error.h"
#include "missions/mission_reader.h"
#include "tests/missions/scratch_folder.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;
using testing::LineOf;
using testing::ReadText;
using testing::Replace;
using testing::ScratchFolder;

constexpr double kRad = std::numbers::pi / 180.0;

fs::path Vehicle(const std::string& name) { return fs::path(SIMAUV_DATA_DIR) / "vehicles" / name; }

class ShippedSensors : public ::testing::TestWithParam<std::string> {};

// Every row of SensorQuantityRows is a key of the shipped file with a source and a note.
TEST_P(ShippedSensors, EveryRowIsReadWithItsProvenance) {
  ProvenanceMap prov;
  const SensorSpec s = ReadSensors(Vehicle(GetParam()), &prov);
  std::string why;
  EXPECT_TRUE(s.IsValid(&why)) << why;
  const std::string text = ReadText(Vehicle(GetParam()) / "sensors.yaml");
  for (const QuantityRow& q : SensorQuantityRows()) {
    const bool gps = q.key.rfind("gps.", 0) == 0;
    if (gps && GetParam() == "theseus") {
      EXPECT_EQ(prov.count(q.key), 0u) << "Theseus flies under the ice: no GPS";
      continue;
    }
    ASSERT_EQ(prov.count(q.key), 1u) << q.key;
    EXPECT_FALSE(prov.at(q.key).note.empty()) << q.key;
  }
}

INSTANTIATE_TEST_SUITE_P(Vehicles, ShippedSensors, ::testing::Values("theseus", "remus100"));

// Degrees, deg/h, deg/sqrt(h) and percent become radians, rad/s, rad/sqrt(s) and fractions.
TEST(SensorReader, UnitsAreConverted) {
  const SensorSpec s = ReadSensors(Vehicle("theseus"));
  EXPECT_NEAR(s.heading_bias_rad, 0.5 * kRad, 1e-15);
  EXPECT_NEAR(s.heading_drift_radps, 0.01 * kRad / 3600.0, 1e-18);
  // 0.002 deg/sqrt(h) = 0.002 deg / 60 sqrt(s).
  EXPECT_NEAR(s.heading_random_walk_rad_per_sqrt_s, 0.002 * kRad / 60.0, 1e-18);
  EXPECT_NEAR(s.dvl_scale_error, 0.004, 1e-15);
  EXPECT_NEAR(s.dvl_max_altitude_m, 200, 0);
  EXPECT_EQ(s.gps_noise_m, 0.0);
}

std::string ReadEditedMessage(const std::string& from, const std::string& to, std::string* at) {
  ScratchFolder scratch;
  const fs::path folder = scratch.Copy(Vehicle("theseus"), "v");
  const fs::path file = folder / "sensors.yaml";
  const std::string text = Replace(ReadText(file), from, to);
  *at = file.string() + ":" + std::to_string(LineOf(text, to)) + ": ";
  scratch.Write("v/sensors.yaml", text);
  try {
    ReadSensors(folder);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SensorReader, BadInputNamesFileLineKeyAndValue) {
  std::string at;
  std::string m =
      ReadEditedMessage("heading_drift_degph: {value: 0.01", "heading_drift_degph: {value: -1", &at);
  EXPECT_NE(m.find(at + "key 'attitude.heading_drift_degph' = -1: expected a number in [0, 100]"),
      std::string::npos)
      << m;
  m = ReadEditedMessage("scale_error_pct: {value: 0.4, source: public",
      "scale_error_pct: {value: 0.4, source: rumour", &at);
  EXPECT_NE(m.find(at + "key 'dvl.scale_error_pct"), std::string::npos) << m;
  EXPECT_NE(m.find("rumour"), std::string::npos) << m;
  m = ReadEditedMessage("max_altitude_m:", "max_altitude_metres:", &at);
  EXPECT_NE(m.find("dvl.max_altitude_m"), std::string::npos) << m;
  m = ReadEditedMessage("dvl:\n", "doppler:\n", &at);
  EXPECT_NE(m.find("key 'dvl' is missing"), std::string::npos) << m;
}

// The Alert navigation mission: estimated, seed 1, the sea floor, the beacon at the hole
// (the start, so at the local origin), the recovery point there with its radius.
TEST(SensorReader, AlertNavigationMissionReadsItsAids) {
  const MissionFile mf = ReadMission(
      fs::path(SIMAUV_DATA_DIR).parent_path() / "missions" / "theseus" / "alert_1996_navigation.yaml");
  const NavigationSolutionSpec& n = mf.spec.navigation_solution;
  EXPECT_EQ(n.source, NavigationSource::kEstimated);
  EXPECT_EQ(n.seed, 1u);
  EXPECT_EQ(n.bottom_depth_m, 500);
  ASSERT_TRUE(n.fixes.beacon);
  EXPECT_NEAR(n.fixes.beacon_ned_m.head<2>().norm(), 0, 1e-6);
  EXPECT_EQ(n.fixes.beacon_ned_m(2), 10);
  EXPECT_EQ(n.fixes.beacon_range_m, 3000);
  ASSERT_TRUE(n.recovery.has_value());
  EXPECT_EQ(n.recovery->capture_radius_m, 10);
  EXPECT_NEAR(n.sensors.dvl_scale_error, 0.004, 1e-15);
}

}  // namespace
}  // namespace simauv
