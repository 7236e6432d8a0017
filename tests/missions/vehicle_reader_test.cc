// Tests of the vehicle-folder reader: the fixture's values, the writer's round trip, and
// one message per kind of bad input.
#include "missions/vehicle_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/hull_coefficients.h"
#include "missions/input_error.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;

constexpr double kDeg = std::numbers::pi / 180.0;

fs::path FixtureFolder() { return fs::path(SIMAUV_TEST_DATA_DIR) / "vehicles" / "minimal"; }

std::string ReadText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A copy of the fixture in a fresh temporary folder, removed when the test ends; the
// broken variants are made by editing one line of the copy.
class ScratchVehicle {
 public:
  ScratchVehicle() {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    std::random_device random;
    dir_ = fs::temp_directory_path() / ("simauv_" + std::string(test->test_suite_name()) + "_" +
                                           test->name() + "_" + std::to_string(random()));
    fs::create_directories(dir_);
    fs::copy(FixtureFolder(), dir_, fs::copy_options::recursive);
  }
  ~ScratchVehicle() {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  ScratchVehicle(const ScratchVehicle&) = delete;
  ScratchVehicle& operator=(const ScratchVehicle&) = delete;

  const fs::path& dir() const { return dir_; }

  // Replaces the single occurrence of `from` in `file` by `to`; returns the 1-based line
  // where `from` started.
  int Edit(const std::string& file, const std::string& from, const std::string& to) {
    std::string text = ReadText(dir_ / file);
    const std::size_t at = text.find(from);
    if (at == std::string::npos || text.find(from, at + 1) != std::string::npos) {
      ADD_FAILURE() << "'" << from << "' is not in " << file << " exactly once";
      return 0;
    }
    const int line = LineAt(text, at);
    text.replace(at, from.size(), to);
    std::ofstream(dir_ / file, std::ios::binary | std::ios::trunc) << text;
    return line;
  }

  // 1-based line of the single occurrence of `text` in `file`.
  int Line(const std::string& file, const std::string& text) const {
    const std::string content = ReadText(dir_ / file);
    const std::size_t at = content.find(text);
    if (at == std::string::npos) ADD_FAILURE() << "'" << text << "' is not in " << file;
    return LineAt(content, at);
  }

  // The `FILE:LINE` a message starts with.
  std::string At(const std::string& file, int line) const {
    return (dir_ / file).string() + ":" + std::to_string(line);
  }

 private:
  static int LineAt(const std::string& text, std::size_t at) {
    int line = 1;
    for (std::size_t i = 0; i < at && i < text.size(); ++i) line += text[i] == '\n';
    return line;
  }

  fs::path dir_;
};

// The what() of the InputError that reading `folder` throws.
std::string ReadError(const fs::path& folder) {
  try {
    ReadVehicle(folder);
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not an InputError: ") + e.what();
  }
  return "no error";
}

TEST(InputError, MessageNamesFileLineKeyValueAndExpectation) {
  const InputError e("propulsion.yaml", 5, "propeller.pitch_ratio", "1.6",
      "a number in [0.5, 1.4] (Wageningen B-series range)");
  EXPECT_STREQ(e.what(),
      "propulsion.yaml:5: key 'propeller.pitch_ratio' = 1.6: expected a number in "
      "[0.5, 1.4] (Wageningen B-series range)");
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key(), "propeller.pitch_ratio");
  EXPECT_STREQ(InputError("mass.yaml", 0, "mass_kg", "", "a quantity").what(),
      "mass.yaml: key 'mass_kg' is missing: expected a quantity");
}

