// Optimal cruise speed against its oracles: 1-D search over direct trims (SolveTrim, not the
// optimiser's table), closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "missions/vehicle_reader.h"
#include "optimize/speed_optimizer.h"
#include "tests/core/test_vehicle.h"
#include "tests/optimize/trim_oracle.h"

namespace simauv::optimize {
namespace {

// Issue 4's bars: 1e-3 m/s in speed, 1e-4 relative in range.
constexpr double kSpeedTolerance = 1e-3;
constexpr double kRangeTolerance = 1e-4;
constexpr double kCapacity_J = 10e3 * 3600;  // 10 kWh
constexpr double kHotel_W = 100;

// Golden-section minimiser of f on [a, b] to 1e-10 (the oracle: independent of optimize/).
// Battery power at V with hotel load, from `simauv trim`'s model: SolveTrim in the vehicle's
// first mode at 50 m, its own hotel load swapped for hotel_W (battery power is linear in it).
double CorePower(const Vehicle& v, double V, double hotel_W) {
  return testing::TrimmedBatteryPower(v, V, hotel_W);
}

SpeedProblem OneLeg(double along_mps, double cross_mps = 0, Objective objective = Objective::kMaxRange) {
  SpeedProblem p;
  p.objective = objective;
  Leg leg;
  leg.open = objective == Objective::kMaxRange;
  leg.length_m = leg.open ? 0 : 100e3;
  leg.hotel_W = kHotel_W;
  leg.current_along_mps = along_mps;
  leg.current_cross_mps = cross_mps;
  p.legs.push_back(leg);
  p.stw_min_mps = 0.2;
  p.stw_max_mps = 2.6;
  p.battery.capacity_J = kCapacity_J;
  p.battery.initial_soc = 1.0;
  return p;
}

OptimizeOptions Options(
    SolverKind solver = SolverKind::kIpopt, Scheme scheme = Scheme::kHermiteSimpson) {
  OptimizeOptions o;
  o.solver = solver;
  o.collocation.nodes = 40;
  o.collocation.scheme = scheme;
  return o;
}

// The oracle for one leg: minimiser of (P(V) + P_h) / w(V) and the range it gives.
void ExpectMatchesOracle(const Schedule& s, const Vehicle& v, double along, double cross) {
  ASSERT_TRUE(s.HasAnswer()) << s.message;
  EXPECT_EQ(s.status, PlanStatus::kOptimal) << s.message;
  auto w = [&](double V) { return along + std::sqrt(V * V - cross * cross); };
  const double lo = std::max(0.2, std::hypot(cross, std::max(0.0, 0.05 - along)) + 1e-3);
  const double v_star =
      testing::GoldenSectionMinimum([&](double V) { return CorePower(v, V, kHotel_W) / w(V); }, lo, 2.6);
  const double range = kCapacity_J * w(v_star) / CorePower(v, v_star, kHotel_W);
  for (const ScheduleNode& n : s.nodes) EXPECT_NEAR(n.stw_mps, v_star, kSpeedTolerance);
  EXPECT_NEAR(s.range_m / range, 1.0, kRangeTolerance)
      << s.range_m << " m vs the oracle's " << range << " m";
}

TEST(SpeedOracle, StillWaterOneLegIdealMatchesOneDimensionalSearch) {
  const Vehicle v = testing::MakeTestTorpedo();
  for (Scheme scheme : {Scheme::kTrapezoidal, Scheme::kHermiteSimpson}) {
    SCOPED_TRACE(SchemeName(scheme));
    ExpectMatchesOracle(
        OptimizeSpeedSchedule(v, OneLeg(0.0), Options(SolverKind::kIpopt, scheme)), v, 0.0, 0.0);
  }
  ExpectMatchesOracle(OptimizeSpeedSchedule(v, OneLeg(0.0), Options(SolverKind::kNlopt)), v, 0.0, 0.0);
}

TEST(SpeedOracle, TheseusStillWaterOptimumIsTrimsNotTheZeroIncidenceOne) {
  // Theseus (2 kW hotel, 250 kWh): the optimiser's optimum against a golden-section search
  // over direct SolveTrim powers.  The zero-incidence powering it used before puts the
  // optimum 3.8e-4 m/s slower and the range 2e-4 longer, so these bars tell the two apart;
  // the table's interpolation error (< 1e-8 of power near 1.9 m/s) is far inside them.
  constexpr double kTrimSpeedTolerance = 5e-5;  // m/s
  constexpr double kTrimRangeTolerance = 2e-5;  // relative
  const Vehicle v = ReadVehicle(std::filesystem::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus");
  SpeedProblem p = OneLeg(0.0);
  p.legs[0].hotel_W = -1;  // the vehicle's 2 kW
  p.stw_min_mps = 0.8;
  p.battery.capacity_J = 250e3 * 3600;
  OptimizeOptions o = Options();
  o.collocation.nodes = 60;
  const Schedule s = OptimizeSpeedSchedule(v, p, o);
  ASSERT_TRUE(s.HasAnswer()) << s.message;
  const double hotel = v.power.hotel_W;
  const double v_star =
      testing::GoldenSectionMinimum([&](double V) { return CorePower(v, V, hotel) / V; }, 0.8, 2.6);
  const double range = 250e3 * 3600 * v_star / CorePower(v, v_star, hotel);
  std::printf("Theseus still water: schedule %.6f m/s %.1f m, trim search %.6f m/s %.1f m\n",
      s.nodes.front().stw_mps, s.range_m, v_star, range);
  for (const ScheduleNode& n : s.nodes) EXPECT_NEAR(n.stw_mps, v_star, kTrimSpeedTolerance);
  EXPECT_NEAR(s.range_m / range, 1.0, kTrimRangeTolerance);
}

TEST(SpeedOracle, StillWaterOptimumHasPropulsionAtHalfTheHotelPower) {
  // The test torpedo's resistance is Xuu u|u| and its planes' drag ~ u^2, so its battery power
  // is exactly P_h / eta_dist + k V^3 and v* = (P_h / 2k)^(1/3) (optimisation.md §1).
  const Vehicle v = testing::MakeTestTorpedo();
  const double k = CorePower(v, 1.0, 0.0);
  const double ph = kHotel_W / v.power.distribution_efficiency;
  const Schedule s = OptimizeSpeedSchedule(v, OneLeg(0.0), Options());
  ASSERT_TRUE(s.HasAnswer()) << s.message;
  EXPECT_NEAR(s.nodes.front().stw_mps, std::cbrt(ph / (2 * k)), kSpeedTolerance);
  EXPECT_NEAR(s.nodes.front().power_W / ph, 1.5, 1e-3);
}

TEST(SpeedOracle, AlongTrackCurrentMatchesSearchAndCubic) {
  const Vehicle v = testing::MakeTestTorpedo();
  const double k = CorePower(v, 1.0, 0.0);
  const double ph = kHotel_W / v.power.distribution_efficiency;
  for (double c : {-0.3, -0.1, 0.2, 0.4}) {
    SCOPED_TRACE(c);
    const Schedule s = OptimizeSpeedSchedule(v, OneLeg(c), Options());
    ExpectMatchesOracle(s, v, c, 0.0);
    // 2k v^3 + 3k c v^2 - P_h = 0, its positive root by bisection.
    double a = std::max(0.0, -c) + 1e-9, b = 5.0;
    for (int i = 0; i < 200; ++i) {
      const double m = 0.5 * (a + b);
      (2 * k * m * m * m + 3 * k * c * m * m - ph < 0 ? a : b) = m;
    }
    EXPECT_NEAR(s.nodes.front().stw_mps, a, kSpeedTolerance);
    // Speed up into a head current, slow down with a following one.
    EXPECT_EQ(s.nodes.front().stw_mps > std::cbrt(ph / (2 * k)), c < 0);
  }
}

TEST(SpeedOracle, CrossCurrentIsCrabbedInto) {
  const Vehicle v = testing::MakeTestTorpedo();
  ExpectMatchesOracle(OptimizeSpeedSchedule(v, OneLeg(-0.1, 0.4), Options()), v, -0.1, 0.4);
  ExpectMatchesOracle(
      OptimizeSpeedSchedule(v, OneLeg(-0.1, 0.4), Options(SolverKind::kNlopt)), v, -0.1, 0.4);
}

TEST(SpeedOracle, PeukertExponentLowersTheOptimumByTheClosedFormRatio) {
  // With P = P_h + k V^3 and a drain ~ P^n, v* = (P_h / ((3n - 1) k))^(1/3): lower for n > 1,
  // by the ratio (2 / (3n - 1))^(1/3) (optimisation.md §1 table).
  const Vehicle v = testing::MakeTestTorpedo();
  const double v1 = OptimizeSpeedSchedule(v, OneLeg(0.0), Options()).nodes.front().stw_mps;
  for (double n : {1.05, 1.1, 1.2, 1.3}) {
    SCOPED_TRACE(n);
    SpeedProblem p = OneLeg(0.0);
    p.battery.model = BatteryModel::kPeukert;
    p.battery.peukert_exponent = n;
    p.battery.reference_power_W = 150;
    const Schedule s = OptimizeSpeedSchedule(v, p, Options());
    ASSERT_TRUE(s.HasAnswer()) << s.message;
    const double vn = s.nodes.front().stw_mps;
    EXPECT_LT(vn, v1);
    EXPECT_NEAR(vn / v1, std::cbrt(2.0 / (3.0 * n - 1.0)), 1e-3);
  }
}

TEST(SpeedOracle, InternalResistanceMovesTheOptimumSlightlyLower) {
  const Vehicle v = testing::MakeTestTorpedo();
  const Schedule ideal = OptimizeSpeedSchedule(v, OneLeg(0.0), Options());
  SpeedProblem p = OneLeg(0.0);
  p.battery.model = BatteryModel::kOcvResistance;
  p.battery.open_circuit_V = 48;
  p.battery.resistance_ohm = 0.5;  // ceiling E^2/4R = 1152 W
  const Schedule s = OptimizeSpeedSchedule(v, p, Options());
  ASSERT_TRUE(s.HasAnswer()) << s.message;
  const double ph = kHotel_W;
  const double v_star = testing::GoldenSectionMinimum(
      [&](double V) {
        const double P = CorePower(v, V, ph);
        const double e = 48, r = 0.5;
        return e * (e - std::sqrt(e * e - 4 * r * P)) / (2 * r) / V;
      },
      0.2, 2.6);
  EXPECT_NEAR(s.nodes.front().stw_mps, v_star, kSpeedTolerance);
  EXPECT_LT(s.nodes.front().stw_mps, ideal.nodes.front().stw_mps);
}

TEST(SpeedOracle, PowerCeilingBindsInTheLeastTime) {
  // Least time on a fixed leg with plenty of energy: as fast as the OCV-R ceiling allows.
  const Vehicle v = testing::MakeTestTorpedo();
  SpeedProblem p = OneLeg(0.0, 0.0, Objective::kMinTime);
  p.battery.model = BatteryModel::kOcvResistance;
  p.battery.open_circuit_V = 48;
  p.battery.resistance_ohm = 1.0;  // E^2/4R = 576 W; 95 % of it = 547.2 W
  const Schedule s = OptimizeSpeedSchedule(v, p, Options());
  ASSERT_TRUE(s.HasAnswer()) << s.message;
  for (const ScheduleNode& n : s.nodes) EXPECT_NEAR(n.power_W, 0.95 * 576, 0.05);
  EXPECT_LE(s.defect.max_power_violation_W, 1e-3);
}

TEST(SpeedOracle, LeastEnergyOnAFixedLegMatchesSearch) {
  const Vehicle v = testing::MakeTestTorpedo();
  const Schedule s = OptimizeSpeedSchedule(v, OneLeg(0.15, 0.0, Objective::kMinEnergy), Options());
  ASSERT_TRUE(s.HasAnswer()) << s.message;
  const double v_star = testing::GoldenSectionMinimum(
      [&](double V) { return CorePower(v, V, kHotel_W) / (V + 0.15); }, 0.2, 2.6);
  EXPECT_NEAR(s.nodes.front().stw_mps, v_star, kSpeedTolerance);
  EXPECT_NEAR(s.energy_J / (100e3 * CorePower(v, v_star, kHotel_W) / (v_star + 0.15)), 1.0, 1e-6);
}

TEST(SpeedOracle, LeastTimeSpendsTheBudgetAtTheFastestAffordableSpeed) {
  const Vehicle v = testing::MakeTestTorpedo();
  SpeedProblem p = OneLeg(0.0, 0.0, Objective::kMinTime);
  p.battery.capacity_J = 5.0e3 * 3600;  // 5 kWh for 100 km: 3.42 kWh at the best speed
  const Schedule s = OptimizeSpeedSchedule(v, p, Options());
  ASSERT_TRUE(s.HasAnswer()) << s.message;
  // The speed V with 100 km x P(V) / V = 2 kWh, above the energy optimum.
  double a = 1.3, b = 2.6;
  for (int i = 0; i < 100; ++i) {
    const double m = 0.5 * (a + b);
    (100e3 * CorePower(v, m, kHotel_W) / m < p.battery.capacity_J ? a : b) = m;
  }
  EXPECT_NEAR(s.nodes.front().stw_mps, a, kSpeedTolerance);
  EXPECT_NEAR(s.energy_J / p.battery.capacity_J, 1.0, 1e-6);
}

}  // namespace
}  // namespace simauv::optimize
