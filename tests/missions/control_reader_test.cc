// Tests of the control.yaml reader: the shipped files, and one message per kind of bad input.
#include "missions/control_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/quantity_table.h"
#include "missions/input_error.h"
#include "missions/vehicle_writer.h"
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

fs::path Fixture() { return fs::path(SIMAUV_TEST_DATA_DIR) / "vehicles" / "minimal"; }

// The message ReadControllerGains throws for the fixture's control.yaml edited from -> to,
// and the expected `FILE:LINE: ` prefix of the line where `from` was.
struct Edited {
  std::string message, at;
};
Edited ReadEdited(const std::string& from, const std::string& to) {
  ScratchFolder scratch;
  const fs::path folder = scratch.Copy(Fixture(), "v");
  const std::string text = ReadText(folder / "control.yaml");
  const int line = LineOf(text, from);
  scratch.Write("v/control.yaml", Replace(text, from, to));
  Edited e{"no error", (folder / "control.yaml").string() + ":" + std::to_string(line) + ": "};
  try {
    ReadControllerGains(folder);
  } catch (const InputError& err) {
    e.message = err.what();
  }
  return e;
}

// The shipped gains are tuned by hand (issue 3); this checks what does not change with
// tuning: the paper's mode and pitch correction, the conversions, the provenance, the limits.
TEST(ControlReader, TheseusFileReadsWithUnitsConverted) {
  const fs::path folder = fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus";
  const Vehicle v = ReadVehicle(folder);
  ProvenanceMap provenance;
  const ControllerGains g = ReadControllerGains(folder, v, &provenance);
  EXPECT_GT(g.rate_hz, 0.0);
  EXPECT_EQ(v.mode_names[g.mode], "trials") << "the mode of the paper's trials";
  EXPECT_DOUBLE_EQ(g.pitch_correction_rad, 1.0 * kRad) << "one degree, paper s4.0";
  EXPECT_EQ(provenance.at("pitch_correction_deg").source, Source::kPaper);
  for (const char* row : kGainRowNames) {
    ASSERT_EQ(provenance.count(std::string("feedback.") + row), 1u) << row;
    EXPECT_FALSE(provenance.at(std::string("feedback.") + row).note.empty())
        << row << ": an assumption says why";
  }
  EXPECT_GT(g.feedback(kRudder, kYaw), 0);
  EXPECT_GT(g.feedback(kSternplane, kPitch), 0);
  EXPECT_GT(g.feedback(kBowplane, kDepth), 0);
  EXPECT_LT(g.feedback(kRollCommand, kRoll), 0);
  for (const PlaneT<double>& p : v.planes)
    EXPECT_LE(g.virtual_limit_rad, p.max_deflection_rad + 1e-12) << p.name;
  EXPECT_GT(g.heading_rate_limit_radps, 0.5 * kRad) << "read in deg/s, converted to rad/s";
  EXPECT_LT(g.heading_rate_limit_radps, 20 * kRad);
  EXPECT_EQ(provenance.at("speed.kp_rpm_per_mps").source, Source::kAssumption);
  std::string why;
  EXPECT_TRUE(g.IsValid(&why)) << why;
}

TEST(ControlReader, Remus100FileReads) {
  // The REMUS folder has no mass or power file yet: its mode names stand in for the vehicle.
  Vehicle v;
  v.mode_names = {"standard", "standard_2", "standard_3"};
  const ControllerGains g = ReadControllerGains(fs::path(SIMAUV_DATA_DIR) / "vehicles" / "remus100", v);
  EXPECT_EQ(g.mode, 0);
  EXPECT_EQ(g.rate_hz, 10.0);
  EXPECT_LT(g.feedback(kSternplane, kDepth), 0) << "depth through pitch: too deep wants nose up";
  EXPECT_DOUBLE_EQ(g.virtual_limit_rad, 13.6 * kRad);
}

TEST(ControlReader, FixtureReadsItsOptionalMatrices) {
  const ControllerGains g = ReadControllerGains(Fixture());
  EXPECT_EQ(g.mode, 2) << "stern_depth, the third mode";
  EXPECT_EQ(g.feedback(kBowplane, kPitch), -2.0);
  EXPECT_EQ(g.integral(kBowplane, kDepth), 0.01);
  EXPECT_TRUE(g.feedforward.isZero());
}

