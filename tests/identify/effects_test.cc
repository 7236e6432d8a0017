// identify/: synthetic truth + Monte Carlo, effect detection, the clean log, identifiability,
// Table 1, and the corrected vehicle folder.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>

#include "identify/effects.h"
#include "identify/synthetic_logs.h"
#include "missions/control_reader.h"
#include "missions/trials_reader.h"
#include "missions/vehicle_reader.h"
#include "tests/identify/truth_logs.h"
#include "missions/vehicle_writer.h"
#include "tests/heavy_test.h"

namespace simauv::identify {
namespace {

namespace fs = std::filesystem;

const fs::path kTheseus = test::TheseusFolder();

using test::Gains;
using test::Theseus;

// Two short runs at two speeds on reciprocal headings, each with depth, heading and speed steps.
SyntheticLogOptions ShortRuns(double seconds) {
  SyntheticLogOptions o;
  o.runs = {{1.5, 0, 50, seconds}, {2.0, 180, 50, seconds}};
  o.noise = RealisticNoise();
  o.output_interval_s = 0.5;
  return o;
}

std::vector<SteadyRun> Table1() {
  const SteadyRunTable t = ReadSteadyRuns(fs::path(SIMAUV_DATA_DIR) / "trials" / "theseus_table1.csv");
  std::vector<SteadyRun> rows;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    rows.push_back(SteadyRunFromValues("row", t.rows[i], t.line[i]));
  return rows;
}

TEST(IdentifyLogFit, RecoversKnownParametersAndSigmasMatchSpreadOverSeeds) {
  SIMAUV_HEAVY_TEST();  // lighter: IdentifyEffects cg_x
  // One truth (friction area 5 % high, cg 4 mm forward), 20 noise seeds; the fit uses the
  // true sigmas.
  constexpr int kSeeds = 20;
  constexpr double kSigmaRatioTolerance = 0.30;  // the 30 %
  SyntheticLogOptions o = ShortRuns(90);
  for (double& s : o.noise)
    s *= 3;  // noisier than realistic: sigmas well above the discretisation error
  const double true_area = 1.05 * Theseus().hull.friction_area_m2;
  o.truth = {{"friction_area_m2", true_area}, {"cg_x", 0.004}};
  const SyntheticLog truth = MakeSyntheticLog(Theseus(), Gains(), o);
  ASSERT_TRUE(truth.ok) << truth.message;
  const std::vector<ParameterDef> defs = {
      ResolveParameter("friction_area_m2", Theseus()), ResolveParameter("cg_x", Theseus())};
  const double true_value[2] = {true_area, 0.004};
  std::vector<std::vector<double>> est(2);
  std::vector<std::vector<double>> sig(2);
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const LogProblem P(Theseus(), Environment{}, AddNoise(truth.clean, o, 1000 + seed), LogFitOptions{});
    const LogFitResult r = P.Fit(defs, nullptr, o.noise);
    ASSERT_TRUE(r.ok) << r.message;
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(r.parameters[k].value, true_value[k], 3 * r.parameters[k].sigma)
          << defs[k].name << " seed " << seed;
      est[k].push_back(r.parameters[k].value);
      sig[k].push_back(r.parameters[k].sigma);
    }
  }
  for (int k = 0; k < 2; ++k) {
    const double mean = std::accumulate(est[k].begin(), est[k].end(), 0.0) / kSeeds;
    double var = 0;
    for (double e : est[k]) var += (e - mean) * (e - mean);
    const double spread = std::sqrt(var / (kSeeds - 1));
    const double sigma = std::accumulate(sig[k].begin(), sig[k].end(), 0.0) / kSeeds;
    EXPECT_NEAR(spread / sigma, 1.0, kSigmaRatioTolerance)
        << defs[k].name << ": spread " << spread << " sigma " << sigma;
  }
}

struct EffectCase {
  std::string parameter;  // registry name injected
  double value;           // file units
  std::string effect;     // library name expected
};

// So that test listings show the case, not its bytes.
void PrintTo(const EffectCase& c, std::ostream* os) { *os << c.parameter << " = " << c.value; }

class IdentifyEffects : public ::testing::TestWithParam<EffectCase> {};

