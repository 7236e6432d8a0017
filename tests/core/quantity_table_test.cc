// The quantity table against the reader and the writer: every row's key is read from the
// shipped vehicles, the reader refuses a value just outside the row's range with the row's
// expectation, and a refit quantity written by the writer reads back (theseus and the
// readers' fixture vehicle).
#include "core/quantity_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <set>
#include <stdexcept>

#include "missions/input_error.h"
#include "missions/vehicle_reader.h"
#include "missions/vehicle_writer.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;

// The shipped vehicles and the readers' test fixture.
fs::path Shipped(const std::string& name) {
  return name == "minimal" ? fs::path(SIMAUV_TEST_DATA_DIR) / "vehicles" / name
                           : fs::path(SIMAUV_DATA_DIR) / "vehicles" / name;
}

fs::path Scratch(const std::string& what) {
  std::random_device random;
  const fs::path dir =
      fs::temp_directory_path() / ("simauv_quantity_table_" + what + "_" + std::to_string(random()));
  fs::remove_all(dir);
  return dir;
}

// Rows the reader may find absent (optional keys with a default, derivatives that are zero).
bool Optional(const QuantityRow& r) {
  return r.field == QuantityField::kHullPrime || r.field == QuantityField::kCrossflowScale ||
         r.field == QuantityField::kFrictionArea || r.field == QuantityField::kPlaneOffset ||
         r.field == QuantityField::kPlaneEffectiveness || r.field == QuantityField::kThrustFactor ||
         r.field == QuantityField::kTorqueFactor ||
         r.field == QuantityField::kVolumeLoss;  // issue 11: absent means 1, 1, 0
}

class ShippedVehicle : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedVehicle, EveryRowsKeyIsReadFromTheFile) {
  FolderProvenance prov;
  const Vehicle v = ReadVehicle(Shipped(GetParam()), &prov);
  int found = 0;
  for (const QuantityRow& r : QuantityRows(v)) {
    ASSERT_TRUE(prov.count(r.file)) << r.name << ": " << r.file;
    const bool has = prov[r.file].count(r.key) > 0;
    found += has;
    EXPECT_TRUE(has || Optional(r)) << r.name << ": key " << r.key << " not read from " << r.file;
  }
  EXPECT_GT(found, 20);
}

// Values just outside a row's range (file units), one per bounded side.
std::vector<double> JustOutside(const Interval& range) {
  std::vector<double> out;
  if (std::isfinite(range.min))
    out.push_back(range.min_open ? range.min : range.min - 1e-6 * std::max(1.0, std::abs(range.min)));
  if (std::isfinite(range.max))
    out.push_back(range.max_open ? range.max : range.max + 1e-6 * std::max(1.0, std::abs(range.max)));
  return out;
}

TEST_P(ShippedVehicle, ReaderRangeIsTheTableRange) {
  const Vehicle v = ReadVehicle(Shipped(GetParam()));
  std::set<std::string> checked;
  for (const QuantityRow& r : QuantityRows(v)) {
    // One plane of each attribute is enough.
    if (r.file == "planes.yaml" && r.index > 0) continue;
    for (const double bad : JustOutside(r.range)) {
      Vehicle w = v;
      QuantityRef(w, r) = bad / r.file_factor;
      const fs::path out = Scratch(r.name);
      try {
        WriteVehicleFolder(Shipped(GetParam()), w, {VehicleQuantityKey(r.name, w, "out of range")}, out);
        ADD_FAILURE() << r.name << " = " << bad << " was accepted";
      } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(r.range.Describe()), std::string::npos) << r.name << ": " << what;
        if (!r.why.empty()) {
          EXPECT_NE(what.find(r.why), std::string::npos) << r.name << ": " << what;
        }
        EXPECT_NE(what.find(r.file), std::string::npos) << what;
      }
      fs::remove_all(out);
      checked.insert(r.name);
    }
  }
  for (const char* n : {"pitch_ratio", "wake_fraction", "mass_kg", "planes[0].offset_deg",
           "planes[0].lift_slope_per_rad"})
    EXPECT_TRUE(checked.count(n)) << n;
}

TEST_P(ShippedVehicle, WriterRoundTripOfEveryRow) {
  const Vehicle v = ReadVehicle(Shipped(GetParam()));
  Vehicle w = v;
  std::vector<CalibratedQuantity> cal;
  std::vector<QuantityRow> rows;
  std::set<std::string> keys;
  for (const QuantityRow& r : QuantityRows(v)) {
    if (r.field == QuantityField::kHullPrime && r.name != "Xuu" && r.name != "Zstar") continue;
    // A value inside the range, away from the declared one: 2 % up, or +0.001 from zero.
    double file_value = FileValue(v, r);
    file_value =
        file_value == 0 ? 0.001 : file_value * (r.range.Contains(file_value * 1.02) ? 1.02 : 0.98);
    ASSERT_TRUE(r.range.Contains(file_value)) << r.name;
    QuantityRef(w, r) = file_value / r.file_factor;
    rows.push_back(r);
    if (keys.insert(r.file + ":" + r.key).second)
      cal.push_back(VehicleQuantityKey(r.name, w, "round trip of " + r.name));
  }
  const fs::path out = Scratch("round_trip");
  WriteVehicleFolder(Shipped(GetParam()), w, cal, out);
  FolderProvenance prov;
  const Vehicle back = ReadVehicle(out, &prov);
  for (const QuantityRow& r : rows) {
    EXPECT_NEAR(FileValue(back, r), FileValue(w, r), 1e-12 * std::max(1.0, std::abs(FileValue(w, r))))
        << r.name;
    EXPECT_NE(FileValue(back, r), FileValue(v, r)) << r.name;
    EXPECT_EQ(prov[r.file][r.key].source, Source::kCalibration) << r.name;
  }
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Vehicles, ShippedVehicle, ::testing::Values("theseus", "remus100", "minimal"));

TEST(QuantityTable, NamesAreUniqueAndEveryPatternExpands) {
  const Vehicle v = ReadVehicle(Shipped("theseus"));
  std::set<std::string> names;
  for (const QuantityRow& r : QuantityRows(v)) {
    EXPECT_TRUE(names.insert(r.name).second) << r.name;
    EXPECT_EQ(r.key.find('*'), std::string::npos) << r.key;
  }
  EXPECT_EQ(names.count("cb_y"), 1u);
  EXPECT_EQ(names.count("Mq"), 1u);
  EXPECT_EQ(names.count("planes[" + std::to_string(v.planes.size() - 1) + "].effectiveness"), 1u);
  EXPECT_FALSE(FindQuantity("no_such_quantity", v));
  EXPECT_THROW(QuantityAt("mass.yaml", "no_such_key"), std::logic_error);
}

}  // namespace
}  // namespace simauv
