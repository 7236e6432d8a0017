// identify/term_search: effects no fixed-list candidate names, hidden in a truth vehicle folder,
// flown by core's mission runner (the `simauv simulate` path) and logged with seeded AR(1)
// noise, are named from the residual wrench and removed by the output-error refit.
#include "identify/term_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <cstdlib>
#include <random>

#include "identify/synthetic_logs.h"
#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"
#include "tests/identify/truth_logs.h"
#include "tests/heavy_test.h"

namespace simauv::identify {
namespace {

namespace fs = std::filesystem;
const fs::path kTheseus = test::TheseusFolder();

using test::Gains;
using test::Theseus;

// A copy of the theseus folder with one line appended to one file: the truth vehicle.
Vehicle TruthFolder(const std::string& tag, const std::string& file, const std::string& line) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("term_search_truth_" + tag);
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator(kTheseus))
    if (e.is_regular_file()) fs::copy_file(e.path(), dir / e.path().filename());
  if (!file.empty()) {
    std::ofstream out(dir / file, std::ios::app);
    out << line << "\n";
  }
  return ReadVehicle(dir);
}

// Three runs at three speeds, headings and depths (depth and speed must vary across runs
// for a depth-dependent buoyancy and a speed-dependent force to separate), 2 Hz.
SyntheticLogOptions Runs() {
  SyntheticLogOptions o;
  o.runs = {{1.5, 0, 20, 150}, {2.0, 180, 100, 150}, {1.8, 90, 180, 150}};
  o.output_interval_s = 0.5;
  o.plane_noise_rad = 0;
  o.rpm_noise = 0;
  return o;
}

constexpr double kAr1 = 0.7;  // lag-1 correlation of the sensor noise

// The noise-free flight with seeded AR(1) noise of the realistic sigmas (made here, not by
// the identifier's generator), plus white noise on the plane angles and rpm.
std::vector<LoggedRun> WithColouredNoise(std::vector<LoggedRun> runs, unsigned long seed) {
  return test::WithAr1Noise(std::move(runs), kAr1, RealisticNoise(), 0.02 / kDegPerRad, seed);
}

std::string Describe(const TermSearch& s) {
  std::string out = s.skipped;
  for (const auto& t : s.selected) {
    out += "\n  " + t.term + ": " + t.statement;
    for (const auto& c : t.confusable) out += "\n    confusable: " + c;
  }
  for (const auto& r : s.rejected) out += "\n  rejected " + r;
  return out;
}

struct Outcome {
  TermSearch search;
  LogFitResult base;
};

Outcome FlyAndSearch(const Vehicle& truth, unsigned long seed) {
  const SyntheticLog log = MakeSyntheticLog(truth, Gains(), Runs());
  EXPECT_TRUE(log.ok) << log.message;
  const LogProblem P(Theseus(), Environment{}, WithColouredNoise(log.clean, seed), LogFitOptions{});
  Outcome o;
  o.base = P.FitWithNoise({});  // the fixed-list pass with every candidate excluded
  o.search = SearchResidualTerms(P, o.base, TermSearchOptions{});
  // The figures for the README (printed, never a pass condition).
  std::cout << "[figures] search " << o.search.wall_s << " s, " << o.search.samples << " points, N_eff "
            << o.search.n_eff << ", selected " << o.search.selected.size() << Describe(o.search) << "\n";
  if (std::getenv("TERM_SEARCH_DEBUG") != nullptr) {
    std::cout << "[debug] bic_empty " << o.search.bic_empty << " loo_empty " << o.search.loo_empty
              << "\n";
    for (int k = 0; k < 6; ++k)
      std::cout << "[debug] " << kDofNames[k] << " rms " << o.search.rms_before[k] << " sigma "
                << o.search.sigma[k] << "\n";
    for (const auto& p : o.search.path) {
      std::cout << "[debug] " << p.source << " bic " << p.bic << " loo " << p.loo << ":";
      for (const auto& t : p.terms) std::cout << " " << t;
      std::cout << "\n";
    }
  }
  for (const auto& t : o.search.selected)
    std::cout << "[figures] " << t.term << " regression " << t.value << " +- " << t.sigma << ", refit "
              << t.refit_value << " +- " << t.refit_sigma << "\n";
  for (int c = 0; c < kNumLogChannels; ++c)
    if (o.search.stats_before[c].n > 0)
      std::cout << "[figures] " << kChannelNames[c] << " rms "
                << o.search.stats_before[c].rms * kChannelFileFactor[c] << " -> "
                << o.search.stats_after[c].rms * kChannelFileFactor[c] << " " << kChannelUnits[c]
                << " (noise " << RealisticNoise()[c] * kChannelFileFactor[c] << ")\n";
  return o;
}

