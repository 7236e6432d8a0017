// identify/: are the reported sigmas the scatter of the estimates?  One truth log, many noise
// seeds; the scatter of the estimates over the seeds against the sigma the fit reports.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>

#include "identify/log_fit.h"
#include "identify/synthetic_logs.h"
#include "tests/heavy_test.h"
#include "tests/identify/truth_logs.h"

namespace simauv::identify {
namespace {

using test::Gains;
using test::Theseus;

struct Scatter {
  double mean = 0, spread = 0, sigma = 0, propagated = 0, sigma_neff = 0;
};

Scatter Summarise(const std::vector<double>& est, const std::vector<double>& sig,
    const std::vector<double>& sig_inf, const std::vector<double>& sig_neff) {
  Scatter s;
  const double n = static_cast<double>(est.size());
  s.mean = std::accumulate(est.begin(), est.end(), 0.0) / n;
  double var = 0;
  for (double e : est) var += (e - s.mean) * (e - s.mean);
  s.spread = std::sqrt(var / (n - 1));
  s.sigma = std::accumulate(sig.begin(), sig.end(), 0.0) / n;
  s.propagated = std::accumulate(sig_inf.begin(), sig_inf.end(), 0.0) / n;
  s.sigma_neff = std::accumulate(sig_neff.begin(), sig_neff.end(), 0.0) / n;
  return s;
}

// The shipped theseus_synthetic.csv's truth and runs (data/trials/README.md), noise re-seeded.
TEST(IdentifySigmaExperiment, ShippedSyntheticLogOverSeeds) {
  if (!std::getenv("SIMAUV_SIGMA_EXPERIMENT")) GTEST_SKIP() << "experiment: set SIMAUV_SIGMA_EXPERIMENT";
  const int seeds = std::atoi(std::getenv("SIMAUV_SIGMA_EXPERIMENT"));
  SyntheticLogOptions o;
  o.runs = {{1.5, 0, 50, 300}, {2.0, 90, 50, 300}, {1.8, 180, 50, 300}, {2.2, 270, 50, 300}};
  o.noise = RealisticNoise();
  o.output_interval_s = 0.5;
  o.truth = {{"cg_x", 0.004}, {"cg_y", 0.002}, {"current_north_mps", 0.08}, {"current_east_mps", -0.05}};
  const SyntheticLog truth = MakeSyntheticLog(Theseus(), Gains(), o);
  ASSERT_TRUE(truth.ok) << truth.message;
  std::vector<ParameterDef> defs = {ResolveParameter("cg_x", Theseus()),
      ResolveParameter("cg_y", Theseus()), ResolveParameter("current_north_mps", Theseus()),
      ResolveParameter("current_east_mps", Theseus())};
  const char* mode = std::getenv("SIMAUV_SIGMA_MODE");
  const std::string m = mode ? mode : "white";
  {
    const LogProblem P(Theseus(), Environment{}, truth.clean, LogFitOptions{});
    const std::vector<ParameterDef> d = P.Expand(defs);
    std::array<double, kNumLogChannels> sg = RealisticNoise();
    for (double& v : sg) v = v > 0 ? v : 0.01;
    const LogFitResult r = P.Fit(d, nullptr, sg);
    std::printf("noise-free: cg_x %.6f mm cg_y %.6f mm\n", 1e3 * r.parameters[0].value,
        1e3 * r.parameters[1].value);
  }
  std::vector<std::vector<double>> est(2), sig(2), sinf(2), sneff(2);
  for (int seed = 1; seed <= seeds; ++seed) {
    std::vector<LoggedRun> runs = AddNoise(truth.clean, o, 100 + seed);
    if (m == "ar1")
      runs = test::WithAr1Noise(truth.clean, 0.8, RealisticNoise(), 0.05 / kDegPerRad, 100 + seed);
    if (m == "outonly") {
      SyntheticLogOptions q = o;
      q.plane_noise_rad = 0;
      q.rpm_noise = 0;
      runs = AddNoise(truth.clean, q, 100 + seed);
    }
    const LogProblem P(Theseus(), Environment{}, runs, LogFitOptions{});
    const LogFitResult r = P.FitWithNoise(P.Expand(defs));
    ASSERT_TRUE(r.ok) << r.message;
    for (int k = 0; k < 2; ++k) {
      est[k].push_back(r.parameters[k].value);
      sig[k].push_back(r.parameters[k].sigma);
      sinf[k].push_back(r.parameters[k].sigma_propagated);
      sneff[k].push_back(r.parameters[k].sigma_inflated);
    }
    std::printf("seed %d: cg_x %.5f (%.5f, %.5f, %.5f) cg_y %.5f (%.5f, %.5f, %.5f) mm rho1 %.3f\n",
        seed, 1e3 * r.parameters[0].value, 1e3 * r.parameters[0].sigma,
        1e3 * r.parameters[0].sigma_propagated, 1e3 * r.parameters[0].sigma_inflated,
        1e3 * r.parameters[1].value, 1e3 * r.parameters[1].sigma, 1e3 * r.parameters[1].sigma_propagated,
        1e3 * r.parameters[1].sigma_inflated, r.rho1);
    std::printf("  rho1 per channel:");
    for (int c = 0; c < kNumLogChannels; ++c)
      if (r.n_channel[c] > 0) std::printf(" %s %.2f", kChannelNames[c], r.rho1_channel[c]);
    std::printf("\n");
  }
  for (int k = 0; k < 2; ++k) {
    const Scatter s = Summarise(est[k], sig[k], sinf[k], sneff[k]);
    std::printf(
        "%s: mean %.5f mm, scatter %.5f mm, sigma %.5f, propagated %.5f, used %.5f: "
        "scatter/sigma %.2f, scatter/propagated %.2f, scatter/used %.2f\n",
        defs[k].name.c_str(), 1e3 * s.mean, 1e3 * s.spread, 1e3 * s.sigma, 1e3 * s.propagated,
        1e3 * s.sigma_neff, s.spread / s.sigma, s.spread / s.propagated, s.spread / s.sigma_neff);
  }
}

// Issue 11: the propagated sigma (sigma_propagated: model-free AR(1) output noise plus the
// logged inputs' noise propagated through the model) against the scatter of the estimates
// over seeds of one truth.  AR(1) sensor noise (phi 0.8 per 0.5 s sample, the realistic
// sigmas) on the outputs, white noise on the logged plane angles (0.05 deg) and rpm (0.2),
// which the fit flies as exact inputs.  16 seeds: the sample sigma's relative sd is
// 1/sqrt(30) = 18 %, so the band is 0.7-1.4.  Before (session 5, 20 seeds, load 17):
// scatter / white sigma 3.00 (cg_x) and 1.89 (cg_y); / pooled N_eff 1.15, 0.73; / AR(1)
// sandwich 1.31, 0.64 (that test was disabled).  Session 6 (load 12-16, 169-216 s wall):
// scatter / propagated 0.84 (cg_x: 9.49e-06 m against 1.128e-05) and 1.12 (cg_y: 2.02e-06
// against 1.80e-06); white 2.52 and 2.07.  The input-noise estimate is checked against what
// was put in: rpm within 25 %; planes -10 % to +35 % (measured 7-25 % high at 2 Hz: the
// planes' own motion leaks into the second differences, an overestimate on the safe side).
TEST(IdentifyLogFitSigma, PropagatedSigmaMatchesTheScatterOverSeedsUnderInputAndColouredNoise) {
  SIMAUV_HEAVY_TEST();  // lighter: IdentifyInputNoise (input_noise_test)
  const int kSeeds = std::getenv("SIMAUV_SEEDS") ? std::atoi(std::getenv("SIMAUV_SEEDS")) : 16;
  SyntheticLogOptions o;
  o.runs = {{1.5, 0, 50, 150}, {2.0, 120, 50, 150}, {1.8, 240, 50, 150}};
  o.noise = {};
  o.output_interval_s = 0.5;
  o.truth = {{"cg_x", 0.004}, {"cg_y", 0.002}};
  const SyntheticLog truth = MakeSyntheticLog(Theseus(), Gains(), o);
  ASSERT_TRUE(truth.ok) << truth.message;
  const std::vector<ParameterDef> defs = {
      ResolveParameter("cg_x", Theseus()), ResolveParameter("cg_y", Theseus())};
  constexpr double kPlaneSigmaRad = 0.05 / kDegPerRad;
  std::vector<std::vector<double>> est(2), sig(2), sprop(2), sneff(2);
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const LogProblem P(Theseus(), Environment{},
        test::WithAr1Noise(truth.clean, 0.8, RealisticNoise(), kPlaneSigmaRad, 300 + seed),
        LogFitOptions{});
    const LogFitResult r = P.FitWithNoise(defs);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_NEAR(r.input_noise.rpm, 0.2, 0.05) << "seed " << seed;
    for (double v : r.input_noise.plane_rad) {
      EXPECT_GT(v, 0.9 * kPlaneSigmaRad);
      EXPECT_LT(v, 1.35 * kPlaneSigmaRad);  // measured 7-25 % high: the planes' own motion
    }
    std::printf(
        "seed %d: cg_x %.6f (white %.6f, propagated %.6f) cg_y %.6f (%.6f, %.6f) mm; "
        "input noise rpm %.3f, plane %.4f deg; %.1f s\n",
        seed, 1e3 * r.parameters[0].value, 1e3 * r.parameters[0].sigma,
        1e3 * r.parameters[0].sigma_propagated, 1e3 * r.parameters[1].value, 1e3 * r.parameters[1].sigma,
        1e3 * r.parameters[1].sigma_propagated, r.input_noise.rpm,
        r.input_noise.plane_rad.empty() ? 0.0 : r.input_noise.plane_rad[0] * kDegPerRad, r.wall_s);
    for (int k = 0; k < 2; ++k) {
      est[k].push_back(r.parameters[k].value);
      sig[k].push_back(r.parameters[k].sigma);
      sprop[k].push_back(r.parameters[k].sigma_propagated);
      sneff[k].push_back(r.parameters[k].sigma_inflated);
    }
  }
  for (int k = 0; k < 2; ++k) {
    const Scatter s = Summarise(est[k], sig[k], sprop[k], sneff[k]);
    std::printf(
        "%s: scatter %.4g, white sigma %.4g (ratio %.2f), used (sigma_inflated) %.4g "
        "(%.2f), propagated %.4g (%.2f)\n",
        defs[k].name.c_str(), s.spread, s.sigma, s.spread / s.sigma, s.sigma_neff,
        s.spread / s.sigma_neff, s.propagated, s.spread / s.propagated);
    EXPECT_GT(s.spread / s.propagated, 0.7) << defs[k].name;
    EXPECT_LT(s.spread / s.propagated, 1.4) << defs[k].name;
  }
}

}  // namespace
}  // namespace simauv::identify
