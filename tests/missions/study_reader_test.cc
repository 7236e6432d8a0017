// The study-file reader: the shipped Theseus study, the sweep's expansion, and one located
// message per kind of bad input.
#include "missions/study_reader.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "missions/input_error.h"
#include "tests/missions/scratch_folder.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;
using endurance::SpeedChoice;
using testing::LineOf;
using testing::Replace;
using testing::ScratchFolder;

const fs::path kShipped =
    fs::path(SIMAUV_DATA_DIR).parent_path() / "missions" / "theseus" / "endurance_study.yaml";

const char* kGood = R"(name: test study
vehicle: theseus
route_length_km: 300
design_point: {stw_mps: 2.0, range_km: 450}
base:
  hotel_W: 1500
  current_mps: -0.1
sweep:
  battery:
    - {label: "small", capacity_kWh: 100}
    - {capacity_kWh: 200, capacity_fraction: 0.9, confirm: true}
  stw_mps: {from: 1.0, to: 2.0, step: 0.5, extra: [optimal]}
cases:
  - {stw_mps: schedule, capacity_kWh: 250}
)";

// Expects ReadStudy to throw InputError whose message names file:line, the key and a piece
// of the expectation.
void ExpectError(const fs::path& file, int line, const std::string& key, const std::string& expected) {
  try {
    ReadStudy(file);
    ADD_FAILURE() << "no error for " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ":" + std::to_string(line) + ": ", 0), 0u)
        << e.what();
  }
}

TEST(StudyReader, ShippedTheseusStudy) {
  const StudyFile sf = ReadStudy(kShipped);
  const endurance::Study& s = sf.study;
  EXPECT_EQ(sf.vehicle, "theseus");
  ASSERT_TRUE(s.options.design_point.has_value());
  EXPECT_DOUBLE_EQ(s.options.design_point->stw_mps, 2.0);
  EXPECT_DOUBLE_EQ(s.options.design_point->range_m, 450e3);
  EXPECT_DOUBLE_EQ(s.options.route_length_m, 450e3);
  ASSERT_EQ(s.axes.size(), 2u);
  EXPECT_EQ(s.axes[0].name, "battery");
  EXPECT_EQ(s.axes[1].values.size(), 18u);  // 1.0 to 2.6 by 0.1, and optimal
  EXPECT_EQ(s.cases.size(), 5u * 18u + 9u);
  EXPECT_EQ(s.cases[0].label, "150 kWh, 1.0 m/s");
  EXPECT_EQ(s.cases[0].series, "150 kWh");
  EXPECT_EQ(s.cases[17].speed, SpeedChoice::kOptimal);
  std::string why;
  EXPECT_TRUE(s.IsValid(&why)) << why;
}

TEST(StudyReader, ExpandsTheSweepLastAxisFastestThenTheCases) {
  ScratchFolder f;
  const StudyFile sf = ReadStudy(f.Write("s.yaml", kGood));
  const auto& c = sf.study.cases;
  ASSERT_EQ(c.size(), 2u * 4u + 1u);
  EXPECT_EQ(c[0].label, "small, 1.0 m/s");
  EXPECT_EQ(c[0].series, "small");
  EXPECT_DOUBLE_EQ(c[0].capacity_kWh, 100);
  EXPECT_DOUBLE_EQ(c[0].hotel_W, 1500);
  EXPECT_DOUBLE_EQ(c[0].current_mps, -0.1);
  EXPECT_FALSE(c[0].confirm);
  EXPECT_DOUBLE_EQ(c[1].stw_mps, 1.5);
  EXPECT_EQ(c[3].speed, SpeedChoice::kOptimal);
  EXPECT_EQ(c[4].series, "200 kWh, health 0.9");
  EXPECT_DOUBLE_EQ(c[4].capacity_fraction, 0.9);
  EXPECT_TRUE(c[4].confirm);
  EXPECT_EQ(c[8].speed, SpeedChoice::kSchedule);
  EXPECT_DOUBLE_EQ(c[8].capacity_kWh, 250);
  EXPECT_DOUBLE_EQ(c[8].hotel_W, 1500);  // from base
  EXPECT_EQ(c[8].label, "case 1: optimiser schedule, 250 kWh");
}