const SelectedTerm* Find(const TermSearch& s, const std::string& term) {
  for (const auto& t : s.selected)
    if (t.term == term) return &t;
  return nullptr;
}

// The refit's channel RMS against the noise: within `factor` of the AR(1) noise sigma.
void ExpectAtNoise(const TermSearch& s, std::initializer_list<Channel> channels, double factor) {
  const auto sigma = RealisticNoise();
  for (Channel c : channels)
    EXPECT_LT(s.stats_after[c].rms, factor * sigma[c])
        << kChannelNames[c] << " before " << s.stats_before[c].rms << " after " << s.stats_after[c].rms;
}

// The integral-form residual against a second model: on a noise-free flight of a vehicle with
// 10 % less thrust, the declared vehicle's residual X in each window is the missing thrust,
// -0.1 of the truth's propeller force averaged over the window (truth: 0.9 of the declared).
TEST(InverseDynamics, ResidualIsTheMissingForceOfTheTruthVehicle) {
  Vehicle truth = Theseus();
  truth.propulsion.thrust_factor = 0.9;
  SyntheticLogOptions o = Runs();
  o.runs = {{1.8, 0, 50, 90}};
  const SyntheticLog log = MakeSyntheticLog(truth, Gains(), o);
  ASSERT_TRUE(log.ok) << log.message;
  const InverseData d =
      SmoothTrajectory(log.clean, Theseus(), SensorOffsets<double>{}, InverseDynamicsOptions{});
  ASSERT_TRUE(d.skipped.empty()) << d.skipped;
  ASSERT_GE(d.samples.size(), 10u);
  for (const InverseSample& s : d.samples) {
    double missing = 0;  // -(declared - truth) propeller X, window mean
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      DynamicsOutputs<double> out;
      StateDerivative<double>(truth, Environment{}, s.x[k], s.cmd[k], &out);
      missing += s.w[k] * (out.tau_prop(0) - out.tau_prop(0) / 0.9);
    }
    ASSERT_GT(std::abs(missing), 5.0);  // N: a tenth of the thrust
    const Vec6T<double> r = ResidualWrench(Theseus(), s);
    EXPECT_NEAR(r(0), missing, 0.05 * std::abs(missing)) << "window at " << s.t_s << " s";
  }
}

// A speed log 5 % high, a depth sensor 3 % high and a tachometer 4 % high, declared in the
// sensor model (as an accepted scale-factor effect puts them there): the inverse dynamics
// takes them out, so each window's residual wrench is the one of the true readings (before,
// the term search read the scaled channels as the vehicle's speed, depth and shaft speed).
TEST(InverseDynamics, DeclaredSensorScaleFactorsAreTakenOutOfTheLoggedChannels) {
  SyntheticLogOptions o = Runs();
  o.runs = {{1.8, 0, 50, 60}};
  const SyntheticLog log = MakeSyntheticLog(Theseus(), Gains(), o);
  ASSERT_TRUE(log.ok) << log.message;
  std::vector<LoggedRun> scaled = log.clean;
  for (LoggedRun& r : scaled) {
    for (int c : {kChU, kChV, kChW})
      for (double& v : r.y[c]) v *= 1.05;
    for (double& v : r.y[kChDepth]) v *= 1.03;
    for (double& v : r.rpm) v *= 1.04;
  }
  SensorOffsets<double> sensors;
  sensors.speed_scale = 1.05;
  sensors.depth_scale = 1.03;
  sensors.rpm_scale = 1.04;
  const InverseData truth = SmoothTrajectory(log.clean, Theseus(), {}, InverseDynamicsOptions{});
  const InverseData taken = SmoothTrajectory(scaled, Theseus(), sensors, InverseDynamicsOptions{});
  const InverseData ignored = SmoothTrajectory(scaled, Theseus(), {}, InverseDynamicsOptions{});
  ASSERT_EQ(truth.samples.size(), taken.samples.size());
  ASSERT_GE(truth.samples.size(), 5u);
  double worst_ignored = 0;
  for (std::size_t i = 0; i < truth.samples.size(); ++i) {
    const Vec6T<double> a = ResidualWrench(Theseus(), truth.samples[i]);
    const Vec6T<double> b = ResidualWrench(Theseus(), taken.samples[i]);
    const Vec6T<double> c = ResidualWrench(Theseus(), ignored.samples[i]);
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(b(k), a(k), 1e-6 * (1 + std::abs(a(k)))) << i << " " << k;
    worst_ignored = std::max(worst_ignored, std::abs(c(0) - a(0)));
  }
  EXPECT_GT(worst_ignored, 5.0);  // N: ignoring them is a large axial force
}