TEST_P(IdentifyEffects, InjectedEffectIsFoundAndEstimated) {
  const EffectCase& c = GetParam();
  if (c.parameter != "cg_x") SIMAUV_HEAVY_TEST();  // lighter: the cg_x case
  SyntheticLogOptions o = ShortRuns(120);
  o.truth = {{c.parameter, c.value}};
  const SyntheticLog log = MakeSyntheticLog(Theseus(), Gains(), o);
  ASSERT_TRUE(log.ok) << log.message;
  const LogProblem P(Theseus(), Environment{}, log.runs, LogFitOptions{});
  EffectSearchOptions eo;
  eo.max_effects = 2;
  const LogEffectSearch s = SearchLogEffects(P, {}, eo);
  ASSERT_FALSE(s.added.empty()) << "nothing added for " << c.parameter;
  EXPECT_EQ(s.added[0].name, c.effect);
  bool found = false;
  for (const AddedEffect& e : s.added)
    for (const FittedParameter& p : e.parameters)
      if (p.label.rfind(c.parameter, 0) == 0) {
        found = true;
        // Within 5 inflated sigmas or 10 % of the truth, whichever is wider (model discretisation).
        EXPECT_NEAR(p.value, c.value, std::max(5 * p.sigma_inflated, 0.1 * std::abs(c.value)))
            << p.label;
      }
  EXPECT_TRUE(found) << c.parameter;
}