TEST(VehicleReader, FixtureReadsWithUnitsConverted) {
  FolderProvenance provenance;
  const Vehicle v = ReadVehicle(FixtureFolder(), &provenance);
  EXPECT_EQ(v.name, "minimal");
  EXPECT_EQ(v.folder, FixtureFolder().string());

  EXPECT_EQ(v.hull.length_m, 2.0);
  EXPECT_EQ(v.hull.rho_ref_kgpm3, 1025.0);
  EXPECT_EQ(v.hull.prime[HullIdx("Zw")], -0.020);
  EXPECT_EQ(v.hull.prime[HullIdx("Xudot")], -0.00049);
  EXPECT_EQ(v.hull.prime[HullIdx("Zwabsw")], 0.0) << "a derivative not listed is zero";
  ASSERT_EQ(v.hull.station_x_m.size(), 7u);
  EXPECT_EQ(v.hull.station_x_m.back(), -1.0);
  EXPECT_EQ(v.hull.station_diameter_m[2], 0.2);
  EXPECT_EQ(v.hull.station_cd[6], 1.1);
  EXPECT_EQ(v.hull.crossflow_scale, 1.0);

  ASSERT_EQ(v.planes.size(), 4u);
  const PlaneT<double>& upper = v.planes[0];
  EXPECT_EQ(upper.name, "upper_rudder");
  EXPECT_DOUBLE_EQ(upper.dihedral_rad, -std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(v.planes[3].dihedral_rad, std::numbers::pi);
  EXPECT_DOUBLE_EQ(upper.stall_rad, 18 * kDeg);
  EXPECT_DOUBLE_EQ(upper.max_deflection_rad, 25 * kDeg);
  EXPECT_DOUBLE_EQ(upper.max_rate_radps, 20 * kDeg);
  EXPECT_EQ(upper.position_m, Vec3(-0.85, 0.0, -0.15));
  EXPECT_EQ(upper.natural_frequency_radps, 12.0);
  EXPECT_EQ(upper.offset_rad, 0.0);
  EXPECT_EQ(upper.effectiveness, 1.0);

  EXPECT_EQ(v.mode_names[0], "normal");
  EXPECT_EQ(v.mode_names[2], "stern_depth");
  EXPECT_EQ(v.mixing[0](1, kRudder), -1.0);
  EXPECT_EQ(v.mixing[0](3, kRollCommand), 0.5);
  EXPECT_EQ(v.mixing[2](3, kBowplane), -0.5);
  EXPECT_TRUE(v.mixing[1].bottomRows(kMaxPlanes - 4).isZero()) << "rows past the planes";

  const PropulsionT<double>& a = v.propulsion;
  EXPECT_EQ(a.diameter_m, 0.16);
  EXPECT_EQ(a.blades, 3);
  EXPECT_EQ(a.pitch_ratio, 0.9);
  EXPECT_EQ(a.rotation, 1);
  EXPECT_EQ(a.motor_base_speed_rpm, 1200.0) << "rpm stays rpm";
  EXPECT_EQ(a.motor_speed_max_rpm, 1500.0);
  EXPECT_EQ(a.gear_efficiency, 0.98);
  EXPECT_EQ(a.position_m, Vec3(-1.02, 0.0, 0.0));

  EXPECT_EQ(v.mass.mass_kg, 52.3);
  EXPECT_EQ(v.mass.cg_m, Vec3(0.0, 0.0, 0.01));
  EXPECT_EQ(v.mass.inertia_cg_kgm2(1, 1), 15.0);
  EXPECT_EQ(v.mass.fore.name, "fore");
  EXPECT_EQ(v.mass.aft.position_m, Vec3(-0.6, 0.0, 0.0));
  EXPECT_EQ(v.mass.aft.initial_fill_kg, 0.5);
  EXPECT_EQ(v.mass.payload_kg, 1.0);

  EXPECT_EQ(v.power.battery_capacity_J, 3.6e6) << "1 kWh";
  EXPECT_EQ(v.power.initial_soc, 0.95);
  EXPECT_EQ(v.power.hotel_W, 30.0);

  const Provenance& wake = provenance.at("propulsion.yaml").at("hull_interaction.wake_fraction");
  EXPECT_EQ(wake.source, Source::kEmpirical);
  EXPECT_EQ(wake.note, "Taylor, slender body of revolution");
  EXPECT_EQ(provenance.at("hydrodynamics.yaml").at("crossflow").source, Source::kEmpirical);
  EXPECT_EQ(provenance.at("planes.yaml").at("planes[2].area_m2").note, "0.10 m chord, 0.12 m span");
  EXPECT_EQ(provenance.at("mass.yaml").at("inertia_kgm2").line, 6);
}

TEST(VehicleReader, LeftRotationIsMinusOne) {
  ScratchVehicle v;
  v.Edit("propulsion.yaml", "value: right", "value: left");
  EXPECT_EQ(ReadVehicle(v.dir()).propulsion.rotation, -1);
}

TEST(VehicleReader, HullGeometryReadsAndIsOptional) {
  ProvenanceMap provenance;
  const std::optional<HullGeometry> g = ReadHullGeometry(FixtureFolder(), &provenance);
  ASSERT_TRUE(g.has_value());
  EXPECT_EQ(g->length_m, 2.0);
  EXPECT_EQ(g->x_m.size(), 7u);
  EXPECT_EQ(g->diameter_m[3], 0.2);
  EXPECT_EQ(g->crossflow_cd, 1.1);
  EXPECT_EQ(g->axial_cd, -1.0) << "absent: Hoerner's estimate";
  EXPECT_EQ(g->roughness_allowance, 0.0004);
  EXPECT_EQ(provenance.at("crossflow_cd").source, Source::kPublic);

  ScratchVehicle v;
  fs::remove(v.dir() / "geometry.yaml");
  EXPECT_FALSE(ReadHullGeometry(v.dir()).has_value());
}

TEST(VehicleReader, WrittenHydrodynamicsReadsBackEqual) {
  ScratchVehicle v;
  HullT<double> hull = ReadVehicle(v.dir()).hull;
  // Values without a short decimal form test the shortest round-trip formatting.
  hull.prime[HullIdx("Mq")] = -1.0 / 3.0;
  hull.prime[HullIdx("Zwabsw")] = 1e-17;
  hull.station_cd[2] = 0.1 + 0.2;
  hull.crossflow_scale = 1.25;
  hull.friction_area_m2 = 1.0 / 7.0;
  hull.friction_roughness = 0.0002;
  const std::map<std::string, std::string> notes = {
      {"Zw", "Hoerner \"body lift\", \\ and a tab\t"}, {"Xvv", "zero but estimated"}};
  WriteHydrodynamicsYaml(hull, notes, v.dir() / "hydrodynamics.yaml");

  FolderProvenance provenance;
  const HullT<double> back = ReadVehicle(v.dir(), &provenance).hull;
  EXPECT_EQ(back.length_m, hull.length_m);
  EXPECT_EQ(back.rho_ref_kgpm3, hull.rho_ref_kgpm3);
  for (int i = 0; i < kNumHullTerms; ++i) {
    EXPECT_EQ(back.prime[i], hull.prime[i]) << kHullTerms[i].name;
  }
  EXPECT_EQ(back.station_x_m, hull.station_x_m);
  EXPECT_EQ(back.station_diameter_m, hull.station_diameter_m);
  EXPECT_EQ(back.station_cd, hull.station_cd);
  EXPECT_EQ(back.crossflow_scale, hull.crossflow_scale);
  EXPECT_EQ(back.friction_area_m2, hull.friction_area_m2);
  EXPECT_EQ(back.friction_roughness, hull.friction_roughness);

  const ProvenanceMap& p = provenance.at("hydrodynamics.yaml");
  EXPECT_EQ(p.at("derivatives.Zw").source, Source::kEmpirical);
  EXPECT_EQ(p.at("derivatives.Zw").note, notes.at("Zw"));
  EXPECT_EQ(p.at("derivatives.Xvv").source, Source::kEmpirical);
  EXPECT_EQ(p.at("derivatives.Yv").source, Source::kAssumption) << "no method note";
  EXPECT_EQ(p.count("derivatives.Xqq"), 0u) << "zero without a note is left out";

  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(v.dir())) ++files;
  EXPECT_EQ(files, 8) << "no temporary file is left behind";
}

