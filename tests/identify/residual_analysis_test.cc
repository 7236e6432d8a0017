// Residual analysis: trends across runs and whiteness, against constructed residuals.
#include "identify/residual_analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace simauv::identify {
namespace {

// Residuals of `runs` runs of n samples in the pitch channel (radians inside), with run
// biases from `bias(run)` and AR(1) noise of coefficient phi.
LogFitResult MakeFit(int runs, int n, double phi, double noise_rad,
    const std::function<double(int)>& bias_rad, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, noise_rad);
  LogFitResult fit;
  for (int r = 0; r < runs; ++r) {
    RunResiduals rr;
    rr.label = "run " + std::to_string(r);
    rr.mean_stw_mps = 1.2 + 0.3 * r;
    rr.mean_rpm = 120 * rr.mean_stw_mps;
    rr.mean_depth_m = 20 + 5 * r;
    rr.mean_heading_rad = r * M_PI / 2;
    double e = 0;
    std::array<ChannelStats, kNumLogChannels> st{};
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
      e = phi * e + g(rng);
      const double v = bias_rad(r) + e;
      rr.t_s.push_back(0.5 * i);
      rr.r[kChPitch].push_back(v);
      sum += v, sum2 += v * v;
    }
    st[kChPitch].n = n;
    st[kChPitch].bias = sum / n;
    st[kChPitch].rms = std::sqrt(sum2 / n);
    fit.residuals.push_back(rr);
    fit.run_stats.push_back(st);
  }
  return fit;
}

const ChannelResiduals& Pitch(const ResidualAnalysis& ra) {
  for (const auto& c : ra.channels)
    if (c.channel == kChPitch) return c;
  throw std::runtime_error("no pitch channel");
}

const BiasTrend& Trend(const ChannelResiduals& c, const std::string& name) {
  for (const auto& t : c.trends)
    if (t.regressor == name) return t;
  throw std::runtime_error("no trend " + name);
}

constexpr double kDeg = M_PI / 180;

TEST(ResidualAnalysis, ChiSquare95MatchesTables) {
  // Tabulated upper 95 % points (Abramowitz & Stegun 26.8): 5, 20, 80 degrees of freedom.
  // Wilson-Hilferty's stated accuracy: 0.5 % relative from 5 degrees of freedom.
  constexpr double kRel = 0.005;
  EXPECT_NEAR(ChiSquare95(5), 11.070, kRel * 11.070);
  EXPECT_NEAR(ChiSquare95(20), 31.410, kRel * 31.410);
  EXPECT_NEAR(ChiSquare95(80), 101.879, kRel * 101.879);
}

TEST(ResidualAnalysis, BiasThatShrinksWithSpeedIsATrendIn1OverU2) {
  // A static trim offset: pitch bias 2 deg / u^2, over six runs at 1.2 ... 2.7 m/s.
  const LogFitResult fit = MakeFit(
      6, 600, 0.0, 0.05 * kDeg, [](int r) { return 2.0 * kDeg / std::pow(1.2 + 0.3 * r, 2); }, 3);
  const ResidualAnalysis ra = AnalyseResiduals(fit);
  const BiasTrend& t = Trend(Pitch(ra), "1/u^2");
  ASSERT_TRUE(t.fitted);
  EXPECT_NEAR(t.slope, 2.0, 3 * t.sigma + 0.01) << "deg per s^2/m^2";
  EXPECT_TRUE(t.significant);
  EXPECT_GT(t.r2, 0.99);
}

TEST(ResidualAnalysis, BiasAgainstHeadingGivesTheAmplitudeAndItsHeading) {
  // A current seen in one channel: bias 0.3 cos(psi - 90 deg) over 8 headings.
  LogFitResult fit = MakeFit(
      8, 400, 0.0, 0.02 * kDeg, [](int r) { return 0.3 * kDeg * std::sin(r * M_PI / 4); }, 5);
  for (int r = 0; r < 8; ++r) fit.residuals[r].mean_heading_rad = r * M_PI / 4;
  const ResidualAnalysis ra = AnalyseResiduals(fit);
  const BiasTrend& t = Trend(Pitch(ra), "heading");
  ASSERT_TRUE(t.fitted);
  EXPECT_NEAR(t.slope, 0.3, 0.01);
  EXPECT_NEAR(t.phase_deg, 90.0, 2.0);
  EXPECT_TRUE(t.significant);
}

