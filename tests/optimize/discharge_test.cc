// Battery discharge models: drain rates, the power ceiling, derating and the budget.
#include <gtest/gtest.h>

#include <cmath>

#include "optimize/discharge.h"
#include "optimize/speed_optimizer.h"
#include "tests/core/test_vehicle.h"

namespace simauv::optimize {
namespace {

TEST(Discharge, OcvResistanceDrainIsDeliveredPowerPlusResistiveLoss) {
  BatterySpec spec;
  spec.capacity_J = 1e7;
  spec.model = BatteryModel::kOcvResistance;
  spec.open_circuit_V = 48;
  spec.resistance_ohm = 0.2;
  const DischargeModel m = MakeDischargeModel(spec, PowerT{}, -1);
  for (double P : {1.0, 100.0, 1000.0, 2500.0}) {
    const double I = (48 - std::sqrt(48 * 48 - 4 * 0.2 * P)) / (2 * 0.2);
    EXPECT_NEAR(m.Drain(P), P + I * I * 0.2, 1e-9 * P) << P;
  }
  EXPECT_NEAR(m.power_ceiling_W, 0.95 * 48 * 48 / (4 * 0.2), 1e-9);
}

TEST(Discharge, PeukertDrainIsRatedAtTheReferencePower) {
  BatterySpec spec;
  spec.capacity_J = 1e7;
  spec.model = BatteryModel::kPeukert;
  spec.peukert_exponent = 1.2;
  spec.reference_power_W = 500;
  const DischargeModel m = MakeDischargeModel(spec, PowerT{}, -1);
  EXPECT_DOUBLE_EQ(m.Drain(500.0), 500.0);
  // Twice the rated power: capacity at 2x rated current is 2^(1-k) = 0.871 (optimisation.md §2).
  EXPECT_NEAR(1000.0 / m.Drain(1000.0), std::pow(2.0, -0.2), 1e-12);
  EXPECT_NEAR(std::pow(2.0, -0.2), 0.871, 5e-4);
}

TEST(Discharge, DeratingInterpolatesAndHoldsAtTheEnds) {
  TemperatureDerating d;
  d.enabled = true;
  d.temperature_C = {-20, 0, 20};
  d.capacity_factor = {0.6, 0.85, 1.0};
  d.water_temperature_C = -10;
  EXPECT_NEAR(DeratingFactor(d), 0.725, 1e-12);
  d.water_temperature_C = 30;
  EXPECT_DOUBLE_EQ(DeratingFactor(d), 1.0);
  d.water_temperature_C = -40;
  EXPECT_DOUBLE_EQ(DeratingFactor(d), 0.6);
  d.enabled = false;
  EXPECT_DOUBLE_EQ(DeratingFactor(d), 1.0);
}

TEST(Discharge, BudgetIsChargeAboveTheReserveOfTheDeratedCapacity) {
  PowerT vehicle;
  vehicle.battery_capacity_J = 4e7;
  vehicle.initial_soc = 0.9;
  BatterySpec spec;  // capacity and SOC from the vehicle
  spec.reserve_fraction = 0.1;
  spec.derating.enabled = true;
  spec.derating.temperature_C = {0, 20};
  spec.derating.capacity_factor = {0.8, 1.0};
  spec.derating.water_temperature_C = 0;
  const DischargeModel m = MakeDischargeModel(spec, vehicle, 0.7);  // re-planning at 70 %
  EXPECT_DOUBLE_EQ(m.capacity_J, 3.2e7);
  EXPECT_DOUBLE_EQ(m.initial_soc, 0.7);
  EXPECT_NEAR(m.budget_J, 0.6 * 3.2e7, 1e-6);
  EXPECT_NEAR(m.Soc(0.6 * 3.2e7), 0.1, 1e-12);
}

TEST(Discharge, ColdWaterShortensTheRangeByTheDeratingFactor) {
  const Vehicle v = testing::MakeTestTorpedo();
  SpeedProblem p;
  p.objective = Objective::kMaxRange;
  Leg leg;
  leg.open = true;
  leg.hotel_W = 100;
  p.legs = {leg};
  p.battery.capacity_J = 10e3 * 3600;
  OptimizeOptions o;
  o.collocation.nodes = 30;
  const Schedule warm = OptimizeSpeedSchedule(v, p, o);
  p.battery.derating.enabled = true;
  p.battery.derating.temperature_C = {-20, 20};
  p.battery.derating.capacity_factor = {0.7, 1.0};
  p.battery.derating.water_temperature_C = -2;
  const Schedule cold = OptimizeSpeedSchedule(v, p, o);
  ASSERT_TRUE(warm.HasAnswer() && cold.HasAnswer());
  // Ideal battery: the optimal speed does not depend on capacity; the range scales with it.
  EXPECT_NEAR(cold.range_m / warm.range_m, 0.835, 1e-6);
  EXPECT_NEAR(cold.nodes.front().stw_mps, warm.nodes.front().stw_mps, 1e-6);
}

}  // namespace
}  // namespace simauv::optimize