TEST(ControlReaderError, MissingFile) {
  ScratchFolder scratch;
  const fs::path folder = scratch.Copy(Fixture(), "v");
  fs::remove(folder / "control.yaml");
  try {
    ReadControllerGains(folder);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
        (folder / "control.yaml").string() + ": expected a readable file (it does not exist)");
  }
}

TEST(ControlReaderError, UnknownRowNamesTheNearest) {
  const Edited e = ReadEdited("  rudder: {value: [0.02,", "  ruder: {value: [0.02,");
  EXPECT_EQ(
      e.message, e.at +
                     "key 'integral.ruder' = {value: [0.02, 0, 0, 0, 0, 0, 0, 0], source: assumption}: "
                     "expected a known key (did you mean 'rudder'?)");
}

TEST(ControlReaderError, FeedbackNeedsEveryRow) {
  ScratchFolder scratch;
  const fs::path folder = scratch.Copy(Fixture(), "v");
  const std::string text = ReadText(folder / "control.yaml");
  const std::string roll_row =
      "  roll: {value: [0, 0, -0.5, 0, 0, -0.2, 0, 0], source: assumption, note: \"stern_depth mixes no "
      "roll\"}\n";
  const int line = LineOf(text, "feedback:");
  scratch.Write("v/control.yaml", Replace(text, roll_row, ""));
  try {
    ReadControllerGains(folder);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
        (folder / "control.yaml").string() + ":" + std::to_string(line) +
            ": key 'feedback.roll' is missing: expected a quantity {value: [8 numbers: yaw, pitch, "
            "roll, yaw_rate, pitch_rate, roll_rate, depth, depth_rate], source: ...}");
  }
}

TEST(ControlReaderError, RowOfSevenNumbers) {
  const Edited e = ReadEdited("[1.0, 0, 0, 0.5, 0, 0, 0, 0]", "[1.0, 0, 0, 0.5, 0, 0, 0]");
  EXPECT_EQ(e.message, e.at +
                           "key 'feedback.rudder.value' = [1.0, 0, 0, 0.5, 0, 0, 0]: expected a list of "
                           "8 numbers (found 7)");
}

TEST(ControlReaderError, BareListIsNotAQuantity) {
  const Edited e = ReadEdited("rudder: {value: [1.0, 0, 0, 0.5, 0, 0, 0, 0], source: assumption}",
      "rudder: [1.0, 0, 0, 0.5, 0, 0, 0, 0]");
  EXPECT_EQ(e.message,
      e.at +
          "key 'feedback.rudder' = [1.0, 0, 0, 0.5, 0, 0, 0, 0]: expected a quantity {value: "
          "[8 numbers: yaw, pitch, roll, yaw_rate, pitch_rate, roll_rate, depth, depth_rate], "
          "source: ...}, not a bare value");
}

TEST(ControlReaderError, UnknownSource) {
  const Edited e = ReadEdited(
      "[1.0, 0, 0, 0.5, 0, 0, 0, 0], source: assumption", "[1.0, 0, 0, 0.5, 0, 0, 0, 0], source: guess");
  EXPECT_EQ(
      e.message, e.at +
                     "key 'feedback.rudder.source' = guess: expected one of paper, public, empirical, "
                     "calibration, assumption, derived");
}

TEST(ControlReaderError, UnknownModeListsTheVehicleModes) {
  const Edited e = ReadEdited("mode: {value: stern_depth,", "mode: {value: trials,");
  EXPECT_EQ(e.message, e.at + "key 'mode' = trials: expected one of normal, no_roll, stern_depth");
}

TEST(ControlReaderError, WrongSignNamesTheLoop) {
  const Edited e = ReadEdited("[1.0, 0, 0, 0.5, 0, 0, 0, 0]", "[-1.0, 0, 0, 0.5, 0, 0, 0, 0]");
  EXPECT_EQ(e.message,
      e.at +
          "key 'feedback.rudder' = [-1.0, 0, 0, 0.5, 0, 0, 0, 0]: expected feedback >= 0 in "
          "column 0 (yaw): a positive yaw error (heading to starboard of the set point) wants a "
          "positive rudder (turn to port) (core/controller.h sign senses)");
}

TEST(ControlReaderError, WrongIntegralSign) {
  const Edited e = ReadEdited("[0, 0, 0, 0, 0, 0, 0.01, 0]", "[0, 0, 0, 0, 0, 0, -0.01, 0]");
  EXPECT_EQ(e.message,
      e.at +
          "key 'integral.bowplane' = [0, 0, 0, 0, 0, 0, -0.01, 0]: expected integral >= 0 in "
          "column 6 (depth): a positive depth error (too deep) wants a positive bowplane (rising) "
          "(core/controller.h sign senses)");
}