TEST(VehicleReader, FailedWriteLeavesThePreviousFile) {
  ScratchVehicle v;
  const fs::path file = v.dir() / "hydrodynamics.yaml";
  const std::string before = ReadText(file);
  HullT<double> hull = ReadVehicle(v.dir()).hull;
  hull.prime[HullIdx("Yv")] = std::nan("");
  EXPECT_THROW(WriteHydrodynamicsYaml(hull, {}, file), std::invalid_argument);
  EXPECT_EQ(ReadText(file), before);

  hull.prime[HullIdx("Yv")] = -0.02;
  EXPECT_THROW(
      WriteHydrodynamicsYaml(hull, {}, v.dir() / "no_such_folder" / "h.yaml"), std::runtime_error);
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(v.dir())) ++files;
  EXPECT_EQ(files, 8);
}

// --- One test per kind of bad input: the whole message is the specification. ----------

TEST(VehicleReaderError, UnknownKeyNamesTheNearestKnownKey) {
  ScratchVehicle v;
  const int line = v.Edit("planes.yaml", "  - name: lower_rudder",
      "    effectivness: {value: 0.9, source: calibration}\n"
      "  - name: lower_rudder");
  EXPECT_EQ(ReadError(v.dir()),
      v.At("planes.yaml", line) +
          ": key 'planes[0].effectivness' = {value: 0.9, source: calibration}: expected a "
          "known key (did you mean 'effectiveness'?)");
}

