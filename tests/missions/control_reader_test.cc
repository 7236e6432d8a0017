// Tests of the control.yaml reader: the shipped files, and one message per kind of bad input.
#include "missions/control_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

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
  const fs::path folder = fs::path(SIMAUV_DATA_DIR) / "vehicles" / "remus100";
  const ControllerGains g = ReadControllerGains(folder, ReadVehicle(folder));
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
          "key 'feedback.rudder' = [-1.0, 0, 0, 0.5, 0, 0, 0, 0]: expected a number >= 0 in "
          "column 0 (yaw, control.feedback.rudder.yaw = -1 rad/rad): a positive yaw error (heading "
          "to starboard of the set point) wants a positive rudder (turn to port) (core/controller.h "
          "sign senses)");
}

TEST(ControlReaderError, WrongIntegralSign) {
  const Edited e = ReadEdited("[0, 0, 0, 0, 0, 0, 0.01, 0]", "[0, 0, 0, 0, 0, 0, -0.01, 0]");
  EXPECT_EQ(e.message,
      e.at +
          "key 'integral.bowplane' = [0, 0, 0, 0, 0, 0, -0.01, 0]: expected a number >= 0 in "
          "column 6 (depth, control.integral.bowplane.depth = -0.01 rad/(m s)): a positive depth "
          "error (too deep) wants a positive bowplane (rising) (core/controller.h sign senses)");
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
    const double changed = file_value == 0
                               ? (r.range.Contains(0.5) ? 0.5 : -0.5)
                               : file_value * (r.range.Contains(file_value * 1.02) ? 1.02 : 0.98);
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
  EXPECT_EQ(back.mode, g.mode);  // not a quantity row: kept
}

// Every number of control.yaml is a row of the table: each quantity the reader records
// (but the mode, a name) has rows with its key, one per number of its value, and the rows
// of a key are the numbers in file order.
TEST_P(ControlTable, EveryNumberResolvesToARow) {
  const Vehicle v = ReadVehicle(Folder());
  ProvenanceMap prov;
  const ControllerGains g = ReadControllerGains(Folder(), v, &prov);
  const std::string text = ReadText(Folder() / "control.yaml");
  int numbers = 0;
  for (const auto& [key, p] : prov) {
    // The mode and the emergency actions are names (true/false), not numbers.
    if (key == "mode" || key.rfind("emergency.actions.", 0) == 0) continue;
    std::vector<const QuantityRow*> rows;
    for (const QuantityRow& r : ControlQuantityRows())
      if (r.key == key) rows.push_back(&r);
    for (const QuantityRow& r : EmergencyQuantityRows())
      if (r.key == key) rows.push_back(&r);
    ASSERT_FALSE(rows.empty()) << key << " has no row in core/quantity_table";
    // The numbers as written on the key's line (the shipped files give a quantity a line).
    ASSERT_GT(p.line, 0) << key;
    std::string line;
    {
      std::istringstream in(text);
      for (int k = 0; k < p.line; ++k) std::getline(in, line);
    }
    const std::size_t open = line.find("value:") + 6;
    const std::size_t close =
        line[line.find_first_not_of(' ', open)] == '[' ? line.find(']', open) + 1 : line.find(',', open);
    std::string values = line.substr(open, close - open);
    for (char& c : values)
      if (c == '[' || c == ']' || c == ',') c = ' ';
    std::istringstream in(values);
    std::vector<double> written;
    for (double x; in >> x;) written.push_back(x);
    ASSERT_EQ(written.size(), rows.size()) << key << ": " << line;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const bool emergency = rows[k]->field == QuantityField::kEmergency;
      EmergencyPlan plan = g.emergency;
      const double value = emergency ? EmergencyRef(plan, *rows[k]) : ControlValue(g, *rows[k]);
      EXPECT_NEAR(value * rows[k]->file_factor, written[k], 1e-12 * (1 + std::abs(written[k])))
          << rows[k]->name;
      EXPECT_TRUE(rows[k]->range.Contains(written[k])) << rows[k]->name;
    }
    numbers += static_cast<int>(written.size());
  }
  EXPECT_GE(numbers, 10 + 4 * kNumChannels) << "the scalars and at least [G]";
}