TEST(ControlReaderError, OutOfRange) {
  const Edited e = ReadEdited("virtual_limit_deg: {value: 25,", "virtual_limit_deg: {value: 0,");
  EXPECT_EQ(e.message, e.at + "key 'virtual_limit_deg' = 0: expected a number in (0, 90]");
}

TEST(ControlReaderError, TextForANumber) {
  const Edited e = ReadEdited("kp_rpm_per_mps: {value: 200,", "kp_rpm_per_mps: {value: \"200\",");
  EXPECT_EQ(e.message,
      e.at + "key 'speed.kp_rpm_per_mps' = \"200\": expected a number >= 0, not a quoted string");
}

// The control.yaml rows of core/quantity_table.h: the reader refuses a value just outside
// each row's range with the row's expectation, and each written by the vehicle writer reads
// back (theseus and the fixture).
class ControlTable : public ::testing::TestWithParam<std::string> {
 protected:
  fs::path Folder() const {
    return GetParam() == "minimal" ? Fixture() : fs::path(SIMAUV_DATA_DIR) / "vehicles" / GetParam();
  }
};

TEST_P(ControlTable, ReaderRangeIsTheTableRange) {
  const Vehicle v = ReadVehicle(Folder());
  const ControllerGains g = ReadControllerGains(Folder(), v);
  int checked = 0;
  for (const QuantityRow& r : ControlQuantityRows()) {
    std::vector<double> outside;
    if (std::isfinite(r.range.min))
      outside.push_back(
          r.range.min_open ? r.range.min : r.range.min - 1e-6 * std::max(1.0, std::abs(r.range.min)));
    if (std::isfinite(r.range.max))
      outside.push_back(
          r.range.max_open ? r.range.max : r.range.max + 1e-6 * std::max(1.0, std::abs(r.range.max)));
    for (const double bad : outside) {
      ControllerGains w = g;
      ControlRef(w, r) = bad / r.file_factor;
      ScratchFolder scratch;
      try {
        WriteVehicleFolder(
            Folder(), v, {VehicleQuantityKey(r.name, v, "out of range")}, scratch.dir() / "out", &w);
        ADD_FAILURE() << r.name << " = " << bad << " was accepted";
      } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(r.range.Describe()), std::string::npos) << r.name << ": " << what;
        EXPECT_NE(what.find("control.yaml"), std::string::npos) << what;
        if (!r.why.empty()) {
          EXPECT_NE(what.find(r.why), std::string::npos) << r.name << ": " << what;
        }
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 11);
}

TEST_P(ControlTable, WriterRoundTripOfEveryRow) {
  const Vehicle v = ReadVehicle(Folder());
  const ControllerGains g = ReadControllerGains(Folder(), v);
  ControllerGains w = g;
  std::vector<CalibratedQuantity> cal;
  for (const QuantityRow& r : ControlQuantityRows()) {
    const double file_value = ControlValue(g, r) * r.file_factor;
    const double changed =
        file_value == 0 ? 0.5 : file_value * (r.range.Contains(file_value * 1.02) ? 1.02 : 0.98);
    ASSERT_TRUE(r.range.Contains(changed)) << r.name;
    ControlRef(w, r) = changed / r.file_factor;
    cal.push_back(VehicleQuantityKey(r.name, v, "round trip of " + r.name));
  }
  ScratchFolder scratch;
  WriteVehicleFolder(Folder(), v, cal, scratch.dir() / "out", &w);
  ProvenanceMap prov;
  const ControllerGains back = ReadControllerGains(scratch.dir() / "out", v, &prov);
  for (const QuantityRow& r : ControlQuantityRows()) {
    EXPECT_NEAR(
        ControlValue(back, r), ControlValue(w, r), 1e-12 * std::max(1.0, std::abs(ControlValue(w, r))))
        << r.name;
    EXPECT_NE(ControlValue(back, r), ControlValue(g, r)) << r.name;
    EXPECT_EQ(prov[r.key].source, Source::kCalibration) << r.name;
  }
  EXPECT_EQ(back.feedback, g.feedback);  // the gain rows are kept
}

INSTANTIATE_TEST_SUITE_P(Vehicles, ControlTable, ::testing::Values("theseus", "minimal"));

}  // namespace
}  // namespace simauv