TEST(VehicleReaderError, UnknownKeyWithoutNearNameListsTheKnownKeys) {
  ScratchVehicle v;
  const int line =
      v.Edit("power.yaml", "initial_soc:", "colour: {value: 3, source: assumption}\ninitial_soc:");
  EXPECT_EQ(ReadError(v.dir()),
      v.At("power.yaml", line) +
          ": key 'colour' = {value: 3, source: assumption}: expected one of the known "
          "keys: battery_capacity_kWh, initial_soc, hotel_W, drive_efficiency, "
          "distribution_efficiency");
}

TEST(VehicleReaderError, MissingKey) {
  ScratchVehicle v;
  v.Edit("propulsion.yaml",
      "  thrust_deduction: {value: 0.10, source: empirical, note: \"Taylor, slender body of "
      "revolution\"}\n",
      "");
  EXPECT_EQ(ReadError(v.dir()),
      v.At("propulsion.yaml", v.Line("propulsion.yaml", "hull_interaction:")) +
          ": key 'hull_interaction.thrust_deduction' is missing: expected a quantity "
          "{value: <number>, source: ...}");
}

TEST(VehicleReaderError, MisspeltKeyIsMissingWithAHint) {
  ScratchVehicle v;
  const int line = v.Edit("propulsion.yaml", "pitch_ratio:", "pich_ratio:");
  EXPECT_EQ(
      ReadError(v.dir()), v.At("propulsion.yaml", v.Line("propulsion.yaml", "propeller:")) +
                              ": key 'propeller.pitch_ratio' is missing: expected a quantity {value: "
                              "<number>, source: ...} (is 'pich_ratio' on line " +
                              std::to_string(line) + " a misspelling?)");
}

TEST(VehicleReaderError, DuplicateKey) {
  ScratchVehicle v;
  const int first = v.Line("mass.yaml", "mass_kg:");
  v.Edit("mass.yaml", "cg_m:", "mass_kg: {value: 50, source: assumption}\ncg_m:");
  EXPECT_EQ(ReadError(v.dir()),
      v.At("mass.yaml", first + 1) +
          ": key 'mass_kg' = {value: 50, source: assumption}: expected each key once "
          "(first given on line " +
          std::to_string(first) + ")");
}

TEST(VehicleReaderError, DuplicateKeyInsideAQuantity) {
  ScratchVehicle v;
  const int line = v.Edit(
      "power.yaml", "{value: 30, source: assumption,", "{value: 30, source: assumption, value: 40,");
  EXPECT_EQ(ReadError(v.dir()),
      v.At("power.yaml", line) +
          ": key 'hotel_W.value' = 40: expected each key once (first given on line " +
          std::to_string(line) + ")");
}

TEST(VehicleReaderError, StringWhereANumberIsExpected) {
  ScratchVehicle v;
  const int line = v.Edit("power.yaml", "{value: 30,", "{value: thirty,");
  EXPECT_EQ(ReadError(v.dir()),
      v.At("power.yaml", line) + ": key 'hotel_W' = thirty: expected a number >= 0, not text");
}

TEST(VehicleReaderError, QuotedNumberIsAString) {
  ScratchVehicle v;
  const int line = v.Edit("power.yaml", "{value: 30,", "{value: \"30\",");
  EXPECT_EQ(ReadError(v.dir()), v.At("power.yaml", line) +
                                    ": key 'hotel_W' = \"30\": expected a number >= 0, not a "
                                    "quoted string");
}

