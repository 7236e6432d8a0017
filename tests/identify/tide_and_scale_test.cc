// Issue 11's last two fixed-list effects on logs identify did not make: a tide (a current
// changing linearly in time) and a speed-log scale factor.  The truth is flown closed loop by
// core's RunMission (CVODE) in water with the tide (core's Environment), or logged by a speed
// log that reads 5 % high; seeded AR(1) sensor noise is added by the test (truth_logs.h).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "core/units.h"
#include "identify/effects.h"
#include "identify/residual_analysis.h"
#include "tests/identify/truth_logs.h"
#include "tests/heavy_test.h"

namespace simauv::identify {
namespace {

using test::Theseus;

// Realistic coloured sensor noise (the level of simulated_logs_test.cc): AR(1), phi 0.6 per
// sample, 0.5 m position, 0.02 m depth, 0.05 deg roll/pitch, 0.1 deg heading, 0.01 m/s
// velocity, 0.02 deg/s rates, 0.02 m/s speeds; 0.05 deg on the planes.
std::vector<LoggedRun> Noisy(std::vector<LoggedRun> runs, unsigned long seed) {
  const double d = 1 / kDegPerRad;
  const std::array<double, kNumLogChannels> sigma = {0.5, 0.5, 0.02, 0.05 * d, 0.05 * d, 0.1 * d, 0.01,
      0.01, 0.01, 0.02 * d, 0.02 * d, 0.02 * d, 0.02, 0.02};
  return test::WithAr1Noise(std::move(runs), 0.6, sigma, 0.05 * d, seed);
}

std::string Added(const LogEffectSearch& s) {
  std::string a;
  for (const AddedEffect& e : s.added) a += e.name + " (" + e.evidence + "); ";
  for (const EffectDecision& d : s.decisions)
    a += "\n  round " + std::to_string(d.round) + " " + d.effect + ": " + d.reason;
  return a;
}

// The figures of a run for the README (printed, never a pass condition).
void Print(const LogEffectSearch& s, std::initializer_list<int> channels) {
  for (const AddedEffect& e : s.added) {
    std::cout << "added: " << e.name << ": " << e.statement << "\n";
    for (const FittedParameter& p : e.parameters)
      std::cout << "  " << p.label << " = " << p.value << " +- " << p.sigma_inflated << " " << p.unit
                << "\n";
  }
  for (const Confusion& c : s.confusions) std::cout << "confusion: " << c.statement << "\n";
  for (int c : channels)
    std::cout << kChannelNames[c] << " RMS " << s.before.stats[c].rms * kChannelFileFactor[c] << " -> "
              << s.final.stats[c].rms * kChannelFileFactor[c] << " " << kChannelUnits[c] << "\n";
}

const AddedEffect* Find(const LogEffectSearch& s, const std::string& name) {
  for (const AddedEffect& e : s.added)
    if (e.name == name) return &e;
  return nullptr;
}

const FittedParameter* Param(const AddedEffect& e, const std::string& label) {
  for (const FittedParameter& p : e.parameters)
    if (p.label == label) return &p;
  return nullptr;
}

// (a) A tide of 0.1 m/s per hour towards north over 30 min of runs (four 300 s legs, 200 s
// apart on the log's clock; 0.03 m/s north at the middle of the trials, so 0.005 -> 0.055 m/s).
// The per-run "ocean current" could follow it only in steps; the tide is one current and one
// rate for the day.  It must be found with the right rate (within 2 sigma), and the ground
// channels' error must fall to the noise.
TEST(IdentifyTide, LinearTideOverThirtyMinutesIsFoundWithItsRate) {
  SIMAUV_HEAVY_TEST();  // lighter: IdentifyEffectsClean (effects_test.cc)
  const double rate_mps_per_h = 0.1, c_mid = 0.03, T = 300, gap = 200;
  Environment water;
  water.current_rate_N_mps2 = Eigen::Vector3d(rate_mps_per_h / kSecondsPerHour, 0, 0);
  water.current_N_mps = Eigen::Vector3d(c_mid, 0, 0);
  water.current_reference_time_s = 0.5 * (4 * T + 3 * gap);  // the middle of the clock span
  const std::vector<LoggedRun> runs = Noisy(test::FlyFourLegs(Theseus(), water, T, gap), 31);
  const LogProblem P(Theseus(), Environment{}, runs, LogFitOptions{});
  const LogEffectSearch s = SearchLogEffects(P, {}, EffectSearchOptions{});
  Print(s, {kChSog, kChNorth, kChEast});
  const AddedEffect* tide = Find(s, "tide (current changing linearly in time)");
  ASSERT_NE(tide, nullptr) << Added(s);
  const FittedParameter* rn = Param(*tide, "current_rate_north_mps_per_h");
  const FittedParameter* re = Param(*tide, "current_rate_east_mps_per_h");
  ASSERT_TRUE(rn && re) << Added(s);
  EXPECT_NEAR(rn->value, rate_mps_per_h, 2 * rn->sigma_inflated) << tide->statement;
  EXPECT_NEAR(re->value, 0.0, 2 * re->sigma_inflated) << tide->statement;
  EXPECT_LT(rn->sigma_inflated, 0.5 * rate_mps_per_h) << "the rate is determined";
  if (const FittedParameter* cn = Param(*tide, "tide_north_mps")) {
    EXPECT_NEAR(cn->value, c_mid, std::max(2 * cn->sigma_inflated, 0.005)) << tide->statement;
  }
  EXPECT_NE(tide->statement.find("towards"), std::string::npos) << tide->statement;
  // Error to the noise: the SOG residual within 25 % of the 0.02 m/s put in.
  EXPECT_LT(s.final.stats[kChSog].rms, 1.25 * 0.02) << "before " << s.before.stats[kChSog].rms;
  const ResidualAnalysis after = AnalyseResiduals(s.final);
  EXPECT_TRUE(after.unexplained.empty());
}

// (b) The speed log (DVL water track u, v, w and the STW) reads 5 % high on the declared
// vehicle's flight.  The scale factor must be found (or named in a confusable pair), and the
// water-speed channels' error fall to the noise.
TEST(IdentifySensorScale, FivePercentSpeedLogScaleIsFound) {
  // lighter: IdentifyEffectsClean.CleanLogAddsNoEffect, whose search considers the speed-log
  // scale candidate on the same machinery (CI's hour under the sanitizers)
  SIMAUV_HEAVY_TEST();
  std::vector<LoggedRun> runs = test::FlyFourLegs(Theseus(), Environment{}, 150);
  for (LoggedRun& r : runs)
    for (int c : {kChU, kChV, kChW, kChStw})
      for (double& v : r.y[c]) v *= 1.05;
  runs = Noisy(std::move(runs), 32);
  const LogProblem P(Theseus(), Environment{}, runs, LogFitOptions{});
  const LogEffectSearch s = SearchLogEffects(P, {}, EffectSearchOptions{});
  Print(s, {kChU, kChStw, kChSog});
  const AddedEffect* log = Find(s, "speed log scale factor");
  bool named = log != nullptr;
  for (const Confusion& c : s.confusions)
    named = named || c.other == "speed log scale factor" || c.effect == "speed log scale factor";
  ASSERT_TRUE(named) << Added(s);
  if (log) {
    const FittedParameter& p = log->parameters.at(0);
    EXPECT_NEAR(p.value, 1.05, std::max(2 * p.sigma_inflated, 0.002)) << log->statement;
    EXPECT_NE(log->statement.find("reads 5."), std::string::npos) << log->statement;
  }
  EXPECT_LT(s.final.stats[kChU].rms, 1.25 * 0.01) << "before " << s.before.stats[kChU].rms;
  EXPECT_LT(s.final.stats[kChStw].rms, 1.25 * 0.02) << "before " << s.before.stats[kChStw].rms;
}

// A tachometer reading 4 % high: at the logged rpm the model's thrust is too high, as a thrust
// factor below 1 would make it.  Either is a right answer only if the pair is stated as
// confusable, or the scale factor itself is found; nothing else may be added.
TEST(IdentifySensorScale, TachometerScaleIsFoundOrNamedWithTheThrustFactor) {
  SIMAUV_HEAVY_TEST();  // lighter: IdentifyEffectsClean (effects_test.cc)
  std::vector<LoggedRun> runs = test::FlyFourLegs(Theseus(), Environment{}, 150);
  for (LoggedRun& r : runs)
    for (double& v : r.rpm) v *= 1.04;
  runs = Noisy(std::move(runs), 33);
  const LogProblem P(Theseus(), Environment{}, runs, LogFitOptions{});
  const LogEffectSearch s = SearchLogEffects(P, {}, EffectSearchOptions{});
  Print(s, {kChU, kChSog});
  ASSERT_FALSE(s.added.empty()) << Added(s);
  const std::string first = s.added.front().name;
  bool ok = first == "tachometer scale factor";
  for (const Confusion& c : s.confusions)
    ok = ok || (c.effect == first && c.other == "tachometer scale factor");
  EXPECT_TRUE(ok) << Added(s);
  if (const AddedEffect* t = Find(s, "tachometer scale factor")) {
    const FittedParameter& p = t->parameters.at(0);
    EXPECT_NEAR(p.value, 1.04, std::max(2 * p.sigma_inflated, 0.004)) << t->statement;
  }
  EXPECT_LT(s.final.stats[kChU].rms, 1.25 * 0.01) << "before " << s.before.stats[kChU].rms;
}

// The depth sensor reads 3 % high (a pressure sensor's span error): on the four legs' 5 m
// depth steps the logged change is 0.15 m larger than the pitch and speed give (noise 0.02 m).
// With free segment starts a constant depth error is absorbed; the scale shows on the steps
// and the depth rate.  Found with its value (within 2 sigma or 0.5 %), or named in a
// confusable pair; the depth error falls to the noise.
TEST(IdentifySensorScale, ThreePercentDepthScaleIsFound) {
  SIMAUV_HEAVY_TEST();  // lighter: IdentifyEffectsClean (effects_test.cc)
  std::vector<LoggedRun> runs = test::FlyFourLegs(Theseus(), Environment{}, 150);
  for (LoggedRun& r : runs)
    for (double& v : r.y[kChDepth]) v *= 1.03;
  runs = Noisy(std::move(runs), 34);
  const LogProblem P(Theseus(), Environment{}, runs, LogFitOptions{});
  const LogEffectSearch s = SearchLogEffects(P, {}, EffectSearchOptions{});
  Print(s, {kChDepth, kChPitch, kChW});
  const AddedEffect* d = Find(s, "depth sensor scale factor");
  bool named = d != nullptr;
  for (const Confusion& c : s.confusions)
    named = named || c.other == "depth sensor scale factor" || c.effect == "depth sensor scale factor";
  ASSERT_TRUE(named) << Added(s);
  if (d) {
    const FittedParameter& p = d->parameters.at(0);
    EXPECT_NEAR(p.value, 1.03, std::max(2 * p.sigma_inflated, 0.005)) << d->statement;
  }
  EXPECT_LT(s.final.stats[kChDepth].rms, 1.25 * 0.02) << "before " << s.before.stats[kChDepth].rms;
}

}  // namespace
}  // namespace simauv::identify