TEST(ResidualAnalysis, NoTrendWhenEveryRunHasTheSameBias) {
  const LogFitResult fit = MakeFit(
      5, 600, 0.0, 0.05 * kDeg, [](int) { return 0.1 * kDeg; }, 7);
  const ResidualAnalysis ra = AnalyseResiduals(fit);
  const ChannelResiduals& c = Pitch(ra);
  EXPECT_NEAR(c.bias, 0.1, 0.01);
  for (const BiasTrend& t : c.trends) EXPECT_FALSE(t.significant) << t.regressor;
}

TEST(ResidualAnalysis, WhiteNoiseIsWhiteAndAr1IsNot) {
  const ChannelResiduals white = Pitch(AnalyseResiduals(MakeFit(
      4, 1000, 0.0, 0.1 * kDeg, [](int) { return 0.0; }, 11)));
  EXPECT_EQ(white.dof, 80);
  EXPECT_LT(std::abs(white.rho1), 0.1);
  EXPECT_TRUE(white.white) << "Q " << white.ljung_box_q << " against " << white.q_critical;
  const ChannelResiduals red = Pitch(AnalyseResiduals(MakeFit(
      4, 1000, 0.8, 0.1 * kDeg, [](int) { return 0.0; }, 11)));
  EXPECT_NEAR(red.rho1, 0.8, 0.05);
  EXPECT_FALSE(red.white);
  EXPECT_GT(red.ljung_box_q, 10 * red.q_critical);
}

TEST(ResidualAnalysis, TwoRunsGiveNoTrendSigma) {
  const LogFitResult fit = MakeFit(
      2, 200, 0.0, 0.05 * kDeg, [](int r) { return r * kDeg; }, 13);
  const ResidualAnalysis ra = AnalyseResiduals(fit);
  for (const BiasTrend& t : Pitch(ra).trends) EXPECT_FALSE(t.significant) << t.regressor;
}

}  // namespace
TEST(ResidualAnalysis, CollinearRegressorAndUndeterminedHeadingSinusoidAreRefused) {
  // MakeFit's rpm is 120 x speed: the runs cannot tell an rpm trend from a speed trend.
  LogFitResult fit = MakeFit(
      4, 300, 0.0, 0.05 * kDeg, [](int r) { return 0.1 * r * kDeg; }, 17);
  for (int r = 0; r < 4; ++r) fit.residuals[r].mean_heading_rad = (r % 2) * M_PI;  // 0, 180, 0, 180
  const ChannelResiduals c = Pitch(AnalyseResiduals(fit));
  EXPECT_TRUE(Trend(c, "speed").fitted);
  EXPECT_FALSE(Trend(c, "rpm").fitted);
  EXPECT_NE(Trend(c, "rpm").refused.find("collinear with speed"), std::string::npos)
      << Trend(c, "rpm").refused;
  EXPECT_FALSE(Trend(c, "heading").fitted);
  EXPECT_NE(Trend(c, "heading").refused.find("cannot determine a sinusoid"), std::string::npos);
}

TEST(ResidualAnalysis, VariogramNoiseRecoversAr1UnderASlowMisfit) {
  // AR(1) noise of sigma 0.1 and phi 0.6 under a 60-sample-period sine of amplitude 0.2: the
  // noise estimate must be the AR(1)'s, not the total RMS (0.17).
  std::mt19937 rng(23);
  std::normal_distribution<double> g(0.0, 1.0);
  const double phi = 0.6, sigma = 0.1;
  std::vector<std::vector<double>> series(4);
  for (auto& x : series) {
    double e = sigma * g(rng);
    for (int i = 0; i < 2000; ++i) {
      x.push_back(e + 0.2 * std::sin(2 * M_PI * i / 60.0));
      e = phi * e + std::sqrt(1 - phi * phi) * sigma * g(rng);
    }
  }
  const auto [noise, phi_est] = VariogramNoise(series, 10);
  EXPECT_NEAR(noise, sigma, 0.02);
  EXPECT_NEAR(phi_est, phi, 0.15);
}

}  // namespace simauv::identify