TEST(VehicleReaderError, ScalarWhereAListIsExpected) {
  ScratchVehicle v;
  const int line = v.Edit("mass.yaml", "{value: [0.0, 0.0, 0.01],", "{value: 0.01,");
  EXPECT_EQ(ReadError(v.dir()), v.At("mass.yaml", line) +
                                    ": key 'cg_m' = 0.01: expected a list of 3 numbers, not a "
                                    "single value");
}

TEST(VehicleReaderError, ListOfWrongLength) {
  ScratchVehicle v;
  const int line = v.Edit("mass.yaml", "{value: [0.0, 0.0, 0.01],", "{value: [0.0, 0.01],");
  EXPECT_EQ(ReadError(v.dir()), v.At("mass.yaml", line) +
                                    ": key 'cg_m' = [0.0, 0.01]: expected a list of 3 numbers "
                                    "(found 2)");
}

TEST(VehicleReaderError, BareValueWhereAQuantityIsExpected) {
  ScratchVehicle v;
  const int line =
      v.Edit("power.yaml", "initial_soc: {value: 0.95, source: assumption}", "initial_soc: 0.95");
  EXPECT_EQ(ReadError(v.dir()), v.At("power.yaml", line) +
                                    ": key 'initial_soc' = 0.95: expected a quantity {value: "
                                    "<number>, source: ...}, not a bare value");
}

TEST(VehicleReaderError, MissingSource) {
  ScratchVehicle v;
  const int line = v.Edit(
      "power.yaml", "initial_soc: {value: 0.95, source: assumption}", "initial_soc: {value: 0.95}");
  EXPECT_EQ(ReadError(v.dir()),
      v.At("power.yaml", line) +
          ": key 'initial_soc' = {value: 0.95}: expected a quantity with a 'source': one "
          "of paper, public, empirical, calibration, assumption, derived");
}

TEST(VehicleReaderError, BadSource) {
  ScratchVehicle v;
  const int line = v.Edit("power.yaml", "{value: 30, source: assumption,", "{value: 30, source: guess,");
  EXPECT_EQ(ReadError(v.dir()),
      v.At("power.yaml", line) +
          ": key 'hotel_W.source' = guess: expected one of paper, public, empirical, "
          "calibration, assumption, derived");
}

TEST(VehicleReaderError, NegativeMass) {
  ScratchVehicle v;
  const int line = v.Edit("mass.yaml", "{value: 52.3,", "{value: -52.3,");
  EXPECT_EQ(
      ReadError(v.dir()), v.At("mass.yaml", line) + ": key 'mass_kg' = -52.3: expected a number > 0");
}

TEST(VehicleReaderError, PitchRatioOutsideBSeries) {
  ScratchVehicle v;
  const int line = v.Edit("propulsion.yaml", "pitch_ratio: {value: 0.9", "pitch_ratio: {value: 1.6");
  EXPECT_EQ(
      ReadError(v.dir()), v.At("propulsion.yaml", line) +
                              ": key 'propeller.pitch_ratio' = 1.6: expected a number in [0.5, 1.4] "
                              "(Wageningen B-series range)");
}

TEST(VehicleReaderError, TankFullerThanItsCapacity) {
  ScratchVehicle v;
  const int line = v.Edit("mass.yaml", "initial_fill_kg: {value: 0.5, source: assumption}\npayload",
      "initial_fill_kg: {value: 1.5, source: assumption}\npayload");
  EXPECT_EQ(ReadError(v.dir()),
      v.At("mass.yaml", line) +
          ": key 'tanks.aft.initial_fill_kg' = 1.5: expected a number in [0, 1] (no more "
          "than tanks.aft.capacity_kg)");
}

TEST(VehicleReaderError, NonFiniteNumber) {
  for (const std::string value : {".nan", ".inf", "-.Inf", "1e999", "nan"}) {
    ScratchVehicle v;
    const int line = v.Edit("mass.yaml", "{value: 0.0530,", "{value: " + value + ",");
    EXPECT_EQ(ReadError(v.dir()),
        v.At("mass.yaml", line) + ": key 'volume_m3' = " + value + ": expected a finite number");
  }
}

