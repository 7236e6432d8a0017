// The risk analysis: the normal law's quantile against tabulated values, the Sobol estimators
// against an additive function's analytic indices, and the Monte Carlo of the quick model
// against the analytic distribution of range (a normal capacity at a fixed speed), the analytic
// Sobol indices of a product of independent inputs, the crabbing geometry of a cross current,
// and the same samples for any thread or rank count.
#include "endurance/risk.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "endurance/risk_statistics.h"
#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"

namespace simauv::endurance {
namespace {

namespace fs = std::filesystem;

const fs::path kTheseus = fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus";

struct Fixture {
  Vehicle vehicle = ReadVehicle(kTheseus);
  ControllerGains gains = ReadControllerGains(kTheseus, vehicle);
};

const Fixture& Theseus() {
  static const Fixture f;
  return f;
}

// A study of one plan: 250 kWh nominal, 2 kW hotel, 2.0 m/s through still water.
Study OnePlan(double route_m) {
  Study s;
  s.options.name = "risk test";
  s.options.route_length_m = route_m;
  CaseSpec c;
  c.capacity_kWh = 250;
  c.hotel_W = 2000;
  c.stw_mps = 2.0;
  c.label = "2.0 m/s";
  c.series = "plan";
  s.cases.push_back(c);
  return s;
}

RunOptions OneThread() {
  RunOptions o;
  o.threads = 1;
  return o;
}

RiskResult RunRisk(const Study& s, std::vector<RiskSample>* out = nullptr, int threads = 2) {
  const Fixture& t = Theseus();
  const StudyResult plans = RunStudy(t.vehicle, t.gains, s, OneThread());
  RiskRunOptions o;
  o.threads = threads;
  std::vector<RiskSample> samples = RunRiskSamples(t.vehicle, t.gains, s, plans, o);
  if (out) *out = samples;
  return SummarizeRisk(s, plans, samples);
}

TEST(RiskStatistics, NormalQuantileMatchesTabulatedValues) {
  // Abramowitz & Stegun table 26.5 (and any statistics table): z_0.95, z_0.975, z_0.999.
  EXPECT_NEAR(NormalQuantile(0.95), 1.6448536269514722, 1e-12);
  EXPECT_NEAR(NormalQuantile(0.975), 1.959963984540054, 1e-12);
  EXPECT_NEAR(NormalQuantile(0.001), -3.090232306167814, 1e-11);
  EXPECT_NEAR(NormalQuantile(0.5), 0.0, 1e-15);
  for (double x : {-5.0, -2.5, -0.3, 0.7, 3.2}) EXPECT_NEAR(NormalQuantile(NormalCdf(x)), x, 1e-10);
}

TEST(RiskStatistics, TruncatedAndLognormalLawsHoldTheirBoundsAndMean) {
  Distribution d;
  d.mean = 1.0;
  d.sd = 0.1;
  d.max = 1.0;  // a state of health cannot exceed 1: the upper half is cut off
  EXPECT_NEAR(d.Quantile(0.5), 1.0 - 0.1 * 0.6744897501960817, 1e-9);  // the median of the lower half
  EXPECT_LE(d.Quantile(1 - 1e-12), 1.0);
  Distribution l;
  l.law = Law::kLognormal;
  l.mean = 2000;
  l.sd = 200;
  // Median of a lognormal: mean / sqrt(1 + cv^2).
  EXPECT_NEAR(l.Quantile(0.5), 2000 / std::sqrt(1.01), 1e-6);
}

TEST(RiskStatistics, SobolIndicesOfAnAdditiveFunctionMatchTheAnalyticValues) {
  // Y = 4 x1 + 2 x2 + 0 x3 with x uniform on (0, 1): S_i = a_i^2 / sum a^2 = 0.8, 0.2, 0,
  // and the total indices equal them (no interaction).
  const int n = 4000;
  const double a[] = {4, 2, 0};
  auto f = [&](const std::vector<double>& x) { return a[0] * x[0] + a[1] * x[1] + a[2] * x[2]; };
  std::vector<double> fA(n), fB(n);
  std::vector<std::vector<double>> fAB(3, std::vector<double>(n));
  for (int j = 0; j < n; ++j) {
    const std::vector<double> A = UnitSample(11, 0, j, 3), B = UnitSample(11, 1, j, 3);
    fA[j] = f(A);
    fB[j] = f(B);
    for (int i = 0; i < 3; ++i) {
      std::vector<double> ab = A;
      ab[i] = B[i];
      fAB[i][j] = f(ab);
    }
  }
  const double expected[] = {0.8, 0.2, 0.0};
  for (int i = 0; i < 3; ++i) {
    const SobolEstimate s1 = SobolFirstOrder(fA, fB, fAB[i]), st = SobolTotal(fA, fB, fAB[i]);
    EXPECT_LT(s1.error, 0.03) << i;
    EXPECT_NEAR(s1.value, expected[i], 4 * s1.error + 1e-12) << i;
    EXPECT_NEAR(st.value, expected[i], 4 * st.error + 1e-12) << i;
  }
}

TEST(Risk, RangeWithANormalCapacityAtAFixedSpeedHasTheAnalyticDistribution) {
  // At a fixed speed in still water D = k C (the battery draw is independent of the state
  // of charge): with C ~ N(250, 10) kWh, D ~ N(k 250, k 10).  k from the plan itself.
  Study s = OnePlan(555e3);  // near the nominal 565 km: the reserve is kept in about 2 of 3
  Uncertainty u;
  u.seed = 3;
  u.samples = 4000;
  Distribution c;
  c.sd = 10;  // mean: the plan's 250 kWh
  u.capacity_kWh = c;
  s.uncertainty = u;
  const Fixture& t = Theseus();
  const StudyResult plans = RunStudy(t.vehicle, t.gains, s, OneThread());
  const double k = plans.cases[0].quick.range_m / 250.0;  // m per kWh
  const double route_kWh = plans.cases[0].quick.route_energy_J / kJPerKWh;
  std::vector<RiskSample> samples = RunRiskSamples(t.vehicle, t.gains, s, plans, {});
  const RiskResult r = SummarizeRisk(s, plans, samples);
  ASSERT_EQ(r.plans.size(), 1u);
  const RiskPlan& p = r.plans[0];
  ASSERT_TRUE(p.evaluated);
  const double mu = k * 250, sigma = k * 10;
  // The stated sampling errors are the analytic ones (sigma / sqrt(N), and for a quantile
  // sqrt(a (1 - a) / N) / f(q)) to within the kernel density's error.
  EXPECT_NEAR(p.mean_range_m.error, sigma / std::sqrt(4000.0), 0.05 * sigma / std::sqrt(4000.0));
  const double z = 1.6448536269514722;
  const double f5 = std::exp(-0.5 * z * z) / (sigma * std::sqrt(2 * M_PI));
  EXPECT_NEAR(
      p.range_m.p5.error, std::sqrt(0.05 * 0.95 / 4000) / f5, 0.15 * std::sqrt(0.05 * 0.95 / 4000) / f5);
  EXPECT_NEAR(p.mean_range_m.value, mu, 3 * p.mean_range_m.error);
  EXPECT_NEAR(p.sd_range_m, sigma, 0.05 * sigma);
  EXPECT_NEAR(p.range_m.p5.value, mu - z * sigma, 3 * p.range_m.p5.error);
  EXPECT_NEAR(p.range_m.p50.value, mu, 3 * p.range_m.p50.error);
  EXPECT_NEAR(p.range_m.p95.value, mu + z * sigma, 3 * p.range_m.p95.error);
  // The reserve is kept when the usable energy covers the route: C >= C* with
  // C* = 250 route / usable(250), so P = 1 - Phi((C* - 250) / 10).
  const double c_star = 250 * route_kWh / (plans.cases[0].conditions.usable_J / kJPerKWh);
  const double p_kept = 1 - NormalCdf((c_star - 250) / 10);
  EXPECT_GT(p_kept, 0.05);
  EXPECT_LT(p_kept, 0.95);
  EXPECT_NEAR(p.p_reserve_kept.value, p_kept, 3 * p.p_reserve_kept.error);
  EXPECT_NEAR(p.p_reserve_kept.error, std::sqrt(p_kept * (1 - p_kept) / 4000), 0.002);
  EXPECT_EQ(p.p_stop.value, 0.0);
}

TEST(Risk, SobolIndicesOfAProductOfIndependentInputsMatchTheAnalyticValues) {
  // D = k C h with C ~ N(250, 12.5) (cv 0.05) and h ~ U(0.8, 1) independent:
  // Var E[D|C] / Var D = cv_C^2 / ((1 + cv_C^2)(1 + cv_h^2) - 1), and likewise for h.
  Study s = OnePlan(400e3);
  Uncertainty u;
  u.seed = 5;
  u.samples = 3000;
  u.sobol = true;
  Distribution c;
  c.cv = 0.05;
  u.capacity_kWh = c;
  Distribution h;
  h.law = Law::kUniform;
  h.min = 0.8;
  h.max = 1.0;
  u.capacity_fraction = h;
  s.uncertainty = u;
  const RiskResult r = RunRisk(s);
  const RiskPlan& p = r.plans[0];
  ASSERT_EQ(p.sobol_first.size(), 2u);
  const double cv_c = 0.05, cv_h = (0.2 / std::sqrt(12.0)) / 0.9;
  const double total = (1 + cv_c * cv_c) * (1 + cv_h * cv_h) - 1;
  const double s_c = cv_c * cv_c / total, s_h = cv_h * cv_h / total;
  EXPECT_NEAR(p.sobol_first[0].value, s_c, 4 * p.sobol_first[0].error);
  EXPECT_NEAR(p.sobol_first[1].value, s_h, 4 * p.sobol_first[1].error);
  EXPECT_LT(p.sobol_first[0].error, 0.03);
  // The interaction is small (cv^2 cv^2): total indices are the first-order ones plus it.
  const double interaction = cv_c * cv_c * cv_h * cv_h / total;
  EXPECT_NEAR(p.sobol_total[0].value, s_c + interaction, 4 * p.sobol_total[0].error);
  EXPECT_NEAR(p.sobol_total[1].value, s_h + interaction, 4 * p.sobol_total[1].error);
  EXPECT_EQ(p.ranking.front(), 1);  // the state of health spreads more than the capacity
}

TEST(Risk, ACrossCurrentCostsTheCrabAngle) {
  // A steady 0.6 m/s current across the track: the vehicle heads into it and makes good
  // sqrt(V^2 - c^2) along the track, so its range is the still-water range times sqrt(1 - (c/V)^2).
  Study s = OnePlan(400e3);
  Uncertainty u;
  u.samples = 2;
  u.legs.push_back({400e3, 0.6, 0.0, M_PI / 2, 0.0});
  s.uncertainty = u;
  const Fixture& t = Theseus();
  const StudyResult plans = RunStudy(t.vehicle, t.gains, s, OneThread());
  const RiskResult r = SummarizeRisk(s, plans, RunRiskSamples(t.vehicle, t.gains, s, plans, {}));
  const double still = plans.cases[0].quick.range_m;
  EXPECT_NEAR(r.plans[0].mean_range_m.value, still * std::sqrt(1 - 0.09), 1e-6 * still);
  // And a head current stronger than the speed cannot be stemmed: the plan stops.
  s.uncertainty->legs = {{400e3, 2.5, 0.0, M_PI, 0.0}};
  const RiskResult stopped = SummarizeRisk(s, plans, RunRiskSamples(t.vehicle, t.gains, s, plans, {}));
  EXPECT_EQ(stopped.plans[0].p_stop.value, 1.0);
  EXPECT_EQ(stopped.plans[0].p_reserve_kept.value, 0.0);
  EXPECT_EQ(stopped.plans[0].range_m.p50.value, 0.0);
}

TEST(Risk, SamplesAreTheSameForAnyNumberOfThreadsAndRanks) {
  Study s = OnePlan(400e3);
  Uncertainty u;
  u.samples = 200;
  u.sobol = true;
  Distribution hotel;
  hotel.law = Law::kLognormal;
  hotel.cv = 0.1;
  u.hotel_W = hotel;
  u.legs.push_back({400e3, 0.2, 0.1, 0.0, 0.5});
  s.uncertainty = u;
  const Fixture& t = Theseus();
  const StudyResult plans = RunStudy(t.vehicle, t.gains, s, OneThread());
  RiskRunOptions one;
  one.threads = 1;
  const std::vector<RiskSample> a = RunRiskSamples(t.vehicle, t.gains, s, plans, one);
  std::vector<RiskSample> b;
  for (int rank = 0; rank < 3; ++rank) {
    RiskRunOptions o;
    o.threads = 2;
    o.rank = rank;
    o.ranks = 3;
    for (const RiskSample& x : RunRiskSamples(t.vehicle, t.gains, s, plans, o)) {
      // Through the flat form MPI gathers.
      const std::vector<double> packed = x.Pack();
      b.push_back(RiskSample::Unpack(packed.data(), static_cast<int>(x.inputs.size())));
    }
  }
  ASSERT_EQ(a.size(), b.size());
  const RiskResult ra = SummarizeRisk(s, plans, a), rb = SummarizeRisk(s, plans, b);
  EXPECT_EQ(ra.plans[0].mean_range_m.value, rb.plans[0].mean_range_m.value);
  EXPECT_EQ(ra.plans[0].range_m.p5.value, rb.plans[0].range_m.p5.value);
  EXPECT_EQ(ra.plans[0].sobol_first[0].value, rb.plans[0].sobol_first[0].value);
  EXPECT_EQ(ra.plans[0].spearman, rb.plans[0].spearman);
}

}  // namespace
}  // namespace simauv::endurance
