// The quick cruise model of endurance/: range equations, capacity and hotel trends, the
// optimal speed against the closed form, an independent 1-D search and the optimiser.
#include "endurance/cruise.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>

#include "endurance/schedule_speed.h"
#include "endurance/study_runner.h"
#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"
#include "tests/optimize/trim_oracle.h"

namespace simauv::endurance {
namespace {

namespace fs = std::filesystem;

// The range equations are linear in usable energy: exact to rounding.
constexpr double kLinearTolerance = 1e-12;
// The 1-D search brackets to 1e-7 m/s; an independent golden section to 1e-10.
constexpr double kSearchTolerance_mps = 1e-5;
// The core's B-series propeller at a near-constant advance ratio and a quadratic hull drag
// make P - P_h nearly cubic in V; what is left (the advance ratio drifting by 1e-3 over
// 1-2.6 m/s, the motor losses) moves the optimum by well under 1 %.
constexpr double kCubicLawTolerance = 0.01;
// Issue 4's bars for the optimiser against the 1-D search.
constexpr double kOptimiserSpeedTolerance_mps = 1e-3;
constexpr double kOptimiserRangeTolerance = 1e-4;

const fs::path kTheseus = fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus";

struct Fixture {
  Vehicle vehicle = ReadVehicle(kTheseus);
  ControllerGains gains = ReadControllerGains(kTheseus, vehicle);
};

const Fixture& Theseus() {
  static const Fixture f;
  return f;
}

CaseSpec Case(double capacity_kWh, double hotel_W, double stw_mps, double current_mps = 0) {
  CaseSpec c;
  c.capacity_kWh = capacity_kWh;
  c.hotel_W = hotel_W;
  c.stw_mps = stw_mps;
  c.current_mps = current_mps;
  c.label = "test";
  return c;
}

double CorePower(const Vehicle& v, double V, double hotel_W) {
  return testing::TrimmedBatteryPower(v, V, hotel_W);
}

TEST(Cruise, RangeEquationsFromPowerAndUsableEnergy) {
  CruisePoint p;
  p.ok = true;
  p.within_motor_limits = true;
  p.stw_mps = 2.0;
  p.power_W = 4000;
  const double usable = 100 * 3.6e6;  // 100 kWh
  const CruiseFigures f = EvaluateCruise(p, -0.5, usable, 300e3);
  ASSERT_TRUE(f.feasible) << f.reason;
  EXPECT_DOUBLE_EQ(f.endurance_s, usable / 4000);
  EXPECT_DOUBLE_EQ(f.range_m, 1.5 * usable / 4000);
  EXPECT_DOUBLE_EQ(f.energy_per_m_J, 4000 / 1.5);
  EXPECT_DOUBLE_EQ(f.margin_J, usable - 300e3 * 4000 / 1.5);
  EXPECT_FALSE(f.reaches_route);  // 135 km of range for a 300 km route
  EXPECT_NEAR(f.margin_fraction, 1 - 300e3 / f.range_m, kLinearTolerance);
}

TEST(Cruise, ACurrentTheVehicleCannotStemIsInfeasible) {
  CruisePoint p;
  p.ok = true;
  p.within_motor_limits = true;
  p.stw_mps = 1.0;
  p.power_W = 3000;
  const CruiseFigures f = EvaluateCruise(p, -1.2, 1e8, 1e5);
  EXPECT_FALSE(f.feasible);
  EXPECT_NE(f.reason.find("cannot stem the current"), std::string::npos) << f.reason;
}

TEST(Cruise, RangeGrowsWithCapacityInProportion) {
  const Fixture& t = Theseus();
  StudyOptions o;
  double previous = 0;
  const double base = RunCase(t.vehicle, t.gains, o, Case(100, 2000, 2.0), 0).quick.range_m;
  for (double kWh : {100.0, 150.0, 200.0, 250.0, 300.0}) {
    const CaseResult r = RunCase(t.vehicle, t.gains, o, Case(kWh, 2000, 2.0), 0);
    ASSERT_EQ(r.status, CaseStatus::kOk) << r.message;
    EXPECT_GT(r.quick.range_m, previous);
    EXPECT_NEAR(r.quick.range_m / base, kWh / 100.0, kLinearTolerance);
    previous = r.quick.range_m;
  }
  // A degraded, cold pack is the same as a smaller one.
  CaseSpec aged = Case(250, 2000, 2.0);
  aged.capacity_fraction = 0.8;
  aged.temperature_factor = 0.85;
  const CaseResult a = RunCase(t.vehicle, t.gains, o, aged, 0);
  const CaseResult s = RunCase(t.vehicle, t.gains, o, Case(170, 2000, 2.0), 0);
  EXPECT_NEAR(a.quick.range_m / s.quick.range_m, 1.0, kLinearTolerance);
}

TEST(Cruise, RangeFallsWithHotelLoadAtAFixedAndAtTheOptimalSpeed) {
  const Fixture& t = Theseus();
  StudyOptions o;
  double fixed = INFINITY, optimal = INFINITY, v_star = 0;
  for (double hotel : {500.0, 1000.0, 2000.0, 3000.0, 5000.0}) {
    const CaseResult r = RunCase(t.vehicle, t.gains, o, Case(250, hotel, 2.0), 0);
    ASSERT_EQ(r.status, CaseStatus::kOk) << r.message;
    EXPECT_LT(r.quick.range_m, fixed) << hotel;
    EXPECT_LT(r.at_optimal.range_m, optimal) << hotel;
    // A larger hotel load pays for a faster transit (optimisation.md §1).
    EXPECT_GT(r.optimal.stw_mps, v_star) << hotel;
    fixed = r.quick.range_m;
    optimal = r.at_optimal.range_m;
    v_star = r.optimal.stw_mps;
  }
}

TEST(Cruise, OptimalSpeedMatchesAnIndependentOneDimensionalSearch) {
  const Fixture& t = Theseus();
  for (double c : {-0.3, 0.0, 0.3}) {
    Vehicle v = t.vehicle;
    v.power.hotel_W = 2000;
    const CruiseModel model(v, Environment{}, QuickModel::kSteady, t.gains, CaseBallast{});
    const OptimalSpeed o = OptimalCruiseSpeed(model, c, 0.5, 3.0);
    ASSERT_TRUE(o.ok) << o.message;
    const double oracle = testing::GoldenSectionMinimum(
        [&](double V) { return CorePower(v, V, 2000) / (V + c); }, 0.5, 3.0);
    EXPECT_NEAR(o.stw_mps, oracle, kSearchTolerance_mps) << "current " << c;
    EXPECT_FALSE(o.at_bound);
  }
}

// Minimum of (P_h + k V^n) / (V + c): the root of (n - 1) k V^n + n k c V^(n-1) = P_h (the
// derivative's numerator, increasing in V), by bisection.  n = 3 is the cubic law.
double PowerLawOptimalSpeed(double p_h, double k, double n, double c) {
  double lo = std::max(1e-3, -c + 1e-3), hi = 10.0;
  for (int i = 0; i < 200; ++i) {
    const double V = 0.5 * (lo + hi);
    ((n - 1) * k * std::pow(V, n) + n * k * c * std::pow(V, n - 1) > p_h ? hi : lo) = V;
  }
  return 0.5 * (lo + hi);
}

// The hull's friction drag follows the ITTC-57 line (C_F falls with Re), so Theseus's
// propulsion power grows as V^n with n a little below 3: n is measured from the model's own
// power at 1.8 and 2.2 m/s, k at 2 m/s, and the power law's optimum is the oracle.
TEST(Cruise, OptimalSpeedMatchesTheCubicClosedFormWithCurrents) {
  const Fixture& t = Theseus();
  const double hotel = 2000;
  const double hotel_at_battery = hotel / t.vehicle.power.distribution_efficiency;
  const auto propulsion = [&](double V) { return CorePower(t.vehicle, V, hotel) - hotel_at_battery; };
  const double n = std::log(propulsion(2.2) / propulsion(1.8)) / std::log(2.2 / 1.8);
  EXPECT_GT(n, 2.6);
  EXPECT_LT(n, 3.0);  // the friction coefficient falls with speed
  const double k = propulsion(2.0) / std::pow(2.0, n);
  Vehicle v = t.vehicle;
  v.power.hotel_W = hotel;
  const CruiseModel model(v, Environment{}, QuickModel::kSteady, t.gains, CaseBallast{});
  double previous = INFINITY;
  for (double c : {-0.3, -0.1, 0.0, 0.1, 0.3}) {
    const double closed = PowerLawOptimalSpeed(hotel_at_battery, k, n, c);
    const OptimalSpeed o = OptimalCruiseSpeed(model, c, 0.5, 3.0);
    ASSERT_TRUE(o.ok) << o.message;
    EXPECT_NEAR(o.stw_mps / closed, 1.0, kCubicLawTolerance) << "current " << c;
    // Speed up into a head current, slow down with a following one.
    EXPECT_LT(o.stw_mps, previous);
    previous = o.stw_mps;
  }
  // No current: the closed form (P_h / ((n - 1) k))^(1/n); n = 3 is the cubic law's.
  EXPECT_NEAR(PowerLawOptimalSpeed(hotel_at_battery, k, n, 0.0),
      std::pow(hotel_at_battery / ((n - 1) * k), 1 / n), 1e-9);
  EXPECT_NEAR(PowerLawOptimalSpeed(hotel_at_battery, k, 3.0, -0.3),
      CubicLawOptimalSpeed(hotel_at_battery, k, -0.3), 1e-9);
}

TEST(Cruise, CubicClosedFormReproducesTheWorkedExample) {
  // optimisation.md §1: P = 8 W + 40 V^3, E = 1.5 kWh: 0.4642 m/s; with currents the table.
  EXPECT_NEAR(CubicLawOptimalSpeed(8, 40, 0.0), 0.4642, 1e-4);
  EXPECT_NEAR(CubicLawOptimalSpeed(8, 40, -0.3), 0.672, 1e-3);
  EXPECT_NEAR(CubicLawOptimalSpeed(8, 40, 0.3), 0.353, 1e-3);
}

TEST(Cruise, OptimalSpeedMatchesTheOptimisersSchedule) {
  const Fixture& t = Theseus();
  StudyOptions o;
  o.stw_min_mps = 0.5;
  o.stw_max_mps = 3.0;
  for (double c : {0.0, -0.3}) {
    CaseSpec spec = Case(250, 2000, 2.0, c);
    spec.speed = SpeedChoice::kSchedule;
    const CaseResult r = RunCase(t.vehicle, t.gains, o, spec, 0);
    ASSERT_EQ(r.status, CaseStatus::kOk) << r.message;
    ASSERT_TRUE(r.schedule && r.schedule->ok) << r.message;
    EXPECT_NEAR(r.schedule->mean_stw_mps, r.optimal.stw_mps, kOptimiserSpeedTolerance_mps)
        << "current " << c;
    EXPECT_NEAR(r.schedule->max_stw_mps - r.schedule->min_stw_mps, 0.0, kOptimiserSpeedTolerance_mps);
    EXPECT_NEAR(r.schedule->range_m / r.at_optimal.range_m, 1.0, kOptimiserRangeTolerance)
        << "current " << c;
  }
}

TEST(Cruise, ASpeedBeyondTheMotorIsInfeasibleNotAFailure) {
  const Fixture& t = Theseus();
  const CaseResult r = RunCase(t.vehicle, t.gains, StudyOptions{}, Case(250, 2000, 6.0), 0);
  EXPECT_EQ(r.status, CaseStatus::kInfeasible) << r.message;
  EXPECT_NE(r.message.find("beyond the motor"), std::string::npos) << r.message;
}

TEST(Cruise, TrimModelSeesAnUncompensatedPayloadTheSteadyModelDoesNot) {
  const Fixture& t = Theseus();
  StudyOptions o;
  CaseSpec light = Case(250, 2000, 2.0), heavy = Case(250, 2000, 2.0);
  light.payload_kg = 0;
  heavy.payload_kg = 200;
  const double steady_light = RunCase(t.vehicle, t.gains, o, light, 0).quick.range_m;
  const double steady_heavy = RunCase(t.vehicle, t.gains, o, heavy, 0).quick.range_m;
  EXPECT_DOUBLE_EQ(steady_light, steady_heavy);
  o.quick_model = QuickModel::kTrim;
  const CaseResult a = RunCase(t.vehicle, t.gains, o, light, 0),
                   b = RunCase(t.vehicle, t.gains, o, heavy, 0);
  ASSERT_EQ(a.status, CaseStatus::kOk) << a.message;
  ASSERT_EQ(b.status, CaseStatus::kOk) << b.message;
  EXPECT_LT(b.quick.range_m, a.quick.range_m);
  // Compensated by the tanks, the payload costs nothing again (to the trim's tolerance).
  o.payload_ballast = PayloadBallast::kCompensated;
  const CaseResult c = RunCase(t.vehicle, t.gains, o, heavy, 0);
  ASSERT_EQ(c.status, CaseStatus::kOk) << c.message;
  EXPECT_NEAR(c.quick.range_m / a.quick.range_m, 1.0, 1e-3);
}

}  // namespace
}  // namespace simauv::endurance
