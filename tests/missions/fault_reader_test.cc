// Tests of a mission's `faults:` list and of control.yaml's `emergency:` section: values in
// SI units and radians, and one message per kind of bad input (file, line, key, value,
// expectation).
#include "missions/fault_reader.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "missions/control_reader.h"
#include "missions/input_error.h"
#include "missions/mission_reader.h"
#include "missions/vehicle_reader.h"
#include "tests/missions/scratch_folder.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;
using testing::LineOf;
using testing::ReadText;
using testing::Replace;
using testing::ScratchFolder;

constexpr double kRad = std::numbers::pi / 180.0;

fs::path Theseus() { return fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus"; }

std::string Mission(const std::string& faults) {
  return fmt::format(R"(name: faults_test
vehicle: {}
start: {{north_m: 0, east_m: 0, depth_m: 100, heading_deg: 0, stw_mps: 2.0}}
navigation:
  mode: pilot
  schedule:
    - {{t_s: 0, depth_m: 100, heading_deg: 0, sog_mps: 2.0}}
stop: {{max_time_s: 600}}
faults:
{})",
      Theseus().string(), faults);
}

const char* kEveryKind = R"(  - {at_s: 10, kind: plane_jam, plane: bow_port, angle_deg: -5}
  - {at_s: 20, kind: plane_jam, group: sternplane, angle_deg: 10}
  - {at_s: 30, kind: propeller_loss, fraction: 0.25}
  - {at_s: 40, kind: motor_failure}
  - {at_s: 50, kind: drop_weight_release, mass_kg: 80, position_m: [0.5, 0, 0.4]}
  - {at_s: 60, kind: flood, rate_kg_per_s: 2, until_kg: 150, position_m: [-1, 0, 0]}
  - {at_s: 70, kind: pump_failure, tank: aft}
  - {at_s: 80, kind: sensor_stuck, sensor: heading}
)";