INSTANTIATE_TEST_SUITE_P(Library, IdentifyEffects,
    ::testing::Values(EffectCase{"cg_x", 0.004, "longitudinal cg offset (static trim)"},
        EffectCase{"cg_y", 0.002, "lateral cg offset"},
        EffectCase{"net_weight_kg", 20, "net weight-buoyancy offset"},
        EffectCase{"current_north_mps", 0.1, "ocean current"},
        EffectCase{"towed_drag_m2", 0.05, "added drag (towed float or wire)"},
        EffectCase{"pitch_offset_deg", 0.5, "pitch sensor offset"},
        EffectCase{"roll_offset_deg", 0.5, "roll sensor offset"},
        EffectCase{"heading_offset_deg", 1.0, "heading sensor offset"},
        EffectCase{"sternplane.offset_deg", 0.5, "sternplane zero offset"},
        EffectCase{"tail.effectiveness", 0.8, "sternplane effectiveness change"}),
    [](const ::testing::TestParamInfo<EffectCase>& info) {
      std::string n = info.param.parameter;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

TEST(IdentifyEffectsClean, CleanLogAddsNoEffect) {
  const SyntheticLog log = MakeSyntheticLog(Theseus(), Gains(), ShortRuns(120));
  ASSERT_TRUE(log.ok) << log.message;
  const LogProblem P(Theseus(), Environment{}, log.runs, LogFitOptions{});
  const LogEffectSearch s = SearchLogEffects(P, {}, EffectSearchOptions{});
  for (const AddedEffect& e : s.added)
    ADD_FAILURE() << "added on the clean log: " << e.name << " (" << e.evidence << ")";
}

TEST(IdentifySteady, CollinearDragAndPitchRatioTriggerTheWarning) {
  const std::vector<ParameterDef> defs = {
      ResolveParameter("friction_area_m2", Theseus()), ResolveParameter("pitch_ratio", Theseus())};
  const SteadyFitResult r = FitSteadyRuns(Theseus(), Gains(), Table1(), defs, SteadyFitOptions{});
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_TRUE(r.identifiability.warned);
  const std::string& combo = r.identifiability.weakest_combination;
  EXPECT_NE(combo.find("friction_area_m2"), std::string::npos) << combo;
  EXPECT_NE(combo.find("pitch_ratio"), std::string::npos) << combo;
  // A prior on P/D (the paper's 6 % fit, +-3 %) makes it identifiable.
  std::vector<ParameterDef> with_prior = defs;
  with_prior[1].prior = Prior{1.06, 0.03};
  const SteadyFitResult p = FitSteadyRuns(Theseus(), Gains(), Table1(), with_prior, SteadyFitOptions{});
  EXPECT_FALSE(p.identifiability.warned);
  EXPECT_TRUE(std::isfinite(p.parameters[0].sigma));
}

TEST(IdentifySteady, Table1PitchResidualIsTracedAndReduced) {
  const std::vector<ParameterDef> defs = {ResolveParameter("friction_area_m2", Theseus())};
  const SteadyEffectSearch s =
      SearchSteadyEffects(Theseus(), Gains(), Table1(), defs, SteadyFitOptions{}, EffectSearchOptions{});
  ASSERT_TRUE(s.final.ok) << s.final.message;
  ASSERT_FALSE(s.added.empty());
  double before = 0, after = 0;
  for (const auto& e : s.final.errors)
    if (e.channel == "pitch") before = e.rms_before, after = e.rms_after;
  EXPECT_GT(before, 1.0);  // deg: the model misses the trials' pitch by more than a degree
  EXPECT_LT(after, 0.5 * before);
}

TEST(IdentifyVehicleWriter, CorrectedFolderReadsBackWithProvenance) {
  Vehicle v = Theseus();
  v.hull.prime[HullIdx("Xuu")] = -0.0013;
  v.hull.prime[HullIdx("Zstar")] = 1e-5;  // absent from the source file: inserted
  v.mass.cg_m(0) = 0.009;
  v.planes[2].offset_rad = 0.01;
  v.hull.friction_area_m2 = 41.96;
  const fs::path out = fs::temp_directory_path() / "simauv_identify_writer";
  fs::remove_all(out);
  WriteVehicleFolder(kTheseus, v,
      {VehicleQuantityKey("Xuu", v, "refit from log A"), VehicleQuantityKey("Zstar", v, "refit"),
          VehicleQuantityKey("cg_x", v, "cg refit"),
          VehicleQuantityKey("planes[2].offset_deg", v, "offset refit"),
          VehicleQuantityKey("friction_area_m2", v, "friction refit")},
      out);
  FolderProvenance prov;
  const Vehicle back = ReadVehicle(out, &prov);
  EXPECT_DOUBLE_EQ(back.hull.prime[HullIdx("Xuu")], -0.0013);
  EXPECT_DOUBLE_EQ(back.hull.prime[HullIdx("Zstar")], 1e-5);
  EXPECT_DOUBLE_EQ(back.hull.friction_area_m2, 41.96);
  EXPECT_EQ(prov["hydrodynamics.yaml"]["friction_area_m2"].note, "friction refit");
  EXPECT_DOUBLE_EQ(back.mass.cg_m(0), 0.009);
  EXPECT_NEAR(back.planes[2].offset_rad, 0.01, 1e-12);
  EXPECT_EQ(prov["hydrodynamics.yaml"]["derivatives.Xuu"].source, Source::kCalibration);
  EXPECT_EQ(prov["hydrodynamics.yaml"]["derivatives.Xuu"].note, "refit from log A");
  // Untouched quantities keep their source and note.
  FolderProvenance orig;
  ReadVehicle(kTheseus, &orig);
  EXPECT_EQ(prov["hydrodynamics.yaml"]["derivatives.Zw"].note,
      orig["hydrodynamics.yaml"]["derivatives.Zw"].note);
  EXPECT_EQ(prov["propulsion.yaml"]["propeller.pitch_ratio"].source,
      orig["propulsion.yaml"]["propeller.pitch_ratio"].source);
  EXPECT_TRUE(fs::exists(out / "control.yaml"));
}

// The search's leave-one-run-out figure from the information matrix (one Gauss-Newton step per
// fold) against the exact one (refit without each run, then the run's own states and per-run
// parameters refit).  Exact for a model linear in its parameters; the segment states and
// these parameters are nearly linear over their fitted changes.  Band: 1e-4 of the figure
// and 1e-3 of the difference between the two models (what the search compares); measured
// 2e-7 and 1e-6 (3 runs x 120 s, cg_x, then cg_x + a current per run).
TEST(IdentifyEffectsLeaveOneRunOut, FromInformationAgreesWithExactRefits) {
  SIMAUV_HEAVY_TEST();  // exact refits per run; lighter: IdentifyEffects cg_x
  SyntheticLogOptions o;
  o.runs = {{1.5, 0, 50, 120}, {2.0, 120, 50, 120}, {1.8, 240, 50, 120}};
  o.noise = RealisticNoise();
  o.output_interval_s = 0.5;
  o.truth = {{"cg_x", 0.004}, {"current_north_mps", 0.08}};
  const SyntheticLog log = MakeSyntheticLog(Theseus(), Gains(), o);
  ASSERT_TRUE(log.ok) << log.message;
  const LogProblem P(Theseus(), Environment{}, log.runs, LogFitOptions{});
  const std::vector<ParameterDef> small = P.Expand({ResolveParameter("cg_x", Theseus())});
  std::vector<ParameterDef> rich = small;
  for (const char* n : {"current_north_mps", "current_east_mps"})
    for (const ParameterDef& d : P.Expand({ResolveParameter(n, Theseus())})) rich.push_back(d);
  const LogFitResult a = P.FitWithNoise(small);
  ASSERT_TRUE(a.ok) << a.message;
  const LogFitResult b = P.Fit(rich, nullptr, a.sigma);
  ASSERT_TRUE(b.ok) << b.message;
  const double approx_a = LeaveOneRunOutChi2(P, small, a, a.sigma, false);
  const double exact_a = LeaveOneRunOutChi2(P, small, a, a.sigma, true);
  const double approx_b = LeaveOneRunOutChi2(P, rich, b, a.sigma, false);
  const double exact_b = LeaveOneRunOutChi2(P, rich, b, a.sigma, true);
  std::printf("LOO cg_x: approx %.3f exact %.3f; cg_x + current: approx %.3f exact %.3f\n", approx_a,
      exact_a, approx_b, exact_b);
  EXPECT_NEAR(approx_a / exact_a, 1.0, 1e-4);
  EXPECT_NEAR(approx_b / exact_b, 1.0, 1e-4);
  // The search's comparison: the current lowers the held-out chi-square, by nearly the same.
  ASSERT_LT(exact_b, exact_a);
  EXPECT_NEAR((approx_a - approx_b) / (exact_a - exact_b), 1.0, 1e-3);
}

}  // namespace
}  // namespace simauv::identify