TEST(StudyReader, BadInputNamesFileLineKeyAndExpectation) {
  ScratchFolder f;
  const std::string good = kGood;
  auto write = [&](const std::string& text) { return f.Write("bad.yaml", text); };

  std::string t = Replace(good, "route_length_km: 300", "route_lenght_km: 300");
  ExpectError(
      write(t), LineOf(t, "route_lenght_km"), "route_lenght_km", "did you mean 'route_length_km'");

  t = Replace(good, "route_length_km: 300\n", "");
  ExpectError(write(t), 1, "route_length_km", "route length");

  t = Replace(good, "hotel_W: 1500", "hotel_W: -5");
  ExpectError(write(t), LineOf(t, "hotel_W: -5"), "base.hotel_W", "a hotel load in W >= 0");

  t = Replace(good, "extra: [optimal]", "extra: [fastest]");
  ExpectError(write(t), LineOf(t, "extra: [fastest]"), "sweep.stw_mps.extra[0]", "optimal or schedule");

  t = Replace(good, "to: 2.0", "to: 0.5");
  ExpectError(write(t), LineOf(t, "to: 0.5"), "sweep.stw_mps.to", "a number >= from (1)");

  t = Replace(good, "step: 0.5", "step: 0");
  ExpectError(write(t), LineOf(t, "step: 0"), "sweep.stw_mps.step", "a step > 0");

  t = Replace(good, "capacity_fraction: 0.9", "capacity_fraction: 1.2");
  ExpectError(
      write(t), LineOf(t, "capacity_fraction: 1.2"), "sweep.battery[1].capacity_fraction", "(0, 1]");

  t = Replace(good, "{capacity_kWh: 200, capacity_fraction: 0.9, confirm: true}", "200");
  ExpectError(write(t), LineOf(t, "- 200"), "sweep.battery[1]", "a mapping");

  t = Replace(good, "{stw_mps: schedule, capacity_kWh: 250}", "{stw_mps: schedule, capacity_kwh: 250}");
  ExpectError(
      write(t), LineOf(t, "capacity_kwh: 250"), "cases[0].capacity_kwh", "did you mean 'capacity_kWh'");

  t = Replace(good, "vehicle: theseus", "vehicle: nautilus");
  ExpectError(write(t), LineOf(t, "vehicle: nautilus"), "vehicle", "a vehicle folder or one of");

  t = Replace(good, "  current_mps: -0.1\n", "  current_mps: -0.1\n  hotel_W: 10\n");
  ExpectError(write(t), LineOf(t, "hotel_W: 10"), "base.hotel_W", "each key once");

  t = Replace(good, "hotel_W: 1500", "hotel_W: \"1500\"");
  ExpectError(write(t), LineOf(t, "hotel_W: \"1500\""), "base.hotel_W", "not a quoted string");

  t = Replace(good, "design_point:", "quick_model: exact\ndesign_point:");
  ExpectError(write(t), LineOf(t, "quick_model: exact"), "quick_model", "one of steady | trim");

  t = Replace(good, "stw_mps: {from", "speed: {from");
  ExpectError(write(t), LineOf(t, "speed: {from"), "sweep.speed", "a list of mappings of case keys");

  // Speeds name their frame: the old keys are refused by name, with the new one.
  t = Replace(good, "stw_mps: {from", "speed_mps: {from");
  ExpectError(write(t), LineOf(t, "speed_mps: {from"), "sweep.speed_mps",
      "expected 'stw_mps' instead: key 'speed_mps' was renamed to 'stw_mps' (the speed through the "
      "water)");
  t = Replace(good, "design_point: {stw_mps", "design_point: {speed_mps");
  ExpectError(
      write(t), LineOf(t, "design_point:"), "design_point.speed_mps", "was renamed to 'stw_mps'");
  t = Replace(good, "{stw_mps: schedule", "{speed_mps: schedule");
  ExpectError(
      write(t), LineOf(t, "{speed_mps: schedule"), "cases[0].speed_mps", "was renamed to 'stw_mps'");
}

TEST(StudyReader, SyntaxErrorsAndMissingFilesAreLocated) {
  ScratchFolder f;
  const fs::path p = f.Write("broken.yaml", "name: x\nvehicle: [theseus\n");
  try {
    ReadStudy(p);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_GT(e.line(), 0) << e.what();
    EXPECT_NE(std::string(e.what()).find("valid YAML"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadStudy(f.dir() / "absent.yaml"), InputError);
}

}  // namespace
}  // namespace simauv
