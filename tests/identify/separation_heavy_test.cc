// identify/separation: the separating manoeuvre's predicted sigma against the scatter of the
// estimates over seeded flights of that manoeuvre added to the runs in hand (heavy: labelled
// `heavy`, tens of seconds in Release).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>

#include "identify/separation.h"
#include "identify/synthetic_logs.h"
#include "tests/identify/truth_logs.h"

namespace simauv::identify {
namespace {

using test::Gains;
using test::Theseus;

// A thrust loss is accepted; added drag is its rival (both lower the speed at a given rpm).
// SuggestSeparatingRuns predicts, for each manoeuvre of the list, the sigma of the drag area
// fitted jointly with the thrust factor once that run is added.  Fly the best manoeuvre with
// fresh noise many times, add it to fresh runs in hand, fit both: the scatter of the drag
// estimates is what the prediction claims.  Output noise only, white, at the fit's sigmas
// (the prediction's N_eff inflation is then ~1): the test is of the information addition.
TEST(IdentifySeparation, PredictedSigmaOfTheSeparatingRunMatchesTheScatterOverSeededFlights) {
  constexpr int kSeeds = 16;
  SyntheticLogOptions o;
  o.runs = {{1.6, 0, 40, 150}};
  o.noise = RealisticNoise();
  o.plane_noise_rad = 0;
  o.rpm_noise = 0;
  o.output_interval_s = 1.0;
  // Both present, the drag well inside its range (the fit stops drag areas at 0).
  o.truth = {{"thrust_factor", 0.95}, {"towed_drag_m2", 0.06}};
  const SyntheticLog hand = MakeSyntheticLog(Theseus(), Gains(), o);
  ASSERT_TRUE(hand.ok) << hand.message;
  const std::array<double, kNumLogChannels> sigma = [&] {
    std::array<double, kNumLogChannels> s = o.noise;
    for (double& v : s) v = v > 0 ? v : 1.0;
    return s;
  }();
  const ParameterDef thrust = ResolveParameter("thrust_factor", Theseus());
  const ParameterDef drag = ResolveParameter("towed_drag_m2", Theseus());

  // The prediction, on one noisy copy of the runs in hand.
  const LogProblem P(Theseus(), Environment{}, AddNoise(hand.clean, o, 1), LogFitOptions{});
  LogEffectSearch search;
  search.final = P.Fit({thrust}, nullptr, sigma);
  ASSERT_TRUE(search.final.ok) << search.final.message;
  Confusion cf;
  cf.effect = "propeller thrust loss (fouling)";
  cf.other = "added drag (towed float or wire)";
  search.confusions = {cf};
  SuggestSeparatingRuns(P, Gains(), &search);
  const Confusion& got = search.confusions.front();
  ASSERT_FALSE(got.manoeuvre.empty());
  ASSERT_EQ(got.parameter, "towed_drag_m2");
  const double inflate = std::sqrt(static_cast<double>(search.final.n_residuals) / search.final.n_eff);

  // The manoeuvre as SuggestSeparatingRuns flies it: about the runs' mean speed and depth.
  double su = 0, sz = 0;
  long n = 0;
  for (const LoggedRun& r : P.runs())
    for (std::size_t j = 0; j < r.size(); ++j) su += r.y[kChU][j], sz += r.y[kChDepth][j], ++n;
  const double psi0 = P.runs().front().y[kChHeading][0] * kDegPerRad;
  SyntheticLogOptions m = o;
  for (const Manoeuvre& man : ManoeuvreList(su / n, sz / n, psi0))
    if (man.name == got.manoeuvre) SetManoeuvreRun(man, &m);
  const SyntheticLog flown = MakeSyntheticLog(Theseus(), Gains(), m);
  ASSERT_TRUE(flown.ok) << flown.message;

  std::vector<double> est;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    std::vector<LoggedRun> runs = AddNoise(hand.clean, o, 100 + seed);
    for (LoggedRun r : AddNoise(flown.clean, m, 500 + seed)) {
      r.label = "manoeuvre";
      runs.push_back(std::move(r));
    }
    const LogProblem Q(Theseus(), Environment{}, runs, LogFitOptions{});
    const LogFitResult f = Q.Fit({thrust, drag}, nullptr, sigma);
    ASSERT_TRUE(f.ok) << f.message;
    est.push_back(f.parameters[1].value);
  }
  const double mean = std::accumulate(est.begin(), est.end(), 0.0) / kSeeds;
  double var = 0;
  for (double e : est) var += (e - mean) * (e - mean);
  const double scatter = std::sqrt(var / (kSeeds - 1));
  const double predicted = got.sigma_with / inflate;  // the white-noise part of the prediction
  std::printf(
      "%s: predicted sigma %.4g m^2 (inflation %.3f), scatter over %d flights %.4g m^2 "
      "(mean %.4g), sigma now %.4g\n",
      got.manoeuvre.c_str(), got.sigma_with, inflate, kSeeds, scatter, mean, got.sigma_now);
  // 16 seeds: the sample sigma has a relative sd of 1/sqrt(30) = 18 %; the band is 2 of them.
  EXPECT_NEAR(scatter / predicted, 1.0, 0.36);
  // And the run does separate them: the prediction is tighter than the sigma now.
  EXPECT_LT(got.sigma_with, got.sigma_now);
}

}  // namespace
}  // namespace simauv::identify
