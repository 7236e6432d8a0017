// B-series polynomials against published values; continuity of thrust and torque.
#include "core/propeller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace simauv {
namespace {

// The published oracles are quoted to 4 significant figures (propulsion.md §1.2).
constexpr double kTableTol = 6e-5;

TEST(Propeller, CoefficientTableMatchesReferenceCsvTermByTerm) {
  std::ifstream in(std::string(SIMAUV_DATA_DIR) + "/reference/wageningen_b_series.csv");
  ASSERT_TRUE(in.good());
  std::string line;
  std::getline(in, line);
  std::size_t kt = 0, kq = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string q, term, c, s, t, u, v;
    std::getline(ss, q, ',');
    std::getline(ss, term, ',');
    std::getline(ss, c, ',');
    std::getline(ss, s, ',');
    std::getline(ss, t, ',');
    std::getline(ss, u, ',');
    std::getline(ss, v, ',');
    const bseries::Term& e = q == "KT" ? bseries::kKT.at(kt++) : bseries::kKQ.at(kq++);
    EXPECT_DOUBLE_EQ(e.c, std::stod(c)) << q << " term " << term;
    EXPECT_EQ(e.s, std::stoi(s));
    EXPECT_EQ(e.t, std::stoi(t));
    EXPECT_EQ(e.u, std::stoi(u));
    EXPECT_EQ(e.v, std::stoi(v));
  }
  EXPECT_EQ(kt, 39u);
  EXPECT_EQ(kq, 47u);
}

// KT and KQ are evaluated as cubics in J (four coefficients per screw, remembered for the
// last screw asked): against the published term-by-term sum over the table, for screws
// asked in turn (so the remembered cubics must follow the screw) and across J.
TEST(Propeller, CubicInAdvanceRatioEqualsTheTermByTermSum) {
  const BSeriesScrew<double> screws[] = {
      {1.0, 0.70, 4}, {0.6, 0.40, 2}, {1.06, 0.55, 4}, {1.4, 1.05, 7}, {1.0, 0.70, 3}, {1.0, 0.55, 4}};
  int compared = 0;
  for (int pass = 0; pass < 2; ++pass) {
    for (const BSeriesScrew<double>& s : screws) {
      for (int k = 0; k <= 28; ++k) {
        const double J = 0.05 * k;
        const double kt = BSeriesPolynomial(bseries::kKT, J, s.pitch_ratio, s.area_ratio, s.blades);
        const double kq = BSeriesPolynomial(bseries::kKQ, J, s.pitch_ratio, s.area_ratio, s.blades);
        EXPECT_NEAR(s.KT(J), kt, 1e-14 * (1 + std::abs(kt))) << s.pitch_ratio << " J " << J;
        EXPECT_NEAR(s.KQ(J), kq, 1e-14 * (1 + std::abs(kq))) << s.pitch_ratio << " J " << J;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 2 * 6 * 29);
}

TEST(Propeller, ThrustCoefficientMatchesPublishedB3Series) {
  BSeriesScrew<double> b3{1.0, 0.718, 3};
  EXPECT_NEAR(b3.KT(0.0), 0.45663, kTableTol);
  EXPECT_NEAR(b3.KQ(0.0), 0.070029, kTableTol);
  EXPECT_NEAR(b3.KT(0.6632), 0.17976, kTableTol);
  EXPECT_NEAR(b3.KQ(0.6632), 0.031191, kTableTol);
}

TEST(Propeller, B4SeriesMatchesComputedTable) {
  struct Row {
    double pd, ae, J, kt, kq10;
  };
  const Row rows[] = {{1.0, 0.70, 0.5, 0.2710, 0.434}, {1.0, 0.70, 0.7, 0.1783, 0.3077},
      {1.0, 0.70, 0.8, 0.1297, 0.2397}, {1.0, 0.55, 0.5, 0.2652, 0.4178},
      {1.0, 0.55, 0.7, 0.1807, 0.3090}, {1.0, 0.55, 0.9, 0.0889, 0.1818},
      {1.06, 0.55, 0.5, 0.2924, 0.4806}, {1.06, 0.55, 0.7, 0.2091, 0.3680},
      {1.06, 0.55, 0.9, 0.1184, 0.2368}};
  for (const Row& r : rows) {
    BSeriesScrew<double> s{r.pd, r.ae, 4};
    EXPECT_NEAR(s.KT(r.J), r.kt, 1e-4) << "P/D " << r.pd << " Ae/Ao " << r.ae << " J " << r.J;
    EXPECT_NEAR(10 * s.KQ(r.J), r.kq10, 1e-3) << "P/D " << r.pd << " J " << r.J;
  }
  // B3-50 and B5-75 at P/D 1, J 0.5.
  EXPECT_NEAR((BSeriesScrew<double>{1.0, 0.50, 3}.KT(0.5)), 0.2451, 1e-4);
  EXPECT_NEAR((BSeriesScrew<double>{1.0, 0.75, 5}.KT(0.5)), 0.2866, 1e-4);
}

TEST(Propeller, OpenWaterEfficiencyOfB4_70MatchesTable) {
  BSeriesScrew<double> s{1.0, 0.70, 4};
  const double J = 0.7;
  EXPECT_NEAR(J * s.KT(J) / (2 * M_PI * s.KQ(J)), 0.646, 1e-3);
}

TEST(Propeller, ZeroThrustAdvanceRatioOfB4_70IsPublished) {
  BSeriesScrew<double> s{1.0, 0.70, 4};
  EXPECT_NEAR(s.ZeroThrustJ(), 1.062, 2e-3);
  EXPECT_NEAR(s.KT(s.ZeroThrustJ()), 0.0, 1e-12);
}

// Thrust and torque are continuous across the branch points: J0 and n -> 0.
TEST(Propeller, ThrustAndTorqueContinuousInAdvanceRatio) {
  BSeriesScrew<double> s{1.06, 0.55, 4};
  const double D = 0.6, rho = 1025, n = 4.0;
  const double J0 = s.ZeroThrustJ();
  double prev_t = 0, prev_q = 0;
  for (int k = 0; k <= 3000; ++k) {
    const double J = -0.2 + k * (1.6 / 3000);
    PropellerLoad<double> l = PropellerThrustTorque<double>(s, D, n, J * n * D, rho);
    if (k > 0) {
      // Steps of dJ = 5.3e-4 change KT by at most |dKT/dJ| dJ ~ 3e-4; thrust by ~ 4 N.
      EXPECT_NEAR(l.thrust_N, prev_t, 5.0) << "J " << J;
      EXPECT_NEAR(l.torque_Nm, prev_q, 1.0) << "J " << J;
    }
    prev_t = l.thrust_N;
    prev_q = l.torque_Nm;
  }
  const double eps = 1e-9;
  auto at = [&](double J) { return PropellerThrustTorque<double>(s, D, n, J * n * D, rho); };
  // Across J0 the change is only the slope times 2 eps (about 2e-6 N here): no jump.
  EXPECT_NEAR(at(J0 - eps).thrust_N, at(J0 + eps).thrust_N, 1e-5);
  EXPECT_NEAR(at(J0 - eps).torque_Nm, at(J0 + eps).torque_Nm, 1e-5);
  // A stopped screw in a flow gives no thrust, and thrust is continuous as n -> 0.
  EXPECT_NEAR((PropellerThrustTorque<double>(s, D, 1e-9, 1.5, rho).thrust_N), 0.0, 1e-5);
  EXPECT_NEAR((PropellerThrustTorque<double>(s, D, 0.0, 1.5, rho).thrust_N), 0.0, 1e-12);
}

}  // namespace
}  // namespace simauv