TEST(FaultReader, EveryKindReadsInSiUnits) {
  ScratchFolder scratch;
  const MissionFile mf = ReadMission(scratch.Write("m.yaml", Mission(kEveryKind)));
  const std::vector<Fault>& f = mf.spec.faults;
  ASSERT_EQ(f.size(), 8u);
  const Vehicle v = ReadVehicle(Theseus());
  EXPECT_EQ(f[0].kind, FaultKind::kPlaneJam);
  ASSERT_EQ(f[0].planes.size(), 1u);
  EXPECT_EQ(v.planes[f[0].planes[0]].name, "bow_port");
  EXPECT_NEAR(f[0].plane_angle_rad[0], -5 * kRad, 1e-15);
  // The sternplane group in the trials mode: the four X-tail planes, each at its mixing
  // share (planes.yaml: magnitude 1 in this mode) of the 10 deg virtual angle.
  const ControllerGains g = ReadControllerGains(Theseus(), v);
  ASSERT_EQ(f[1].planes.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_NEAR(
        f[1].plane_angle_rad[k], v.mixing[g.mode](f[1].planes[k], kSternplane) * 10 * kRad, 1e-15);
  EXPECT_EQ(f[2].fraction, 0.25);
  EXPECT_EQ(f[3].kind, FaultKind::kMotorFailure);
  EXPECT_EQ(f[4].mass_kg, 80);
  EXPECT_EQ(f[4].position_m, Vec3(0.5, 0, 0.4));
  EXPECT_EQ(f[5].rate_kgps, 2);
  EXPECT_EQ(f[5].until_kg, 150);
  EXPECT_EQ(f[6].tank, 1);
  EXPECT_EQ(f[7].sensor, StuckSensor::kHeading);
  EXPECT_EQ(f[7].at_s, 80);
}

// The message of reading the mission with `faults`, and the `FILE:LINE: ` prefix of the
// line holding `marker`.
struct Outcome {
  std::string message, at;
};
Outcome Read(const std::string& faults, const std::string& marker) {
  ScratchFolder scratch;
  const std::string text = Mission(faults);
  const fs::path file = scratch.Write("m.yaml", text);
  Outcome o{"no error", file.string() + ":" + std::to_string(LineOf(text, marker)) + ": "};
  try {
    ReadMission(file);
  } catch (const InputError& e) {
    o.message = e.what();
  }
  return o;
}

void ExpectMessage(const Outcome& o, const std::string& key_and_value, const std::string& expected) {
  EXPECT_EQ(o.message.rfind(o.at, 0), 0u) << o.message;
  EXPECT_NE(o.message.find(key_and_value), std::string::npos) << o.message;
  EXPECT_NE(o.message.find("expected " + expected), std::string::npos) << o.message;
}

TEST(FaultReaderError, UnknownKind) {
  const Outcome o = Read("  - {at_s: 10, kind: fire}\n", "kind: fire");
  ExpectMessage(o, "key 'faults[0].kind' = fire", "one of plane_jam, propeller_loss, motor_failure");
}

TEST(FaultReaderError, TimeBeyondTheMission) {
  const Outcome o = Read("  - {at_s: 601, kind: motor_failure}\n", "at_s: 601");
  ExpectMessage(o, "key 'faults[0].at_s' = 601", "a number in [0, 600]");
  EXPECT_NE(o.message.find("stop.max_time_s = 600 s"), std::string::npos) << o.message;
}

TEST(FaultReaderError, APlaneThatDoesNotExist) {
  const Outcome o =
      Read("  - {at_s: 10, kind: plane_jam, plane: rudder_top, angle_deg: 5}\n", "rudder_top");
  ExpectMessage(
      o, "key 'faults[0].plane' = rudder_top", "one of bow_starboard, bow_port, tail_starboard_lower");
}

TEST(FaultReaderError, JamBeyondThePlanesStop) {
  const Outcome o =
      Read("  - {at_s: 10, kind: plane_jam, plane: bow_port, angle_deg: 40}\n", "bow_port");
  ExpectMessage(o, "key 'faults[0].angle_deg' = 40", "a number in [-25, 25]");
}

TEST(FaultReaderError, PlaneAndGroupTogether) {
  const Outcome o = Read(
      "  - {at_s: 10, kind: plane_jam, plane: bow_port, group: rudder, angle_deg: 4}\n", "bow_port");
  ExpectMessage(o, "key 'faults[0].group'", "either plane");
}

TEST(FaultReaderError, NegativeMasses) {
  Outcome o =
      Read("  - {at_s: 10, kind: drop_weight_release, mass_kg: -5, position_m: [0, 0, 0]}\n", "-5");
  ExpectMessage(o, "key 'faults[0].mass_kg' = -5", "a number in (0, ");
  o = Read("  - {at_s: 10, kind: flood, rate_kg_per_s: 1, until_kg: -1, position_m: [0, 0, 0]}\n", "-1");
  ExpectMessage(o, "key 'faults[0].until_kg' = -1", "a number in (0, ");
}

TEST(FaultReaderError, AKeyOfAnotherKind) {
  const Outcome o = Read("  - {at_s: 10, kind: motor_failure, fraction: 0.5}\n", "fraction");
  ExpectMessage(o, "key 'faults[0].fraction' = 0.5", "one of the known keys: at_s, kind");
}

TEST(FaultReaderError, UnknownTankAndSensor) {
  Outcome o = Read("  - {at_s: 10, kind: pump_failure, tank: middle}\n", "middle");
  ExpectMessage(o, "key 'faults[0].tank' = middle", "one of fore, aft");
  o = Read("  - {at_s: 10, kind: sensor_stuck, sensor: sonar}\n", "sonar");
  ExpectMessage(o, "key 'faults[0].sensor' = sonar", "one of depth, pitch, heading, speed");
}

TEST(FaultReaderError, PropellerFractionOutOfRange) {
  const Outcome o = Read("  - {at_s: 10, kind: propeller_loss, fraction: 1.5}\n", "1.5");
  ExpectMessage(o, "key 'faults[0].fraction' = 1.5", "a number in [0, 1)");
}

// control.yaml's emergency section: Theseus's reads; an edited copy's errors name the key.
TEST(EmergencyReader, TheseusReadsInSiUnits) {
  const ControllerGains g = ReadControllerGains(Theseus());
  const EmergencyPlan& e = g.emergency;
  ASSERT_TRUE(e.defined);
  EXPECT_EQ(e.max_depth_m, 1000);
  EXPECT_NEAR(e.max_pitch_rad, 30 * kRad, 1e-15);
  EXPECT_EQ(e.no_thrust_s, 60);
  EXPECT_EQ(e.leak_kg, 20);
  EXPECT_TRUE(e.blow_tanks && e.drop_weight && e.stop_propeller);
  EXPECT_FALSE(e.planes_full_rise);
  EXPECT_EQ(e.drop_weight_kg, 100);
}

std::string ReadEditedControl(const std::string& from, const std::string& to, std::string* at) {
  ScratchFolder scratch;
  const fs::path folder = scratch.Copy(Theseus(), "theseus");
  const std::string text = Replace(ReadText(folder / "control.yaml"), from, to);
  scratch.Write("theseus/control.yaml", text);
  *at = (folder / "control.yaml").string() + ":" + std::to_string(LineOf(text, to)) + ": ";
  try {
    ReadControllerGains(folder);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(EmergencyReaderError, BadValuesNameTheKey) {
  std::string at;
  std::string m = ReadEditedControl("max_pitch_deg: {value: 30,", "max_pitch_deg: {value: 120,", &at);
  EXPECT_EQ(m.rfind(at, 0), 0u) << m;
  EXPECT_NE(
      m.find("key 'emergency.max_pitch_deg' = 120: expected a number in (0, 90]"), std::string::npos)
      << m;
  m = ReadEditedControl("blow_tanks: {value: true,", "blow_tanks: {value: maybe,", &at);
  EXPECT_NE(m.find("emergency.actions.blow_tanks"), std::string::npos) << m;
  EXPECT_NE(m.find("one of false, true"), std::string::npos) << m;
  m = ReadEditedControl("drop_weight_kg: {value: 100,", "drop_weight_kg: {value: 20000,", &at);
  EXPECT_NE(m.find("emergency.drop_weight_kg"), std::string::npos) << m;
  EXPECT_NE(m.find("less than the vehicle's mass"), std::string::npos) << m;
}

}  // namespace
}  // namespace simauv