// The registry names of the gain entries are readable and say their unit by channel kind.
TEST(ControlTableRows, GainEntriesAreNamedByMatrixCommandAndChannel) {
  const std::optional<QuantityRow> pitch = FindControlQuantity("control.feedback.sternplane.pitch");
  ASSERT_TRUE(pitch);
  EXPECT_EQ(pitch->file, "control.yaml");
  EXPECT_EQ(pitch->key, "feedback.sternplane");
  EXPECT_EQ(pitch->unit, "rad/rad");
  EXPECT_EQ(pitch->range.Describe(), "a number >= 0") << "the pitch loop's sign sense";
  const std::optional<QuantityRow> dr = FindControlQuantity("control.feedback.bowplane.depth_rate");
  ASSERT_TRUE(dr);
  EXPECT_EQ(dr->unit, "rad/(m/s)");
  const std::optional<QuantityRow> di = FindControlQuantity("control.integral.bowplane.depth");
  ASSERT_TRUE(di);
  EXPECT_EQ(di->unit, "rad/(m s)");
  const std::optional<QuantityRow> roll = FindControlQuantity("control.integral.roll.roll");
  ASSERT_TRUE(roll);
  EXPECT_EQ(roll->range.Describe(), "a number <= 0");
  const std::optional<QuantityRow> ff = FindControlQuantity("control.feedforward.bowplane.depth");
  ASSERT_TRUE(ff);
  EXPECT_EQ(ff->range.Describe(), "a number") << "[F] has no sign sense";
  EXPECT_FALSE(FindControlQuantity("control.feedback.sternplane.pitchrate"));
  // ControlRef reaches the matrix entry the name says.
  ControllerGains g;
  ControlRef(g, *pitch) = 0.7;
  ControlRef(g, *di) = 0.003;
  EXPECT_EQ(g.feedback(kSternplane, kPitch), 0.7);
  EXPECT_EQ(g.integral(kBowplane, kDepth), 0.003);
  EXPECT_EQ(g.feedback.cwiseAbs().sum(), 0.7);
  EXPECT_EQ(ControlValue(g, *pitch), 0.7);
  EXPECT_EQ(ControlQuantityRows().size(), 11u + 3u * kNumVirtualCommands * kNumChannels);
}

// A refit gain entry rewrites its row in place: the other entries keep their values, and the
// note keeps what they came from.
TEST(ControlTableRows, OneRefitGainEntryKeepsTheOthersAndTheirSource) {
  const fs::path folder = fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus";
  const Vehicle v = ReadVehicle(folder);
  ProvenanceMap before;
  const ControllerGains g = ReadControllerGains(folder, v, &before);
  ControllerGains w = g;
  w.feedback(kSternplane, kPitch) = 0.62;
  w.integral(kSternplane, kPitch) = 0.004;  // a row the file does not have
  ScratchFolder scratch;
  WriteVehicleFolder(folder, v,
      {VehicleQuantityKey("control.feedback.sternplane.pitch", v, "refit to X"),
          VehicleQuantityKey("control.integral.sternplane.pitch", v, "refit to Y")},
      scratch.dir() / "out", &w);
  ProvenanceMap prov;
  const ControllerGains back = ReadControllerGains(scratch.dir() / "out", v, &prov);
  EXPECT_EQ(back.feedback, w.feedback);
  EXPECT_EQ(back.integral, w.integral);
  EXPECT_EQ(prov.at("feedback.sternplane").source, Source::kCalibration);
  EXPECT_EQ(prov.at("feedback.sternplane").note,
      "refit to X; the other entries as before (assumption: " + before.at("feedback.sternplane").note +
          ")");
  EXPECT_EQ(prov.at("integral.sternplane").note, "refit to Y");
  EXPECT_EQ(prov.at("feedback.rudder").source, Source::kAssumption);
}

INSTANTIATE_TEST_SUITE_P(Vehicles, ControlTable, ::testing::Values("theseus", "minimal"));

}  // namespace
}  // namespace simauv