TEST(VehicleReaderError, NonMonotonicStations) {
  ScratchVehicle v;
  const int line = v.Edit("hydrodynamics.yaml", "[1.0, 0.9, 0.7, 0.0,", "[1.0, 0.9, 0.7, 0.8,");
  EXPECT_EQ(
      ReadError(v.dir()), v.At("hydrodynamics.yaml", line) +
                              ": key 'crossflow.x_m' = [1.0, 0.9, 0.7, 0.8, -0.5, -0.8, -1.0]: expected "
                              "strictly decreasing numbers (x_m[3] = 0.8 follows x_m[2] = 0.7)");
}

TEST(VehicleReaderError, StationListsOfUnequalLength) {
  ScratchVehicle v;
  const int line =
      v.Edit("hydrodynamics.yaml", "[1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1]", "[1.1, 1.1, 1.1]");
  EXPECT_EQ(ReadError(v.dir()),
      v.At("hydrodynamics.yaml", line) +
          ": key 'crossflow.cd' = [1.1, 1.1, 1.1]: expected a list of 7 numbers, as many "
          "as 'crossflow.x_m' (found 3)");
}

TEST(VehicleReaderError, UnknownDerivativeNamesTheNearest) {
  ScratchVehicle v;
  const int line = v.Edit("hydrodynamics.yaml", "  Yvdot:", "  Yvdt:");
  const std::string m = ReadError(v.dir());
  EXPECT_EQ(m.substr(0, m.find(" = ")), v.At("hydrodynamics.yaml", line) + ": key 'derivatives.Yvdt'");
  EXPECT_NE(m.find(": expected a derivative named in core/hull_coefficients.h (did you mean "
                   "'Yvdot'?)"),
      std::string::npos)
      << m;
}

TEST(VehicleReaderError, InertiaNotPositiveDefinite) {
  ScratchVehicle v;
  v.Edit("mass.yaml", "[[0.30, 0.0, 0.0],", "[[-0.30, 0.0, 0.0],");
  const std::string m = ReadError(v.dir());
  EXPECT_EQ(m.substr(0, m.find(" = ")),
      v.At("mass.yaml", v.Line("mass.yaml", "inertia_kgm2:")) + ": key 'inertia_kgm2'");
  EXPECT_NE(m.find(": expected a symmetric positive-definite matrix (smallest eigenvalue -0.3)"),
      std::string::npos)
      << m;
}

TEST(VehicleReaderError, MixingRowMissingForAPlane) {
  ScratchVehicle v;
  v.Edit("planes.yaml", "      port_sternplane:      [0, -1, -0.5, 0]\n", "");
  EXPECT_EQ(ReadError(v.dir()),
      v.At("planes.yaml", v.Line("planes.yaml", "no bow planes") + 1) +
          ": key 'modes[2].mixing.port_sternplane' is missing: expected a list of 4 numbers");
}

TEST(VehicleReaderError, YamlSyntaxError) {
  ScratchVehicle v;
  const int line =
      v.Edit("planes.yaml", "{value: -90, source: assumption}", "{value: -90, source: assumption");
  const std::string m = ReadError(v.dir());
  // yaml-cpp notices the unclosed flow mapping at the start of the next line.
  EXPECT_EQ(m.substr(0, m.find(": expected")), v.At("planes.yaml", line + 1)) << m;
  EXPECT_NE(m.find(": expected valid YAML (yaml-cpp: "), std::string::npos) << m;
}

TEST(VehicleReaderError, MissingFile) {
  ScratchVehicle v;
  fs::remove(v.dir() / "power.yaml");
  EXPECT_EQ(ReadError(v.dir()),
      (v.dir() / "power.yaml").string() + ": expected a readable file (it does not exist)");
  EXPECT_EQ(ReadError(v.dir() / "nowhere"),
      (v.dir() / "nowhere").string() +
          ": expected a vehicle folder holding vehicle.yaml, hydrodynamics.yaml, "
          "planes.yaml, propulsion.yaml, mass.yaml, power.yaml");
}

}  // namespace
}  // namespace simauv
