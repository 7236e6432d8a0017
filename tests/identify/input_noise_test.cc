// identify/: errors in the inputs (issue 11).  The logged plane angles and rpm carry sensor
// noise the log fit flies as exact; its model-free estimate against the noise put in, and the
// propagated sigma against the analytic white-noise covariance when the inputs are exact.
// The statistical check over seeds is the heavy test
// IdentifyLogFitSigma.PropagatedSigmaMatchesTheScatterOverSeedsUnderInputAndColouredNoise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "identify/log_fit.h"
#include "identify/synthetic_logs.h"
#include "tests/identify/truth_logs.h"

namespace simauv::identify {
namespace {

using test::Gains;
using test::Theseus;

// A smooth input (a manoeuvring plane: slow sinusoids and a ramp) plus white noise of known
// sigma at 2 Hz: the second-difference estimate recovers the noise, not the signal.
TEST(IdentifyInputNoise, SecondDifferenceEstimateRecoversTheWhiteNoiseOnASmoothSignal) {
  constexpr double kPlaneSigma = 0.05 / kDegPerRad, kRpmSigma = 0.2;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<LoggedRun> runs(2);
  for (LoggedRun& r : runs) {
    r.plane_rad.assign(2, {});
    for (int j = 0; j < 600; ++j) {
      const double t = 0.5 * j;
      r.t_s.push_back(t);
      r.rpm.push_back(900 + 2 * t + 30 * std::sin(t / 15) + kRpmSigma * n01(rng));
      r.plane_rad[0].push_back(0.08 * std::sin(2 * M_PI * t / 25) + kPlaneSigma * n01(rng));
      r.plane_rad[1].push_back(0.001 * t - 0.05 * std::cos(2 * M_PI * t / 40) + kPlaneSigma * n01(rng));
    }
  }
  const InputNoise n = EstimateInputNoise(runs);
  // 1200 samples: the MAD's relative sd is about 1.1 / sqrt(1200) ~ 3 %; the signals'
  // second differences add at most 0.08 (2 pi 0.5 / 25)^2 = 1e-3 rad against 1.7e-3.
  EXPECT_NEAR(n.rpm, kRpmSigma, 0.12 * kRpmSigma);
  ASSERT_EQ(n.plane_rad.size(), 2u);
  for (double v : n.plane_rad) EXPECT_NEAR(v, kPlaneSigma, 0.15 * kPlaneSigma);
}

// Exact inputs and white output noise: the propagated covariance (model-free output noise,
// no input term) must be the white-noise covariance S^-1, which is exact for this case.
TEST(IdentifyInputNoise, PropagatedSigmaIsTheWhiteSigmaWhenTheInputsAreExact) {
  SyntheticLogOptions o;
  o.runs = {{1.5, 0, 50, 90}, {2.0, 180, 50, 90}};
  o.noise = RealisticNoise();
  o.output_interval_s = 0.5;
  o.plane_noise_rad = 0;
  o.rpm_noise = 0;
  o.truth = {{"cg_x", 0.004}};
  const SyntheticLog log = MakeSyntheticLog(Theseus(), Gains(), o);
  ASSERT_TRUE(log.ok) << log.message;
  LogFitOptions fo;
  fo.rpm_noise = 0;
  fo.plane_noise_rad = 0;
  const LogProblem P(Theseus(), Environment{}, log.runs, fo);
  const LogFitResult r = P.FitWithNoise({ResolveParameter("cg_x", Theseus())});
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.parameters.size(), 1u);
  const FittedParameter& p = r.parameters[0];
  EXPECT_GT(p.sigma_propagated, 0.8 * p.sigma);
  EXPECT_LT(p.sigma_propagated, 1.25 * p.sigma);
  // With the logged inputs' noise declared, the input term only adds.
  LogFitOptions noisy = fo;
  noisy.plane_noise_rad = 0.05 / kDegPerRad;
  noisy.rpm_noise = 0.2;
  const LogProblem Q(Theseus(), Environment{}, log.runs, noisy);
  const LogFitResult q = Q.FitWithNoise({ResolveParameter("cg_x", Theseus())});
  ASSERT_TRUE(q.ok) << q.message;
  EXPECT_GT(q.parameters[0].sigma_propagated, p.sigma_propagated);
  EXPECT_GE(q.parameters[0].sigma_inflated, q.parameters[0].sigma_propagated);
}

}  // namespace
}  // namespace simauv::identify