TEST(TermSearch, ThrustLossIsNamedAsThrustOrItsConfusableDrag) {
  const Vehicle truth = TruthFolder("thrust", "propulsion.yaml",
      "thrust_factor: {value: 0.90, source: assumption, note: \"test truth: 10 % thrust loss\"}");
  ASSERT_DOUBLE_EQ(truth.propulsion.thrust_factor, 0.90);
  const Outcome o = FlyAndSearch(truth, 11);
  ASSERT_TRUE(o.search.ran) << o.search.skipped;
  const SelectedTerm* t = Find(o.search, "thrust_factor");
  const SelectedTerm* d = Find(o.search, "Xuu");
  ASSERT_TRUE(t != nullptr || d != nullptr) << Describe(o.search);
  if (t != nullptr) {
    EXPECT_NEAR(t->refit_value, 0.90, 0.02) << Describe(o.search);
  } else {
    // Named as drag: then thrust must be stated as its confusable partner.
    bool stated = false;
    for (const auto& c : d->confusable) stated = stated || c.rfind("thrust_factor", 0) == 0;
    EXPECT_TRUE(stated) << Describe(o.search);
  }
  ExpectAtNoise(o.search, {kChU, kChStw}, 2.0);
}

TEST(TermSearch, WeakerBowPlanesAreNamedWithTheirLiftRatio) {
  SIMAUV_HEAVY_TEST();  // lighter: TermSearch.ThrustLoss...
  Vehicle truth = TruthFolder("bow", "", "");
  for (auto& p : truth.planes)
    if (p.name.rfind("bow", 0) == 0) p.effectiveness = 0.7;
  const Outcome o = FlyAndSearch(truth, 12);
  ASSERT_TRUE(o.search.ran) << o.search.skipped;
  const SelectedTerm* t = Find(o.search, "bow.effectiveness");
  ASSERT_NE(t, nullptr) << Describe(o.search);
  EXPECT_NEAR(t->refit_value, 0.70, 0.03) << Describe(o.search);
  ExpectAtNoise(o.search, {kChPitch, kChDepth, kChQ}, 2.0);
}

TEST(TermSearch, DepthDependentBuoyancyIsNamedAsHullCompression) {
  SIMAUV_HEAVY_TEST();  // lighter: TermSearch.ThrustLoss...
  // 2e-5 m^3 per metre: 2 kg of buoyancy lost per 100 m.
  const Vehicle truth = TruthFolder("compression", "mass.yaml",
      "volume_loss_m3_per_m: {value: 2.0e-5, source: assumption, note: \"test truth\"}");
  ASSERT_DOUBLE_EQ(truth.mass.volume_loss_m3_per_m, 2.0e-5);
  const Outcome o = FlyAndSearch(truth, 13);
  ASSERT_TRUE(o.search.ran) << o.search.skipped;
  const SelectedTerm* t = Find(o.search, "volume_loss_m3_per_m");
  ASSERT_NE(t, nullptr) << Describe(o.search);
  EXPECT_NEAR(t->refit_value, 2.0e-5, 0.3e-5) << Describe(o.search);
  ExpectAtNoise(o.search, {kChPitch, kChDepth, kChW}, 2.0);
}

TEST(TermSearch, DeclaredVehicleWithColouredNoiseAddsNothing) {
  SIMAUV_HEAVY_TEST();  // lighter: TermSearch.ThrustLoss...
  for (unsigned long seed : {21ul, 22ul}) {
    const Outcome o = FlyAndSearch(Theseus(), seed);
    ASSERT_TRUE(o.search.ran) << o.search.skipped;
    EXPECT_TRUE(o.search.selected.empty()) << "seed " << seed << Describe(o.search);
  }
}

}  // namespace
}  // namespace simauv::identify
