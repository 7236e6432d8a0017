// Identify as one typed result: a quantity added to the table by one row (cb_y) refit on a
// synthetic log, the merge rule of two fits, and the identification's files written and
// read back.
#include "identify/identification.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "identify/synthetic_logs.h"
#include "missions/control_reader.h"
#include "missions/identification_io.h"
#include "missions/input_error.h"
#include "missions/output_files.h"
#include "missions/vehicle_reader.h"
#include "tests/heavy_test.h"

namespace simauv::identify {
namespace {

namespace fs = std::filesystem;

const fs::path kTheseus = fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus";
constexpr double kTrueCbY = 0.003;  // m: buoyancy 3 mm to starboard, a roll bias

const Vehicle& Theseus() {
  static const Vehicle v = ReadVehicle(kTheseus);
  return v;
}

// The identification of cb_y from a synthetic log whose truth has it shifted.
struct CbYCase {
  std::vector<LoggedRun> runs;
  Identification id;
};

const CbYCase& CbY() {
  static const CbYCase c = [] {
    const ControllerGains gains = ReadControllerGains(kTheseus, Theseus());
    SyntheticLogOptions o;
    o.runs = {{1.5, 0, 50, 90}, {2.0, 180, 50, 90}};
    o.noise = RealisticNoise();
    o.truth = {{"cb_y", kTrueCbY}};
    const SyntheticLog log = MakeSyntheticLog(Theseus(), gains, o);
    EXPECT_TRUE(log.ok) << log.message;
    IdentifyOptions opt;
    opt.vehicle = "theseus";
    opt.vehicle_folder = kTheseus.string();
    opt.logs = {"synthetic_cb_y.csv"};
    opt.fit = "cb_y";
    opt.defs = {ResolveParameter("cb_y", Theseus())};
    opt.effects.max_effects = 0;
    CbYCase out{log.runs, Identify(Theseus(), gains, log.runs, {}, opt)};
    return out;
  }();
  return c;
}

TEST(IdentifyQuantityTable, CbYAddedByOneRowIsRefitOnASyntheticLog) {
  // The same fit (CbY()) runs under the sanitizers in IdentificationIo.WrittenFolderReadsBack.
  SIMAUV_HEAVY_TEST();
  const ParameterDef d = ResolveParameter("cb_y", Theseus());
  EXPECT_EQ(d.kind, ParameterKind::kQuantity);
  EXPECT_EQ(d.unit, "m");
  EXPECT_EQ(d.quantities, std::vector<std::string>{"cb_y"});
  const Identification& id = CbY().id;
  ASSERT_TRUE(id.ok) << id.failure;
  ASSERT_EQ(id.values.size(), 1u);
  const IdentifiedValue& v = id.values[0];
  EXPECT_GT(v.sigma, 0);
  // The truth within 4 sigmas (N_eff-inflated) or 10 %, whichever is wider (RK4 vs CVODE).
  EXPECT_NEAR(v.value, kTrueCbY, std::max(4 * v.sigma, 0.1 * kTrueCbY));
  EXPECT_DOUBLE_EQ(id.corrected.mass.cb_m(1), v.value);
  ASSERT_EQ(id.calibrated.size(), 1u);
  EXPECT_EQ(id.calibrated[0].quantity, "cb_y");
}

TEST(IdentifyMerge, AQuantityFoundByBothFitsIsAppliedOnceAtTheJointEstimate) {
  IdentifiedValue a, b, c;
  a.def = ResolveParameter("Xuu", Theseus());
  a.value = -0.0010, a.sigma = 1e-4, a.data = "logs";
  b = a;
  b.value = -0.0013, b.sigma = 2e-4, b.data = "steady";
  c.def = ResolveParameter("pitch_ratio", Theseus());
  c.value = 0.9, c.sigma = 0.01, c.data = "steady";
  const std::vector<IdentifiedValue> m = MergeValues({a}, {b, c});
  ASSERT_EQ(m.size(), 2u);
  // Inverse-variance weights 1e8 and 2.5e7: (-0.0010 * 4 - 0.0013) / 5.
  EXPECT_NEAR(m[0].value, -0.00106, 1e-12);
  EXPECT_NEAR(m[0].sigma, 1 / std::sqrt(1e8 + 2.5e7), 1e-15);
  EXPECT_NEAR(m[0].def.FileValue(m[0].s), m[0].value, 1e-15);
  EXPECT_EQ(m[0].data, "logs + steady");
  EXPECT_EQ(m[1].data, "steady");
  EXPECT_DOUBLE_EQ(m[1].value, 0.9);
}

TEST(IdentificationIo, WrittenFolderReadsBack) {
  const CbYCase& c = CbY();
  const fs::path out = fs::temp_directory_path() / "simauv_identification_io";
  fs::remove_all(out);
  WriteIdentification(out, c.id, c.runs);
  const StoredIdentification s = ReadIdentification(out);
  EXPECT_EQ(s.status, "done");
  EXPECT_EQ(s.vehicle, Theseus().name);
  EXPECT_TRUE(s.has_logs);
  EXPECT_FALSE(s.has_steady);
  ASSERT_EQ(s.fitted.size(), 1u);
  EXPECT_EQ(s.fitted[0].name, "cb_y");
  EXPECT_EQ(s.fitted[0].unit, "m");
  EXPECT_DOUBLE_EQ(s.fitted[0].value, c.id.values[0].value);
  EXPECT_GT(s.rms_before.at("roll_deg"), s.rms_after.at("roll_deg"));
  EXPECT_EQ(s.calibrated_quantities, std::vector<std::string>{"mass.yaml:cb_m"});
  EXPECT_EQ(s.vehicle_folder, (out / "vehicle").string());
  // The corrected folder: the value, and a note with the fitted sigma.
  FolderProvenance prov;
  const Vehicle back = ReadVehicle(out / "vehicle", &prov);
  EXPECT_DOUBLE_EQ(back.mass.cb_m(1), c.id.corrected.mass.cb_m(1));
  const std::string note = prov["mass.yaml"]["cb_m"].note;
  EXPECT_EQ(prov["mass.yaml"]["cb_m"].source, Source::kCalibration);
  char sigma[64];
  std::snprintf(sigma, sizeof sigma, "(sigma %.5g)", c.id.values[0].sigma);
  EXPECT_NE(note.find(sigma), std::string::npos) << note;
  // predictions.csv: a header of measured / before / after triples and one line per sample.
  std::ifstream in(out / "predictions.csv");
  std::string header, line;
  std::getline(in, header);
  EXPECT_NE(header.find("roll_measured_deg,roll_before_deg,roll_after_deg"), std::string::npos)
      << header;
  std::size_t lines = 0;
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, c.runs[0].size() + c.runs[1].size());
  fs::remove_all(out);
}

TEST(IdentificationIo, AnotherKindOfReportIsRefused) {
  const fs::path out = fs::temp_directory_path() / "simauv_identification_io_kind";
  fs::remove_all(out);
  WriteFileAtomically(out / "report.json", "{\"kind\": \"simulation\"}\n");
  try {
    ReadIdentification(out);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("identification"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadIdentification(out / "missing"), InputError);
  fs::remove_all(out);
}

}  // namespace
}  // namespace simauv::identify
