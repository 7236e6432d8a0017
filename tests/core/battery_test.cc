// The one battery model against closed forms: OCV-R drain and its E^2/4R ceiling, Peukert,
// the effective capacity of health and derating, and the Peukert shift of the cubic-law optimum.
#include "core/battery.h"

#include <gtest/gtest.h>

#include <cmath>

namespace simauv {
namespace {

TEST(Battery, OcvResistanceCeilingIsTheMaximumPowerTransferEsquaredOverFourR) {
  BatteryParameters b;
  b.model = BatteryModel::kOcvResistance;
  b.open_circuit_V = 300;
  b.resistance_ohm = 0.5;
  b.power_ceiling_fraction = 1.0;
  const BatteryDischarge m = MakeBatteryDischarge(b);
  const double pmax = 300.0 * 300.0 / (4 * 0.5);
  EXPECT_DOUBLE_EQ(m.power_ceiling_W, pmax);
  // Delivered power E I - R I^2 peaks at I = E / 2R: the drain there is E^2 / 2R = 2 pmax.
  EXPECT_NEAR(m.Drain(pmax), 2 * pmax, 1e-6 * pmax);
  EXPECT_TRUE(std::isnan(m.Drain(1.01 * pmax)));
  // Below it: drain = P + R I^2 with I the smaller root of R I^2 - E I + P = 0.
  for (double P : {1000.0, 10e3, 40e3}) {
    const double I = (300 - std::sqrt(300.0 * 300 - 4 * 0.5 * P)) / (2 * 0.5);
    EXPECT_NEAR(m.Drain(P), P + 0.5 * I * I, 1e-9 * P) << P;
  }
}

TEST(Battery, PeukertDrainIsRatedAtTheReferencePowerAndScalesAsPowerToTheK) {
  BatteryParameters b;
  b.model = BatteryModel::kPeukert;
  b.peukert_exponent = 1.2;
  b.reference_power_W = 500;
  const BatteryDischarge m = MakeBatteryDischarge(b);
  EXPECT_DOUBLE_EQ(m.Drain(500.0), 500.0);
  EXPECT_NEAR(m.Drain(2000.0) / m.Drain(1000.0), std::pow(2.0, 1.2), 1e-12);
}

TEST(Battery, EffectiveCapacityIsRatedTimesHealthTimesDeratingAndSocFollowsIt) {
  BatteryParameters b;
  b.rated_capacity_J = 100e3 * 3600;
  b.state_of_health = 0.8;
  b.derating_factor = 0.85;
  b.initial_soc = 0.9;
  b.reserve_fraction = 0.1;
  const BatteryDischarge m = MakeBatteryDischarge(b);
  EXPECT_NEAR(m.capacity_J, 100e3 * 3600 * 0.8 * 0.85, 1e-6);
  EXPECT_NEAR(m.budget_J, (0.9 - 0.1) * m.capacity_J, 1e-6);
  EXPECT_NEAR(m.Soc(m.budget_J), 0.1, 1e-12);
}

TEST(Battery, PeukertShiftsTheCubicLawOptimumByTwoOverThreeKMinusOneToTheThird) {
  // Energy per metre g(P(V)) / V with P = P_h + a V^3 and g ~ P^k is least where
  // k V dP/dV = P: 3k a V^3 = P_h + a V^3, so (3k - 1) a V^3 = P_h against 2 a V^3 = P_h for
  // the ideal battery: V*(k) / V*(1) = (2 / (3k - 1))^(1/3).
  const double ph = 2000, a = 150, k = 1.15;
  BatteryParameters b;
  b.model = BatteryModel::kPeukert;
  b.peukert_exponent = k;
  b.reference_power_W = 1000;
  const BatteryDischarge m = MakeBatteryDischarge(b);
  auto e = [&](double V) { return m.Drain(ph + a * V * V * V) / V; };
  double lo = 0.1, hi = 5;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  while (hi - lo > 1e-12) {
    const double c = hi - g * (hi - lo), d = lo + g * (hi - lo);
    (e(c) < e(d) ? hi : lo) = (e(c) < e(d) ? d : c);
  }
  const double v_ideal = std::cbrt(ph / (2 * a));
  EXPECT_NEAR(0.5 * (lo + hi) / v_ideal, std::cbrt(2 / (3 * k - 1)), 1e-8);
}

TEST(Battery, DeratingInterpolatesLinearlyAndHoldsAtTheEnds) {
  TemperatureDerating d;
  d.enabled = true;
  d.temperature_C = {0, 10, 20};
  d.capacity_factor = {0.6, 0.85, 1.0};
  d.water_temperature_C = 5;
  EXPECT_NEAR(DeratingFactor(d), 0.725, 1e-12);
  d.water_temperature_C = -5;
  EXPECT_DOUBLE_EQ(DeratingFactor(d), 0.6);
  d.water_temperature_C = 30;
  EXPECT_DOUBLE_EQ(DeratingFactor(d), 1.0);
}

}  // namespace
}  // namespace simauv
