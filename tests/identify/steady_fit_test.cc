// The steady fit with control.yaml parameters: a steady table flown by the real closed loop
// (RunMission: CVODE, the discrete control computer) with a known pitch correction is refit
// to it by the fit's trim model, and the corrected vehicle folder's control.yaml reads back
// with the refit value; the registry resolves and applies every control.yaml name.
#include "identify/steady_fit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>

#include "core/dynamics.h"
#include "core/mission.h"
#include "core/state.h"
#include "identify/identification.h"
#include "missions/control_reader.h"
#include "missions/identification_io.h"
#include "missions/vehicle_reader.h"

namespace simauv::identify {
namespace {

namespace fs = std::filesystem;

const fs::path kTheseus = fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus";
constexpr double kRadPerDegree = std::numbers::pi / 180;
// Truth: 2.2 deg of pitch correction; control.yaml (the fit's start) has 1 deg.
constexpr double kTruePitchCorrectionDeg = 2.2;
// The table's sigmas: the spread of Table 1's means (pitch 0.12-0.18 deg, rpm 2.1).
constexpr double kSpeedSigma = 0.02, kRpmSigma = 1.0, kPitchSigmaDeg = 0.1;
// Flown this long before the average (the depth integral's time constant G/I is 50 s), then
// averaged over the last kAverageS.
constexpr double kFlightS = 1200, kAverageS = 200;

const Vehicle& Theseus() {
  static const Vehicle v = ReadVehicle(kTheseus);
  return v;
}

const ControllerGains& FileGains() {
  static const ControllerGains g = ReadControllerGains(kTheseus, Theseus());
  return g;
}

// One row of a steady table: level flight at `stw_mps` over ground (still water) held by
// the vehicle's control computer with `gains`, averaged once settled.
SteadyRun FlyRow(const ControllerGains& gains, double stw_mps) {
  MissionSpec spec;
  spec.name = "steady row";
  spec.start_depth_m = 50;
  spec.start_stw_mps = stw_mps;
  spec.mode = NavigationMode::kPilot;
  TimedSetPoints sp;
  sp.set_points.depth_m = 50;
  sp.set_points.sog_mps = stw_mps;
  spec.schedule = {sp};
  spec.output_interval_s = 2;
  spec.stop.max_time_s = kFlightS;
  const MissionResult r = RunMission(Theseus(), gains, spec);
  EXPECT_TRUE(r.ok) << r.message;
  double n = 0, rpm = 0, pitch = 0, stw = 0;
  for (const MissionSample& s : r.samples) {
    if (s.t_s < kFlightS - kAverageS) continue;
    using I = StateIndex;
    const Eigen::Vector3d e =
        EulerFromQuaternion<double>(s.x(I::kQw), s.x(I::kQx), s.x(I::kQy), s.x(I::kQz));
    const Eigen::Matrix3d R =
        RotationFromQuaternion<double>(s.x(I::kQw), s.x(I::kQx), s.x(I::kQy), s.x(I::kQz));
    rpm += 60 * s.x(I::kPropN);
    pitch += e(1);
    stw += (R * s.x.segment<3>(I::kU)).head<2>().norm();
    ++n;
  }
  SteadyRun row;
  row.label = "flown at " + std::to_string(stw_mps);
  row.sog_setpoint_mps = stw_mps;
  row.stw_mps = stw / n;
  row.stw_sigma_mps = kSpeedSigma;
  row.rpm = rpm / n;
  row.rpm_sigma = kRpmSigma;
  row.has_pitch = true;
  row.pitch_rad = pitch / n;
  row.pitch_sigma_rad = kPitchSigmaDeg * kRadPerDegree;
  row.depth_m = 50;
  return row;
}

const std::vector<SteadyRun>& FlownTable() {
  static const std::vector<SteadyRun> rows = [] {
    ControllerGains truth = FileGains();
    truth.pitch_correction_rad = kTruePitchCorrectionDeg * kRadPerDegree;
    std::vector<SteadyRun> out;
    for (double v : {1.5, 2.0, 2.5}) out.push_back(FlyRow(truth, v));
    return out;
  }();
  return rows;
}

TEST(SteadyFitControl, PitchCorrectionOfAClosedLoopFlownTableIsRecoveredWithinItsSigma) {
  const std::vector<ParameterDef> defs = {
      ResolveParameter("control.pitch_correction_deg", Theseus(), FileGains())};
  ASSERT_EQ(defs[0].kind, ParameterKind::kControl);
  EXPECT_DOUBLE_EQ(defs[0].FileValue(0), 1.0) << "the reference is control.yaml's value";
  const SteadyFitResult f =
      FitSteadyRuns(Theseus(), FileGains(), FlownTable(), defs, SteadyFitOptions{});
  ASSERT_TRUE(f.ok) << f.message;
  ASSERT_EQ(f.parameters.size(), 1u);
  const FittedParameter& p = f.parameters[0];
  EXPECT_GT(p.sigma, 0);
  EXPECT_LT(p.sigma, 0.2) << "three rows at 0.1 deg determine it";
  EXPECT_NEAR(p.value, kTruePitchCorrectionDeg, p.sigma) << "sigma " << p.sigma;
  // It explains the table: the pitch error falls from about 1.2 deg to well inside its sigma.
  for (const SteadyChannelError& e : f.errors)
    if (e.channel == "pitch") {
      EXPECT_GT(std::abs(e.bias_before), 0.5);
      EXPECT_LT(e.rms_after, 0.5 * kPitchSigmaDeg);
    }
}

TEST(SteadyFitControl, CorrectedControlYamlReadsBackWithTheRefitValue) {
  IdentifyOptions o;
  o.vehicle = "theseus";
  o.vehicle_folder = kTheseus.string();
  o.steady = "flown_table.csv";
  o.fit = "control.pitch_correction_deg";
  o.defs = {ResolveParameter("control.pitch_correction_deg", Theseus(), FileGains())};
  o.effects.max_effects = 0;
  const Identification id = Identify(Theseus(), FileGains(), {}, FlownTable(), o);
  ASSERT_TRUE(id.ok) << id.failure;
  ASSERT_EQ(id.values.size(), 1u);
  const double fitted_deg = id.values[0].value;
  EXPECT_DOUBLE_EQ(id.corrected_gains.pitch_correction_rad * 180 / std::numbers::pi, fitted_deg);
  std::random_device random;
  const fs::path out =
      fs::temp_directory_path() / ("simauv_steady_fit_control_" + std::to_string(random()));
  WriteIdentification(out, id, {});
  ProvenanceMap prov;
  const ControllerGains back = ReadControllerGains(out / "vehicle", Theseus(), &prov);
  EXPECT_NEAR(back.pitch_correction_rad, id.corrected_gains.pitch_correction_rad, 1e-12);
  EXPECT_NE(back.pitch_correction_rad, FileGains().pitch_correction_rad);
  EXPECT_EQ(back.feedback, FileGains().feedback) << "only the refit quantity changes";
  const Provenance& p = prov.at("pitch_correction_deg");
  EXPECT_EQ(p.source, Source::kCalibration);
  char sigma[64];
  std::snprintf(sigma, sizeof sigma, "(sigma %.5g)", id.values[0].sigma);
  EXPECT_NE(p.note.find(sigma), std::string::npos) << p.note;
  EXPECT_EQ(ReadIdentification(out).calibrated_quantities,
      std::vector<std::string>{"control.yaml:pitch_correction_deg"});
  fs::remove_all(out);
}

TEST(ControlParameters, RegistryKnowsResolvesAndAppliesEveryControlName) {
  const std::vector<std::string> known = KnownParameterNames(Theseus());
  std::vector<ParameterDef> defs;
  for (const QuantityRow& r : ControlQuantityRows()) {
    EXPECT_NE(std::find(known.begin(), known.end(), r.name), known.end()) << r.name;
    defs.push_back(ResolveParameter(r.name, Theseus(), FileGains()));
    EXPECT_EQ(defs.back().kind, ParameterKind::kControl) << r.name;
    EXPECT_EQ(defs.back().unit, r.unit) << r.name;
    EXPECT_DOUBLE_EQ(defs.back().FileValue(0), ControlValue(FileGains(), r) * r.file_factor) << r.name;
  }
  // One solver unit of each: every gain moves by its scale, the vehicle does not move.
  const std::vector<double> s(defs.size(), 1.0);
  ControllerGains g = FileGains();
  ApplyControlParameters(defs, s.data(), -1, &g);
  for (std::size_t k = 0; k < defs.size(); ++k)
    EXPECT_DOUBLE_EQ(ControlValue(g, defs[k].quantity), defs[k].reference + defs[k].scale)
        << defs[k].name;
  const Vehicle v = VehicleWithValues(Theseus(), defs, s);
  EXPECT_EQ(v.mass.mass_kg, Theseus().mass.mass_kg);
  EXPECT_EQ(v.hull.prime, Theseus().hull.prime);
  // The sign senses bound the solver: the sternplane's pitch gain stops at 0.
  const ParameterDef pitch =
      ResolveParameter("control.feedback.sternplane.pitch", Theseus(), FileGains());
  EXPECT_EQ(pitch.lower, 0.0);
  EXPECT_EQ(pitch.unit, "rad/rad");
  // Without the gains a control name is refused, saying why; a typo names the nearest.
  EXPECT_THROW(ResolveParameter("control.pitch_correction_deg", Theseus()), std::invalid_argument);
  try {
    ResolveParameter("control.pitch_corection_deg", Theseus(), FileGains());
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(
        std::string(e.what()).find("did you mean 'control.pitch_correction_deg'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace simauv::identify
