// The pilot-commands CSV: mixing and units as documented, and every bad-input message.
#include "missions/pilot_reader.h"

#include <gtest/gtest.h>

#include <cmath>

#include "missions/input_error.h"
#include "missions/vehicle_reader.h"
#include "tests/missions/scratch_folder.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;
using testing::ScratchFolder;

constexpr double kRad = M_PI / 180;
// Degrees to radians and one mixing product: exact to rounding.
constexpr double kRounding = 1e-12;

Vehicle Fixture() { return ReadVehicle(fs::path(SIMAUV_TEST_DATA_DIR) / "vehicles" / "minimal"); }

// The minimal fixture's planes, in file order: upper_rudder, lower_rudder,
// starboard_sternplane, port_sternplane.  Mode 2 (stern_depth) mixes the bowplane command
// onto the sternplanes at 0.5: starboard [0, 1, 0.5, 0], port [0, -1, -0.5, 0].
TEST(PilotReader, VirtualCommandsAreMixedAndPlaneColumnsAdded) {
  ScratchFolder f;
  const fs::path p = f.Write("pilot.csv",
      "t_s,rpm,sternplane_deg,bowplane_deg,upper_rudder_deg,aft_fill_kg\n"
      "0,150,2,4,0,0.3\n"
      "30,160,-1,0,5,0.35\n");
  const PilotSchedule s = ReadPilotSchedule(p, Fixture(), 2);
  ASSERT_EQ(s.t_s.size(), 2u);
  EXPECT_EQ(s.t_s[1], 30);
  EXPECT_EQ(s.command[0].rpm, 150);
  EXPECT_NEAR(s.command[0].plane_rad[2], (2 + 0.5 * 4) * kRad, kRounding);
  EXPECT_NEAR(s.command[0].plane_rad[3], -(2 + 0.5 * 4) * kRad, kRounding);
  EXPECT_NEAR(s.command[0].plane_rad[0], 0, kRounding);
  EXPECT_NEAR(s.command[1].plane_rad[0], 5 * kRad, kRounding);  // the plane's own column, added
  EXPECT_NEAR(s.command[1].plane_rad[2], -1 * kRad, kRounding);
  EXPECT_EQ(s.command[0].fore_fill_kg, -1);  // no column: hold
  EXPECT_EQ(s.command[1].aft_fill_kg, 0.35);
}

// The message reading `text` throws.
std::string Message(const std::string& text, std::string* file) {
  ScratchFolder f;
  const fs::path p = f.Write("pilot.csv", text);
  *file = p.string();
  try {
    ReadPilotSchedule(p, Fixture(), 0);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PilotReaderError, UnknownColumnListsTheKnownOnes) {
  std::string file;
  const std::string m = Message("t_s,rpm,stenplane_deg\n0,150,1\n", &file);
  EXPECT_EQ(
      m, file +
             ":1: unknown column 'stenplane_deg': expected t_s, rpm, rudder_deg, sternplane_deg, "
             "bowplane_deg, roll_deg, fore_fill_kg, aft_fill_kg, upper_rudder_deg, lower_rudder_deg, "
             "starboard_sternplane_deg, port_sternplane_deg");
}

TEST(PilotReaderError, TimesMustIncrease) {
  std::string file;
  const std::string m = Message("t_s,rpm\n0,150\n10,150\n10,160\n", &file);
  EXPECT_EQ(m, file + ":4: key 't_s' = 10: expected a time after the previous row's 10 s");
}

TEST(PilotReaderError, AsternIsNotModelled) {
  std::string file;
  const std::string m = Message("t_s,rpm\n0,150\n10,-20\n", &file);
  EXPECT_EQ(m, file + ":3: key 'rpm' = -20: expected rpm >= 0 (astern is not modelled)");
}

TEST(PilotReaderError, FirstRowAtZero) {
  std::string file;
  const std::string m = Message("# a comment\nt_s,rpm\n5,150\n", &file);
  EXPECT_EQ(m, file + ":3: key 't_s' = 5: expected the first row at t_s = 0");
}

// Limits: the fixture's motor (1500 motor rpm, direct drive) turns the screw at most
// 1500 rpm; its tanks hold 1 kg; its planes stop at 25 deg.
TEST(PilotReaderError, RpmBeyondTheMotorIsRefused) {
  std::string file;
  const std::string m = Message("t_s,rpm\n0,150\n10,99999\n", &file);
  EXPECT_EQ(
      m.rfind(file + ":3: key 'rpm' = 99999: expected rpm <= 1500.0, the most the motor turns", 0), 0u)
      << m;
}

TEST(PilotReaderError, TankFillBeyondItsCapacityIsRefused) {
  std::string file;
  const std::string m = Message("t_s,rpm,fore_fill_kg\n0,150,0.5\n10,150,1000\n", &file);
  EXPECT_EQ(m.rfind(file + ":3: key 'fore_fill_kg' = 1000: expected 0 to 1 kg", 0), 0u) << m;
}

TEST(PilotReaderError, RudderBeyondThePlanesStopIsRefused) {
  std::string file;
  const std::string m = Message("t_s,rpm,rudder_deg\n0,150,1000\n", &file);
  EXPECT_EQ(m.rfind(file + ":2: key 'rudder_deg' = 1000: expected commands that keep plane", 0), 0u)
      << m;
  EXPECT_NE(m.find("25.0 deg stop"), std::string::npos) << m;
  // Within the stop it reads.
  EXPECT_EQ(Message("t_s,rpm,rudder_deg\n0,150,24\n", &file), "no error");
}

TEST(PilotReaderError, MissingRpmColumnIsNamed) {
  std::string file;
  const std::string m = Message("t_s,sternplane_deg\n0,1\n", &file);
  EXPECT_NE(m.find(file), std::string::npos) << m;
  EXPECT_NE(m.find("rpm"), std::string::npos) << m;
}

}  // namespace
}  // namespace simauv
