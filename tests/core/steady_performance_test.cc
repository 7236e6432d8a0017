// The trimmed steady-performance table: interpolation error against direct trims, its
// derivative, the zero-incidence powering it replaces, and the top-speed search.
#include "core/steady_performance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/powering.h"
#include "missions/vehicle_reader.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;

// Interpolation error of the clamped spline on the 0.01 m/s grid at mid-grid speeds, as a
// fraction of the directly trimmed value.  The spline's error is h^4 f''''/384: tiny on the
// near-cubic power law above 0.5 m/s (< 1e-8), largest in the first interval above 0.3 m/s
// where the trim's pitch changes fast (about 2e-5 measured).
constexpr double kTablePowerTolerance = 1e-4;
constexpr double kTableRpmTolerance = 1e-4;
constexpr double kTableTorqueTolerance = 1e-4;

Vehicle Theseus() { return ReadVehicle(fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus"); }

TEST(SteadyPerformance, TableMatchesDirectTrimsAtMidGridSpeeds) {
  const Vehicle v = Theseus();
  const Environment env;
  const SteadyPerformanceOptions o;
  const SteadyPerformance table(v, env, o);
  ASSERT_TRUE(table.ok()) << table.message();
  double worst_p = 0, worst_n = 0, worst_q = 0;
  for (double V = table.lower_mps() + 0.5 * o.step_mps; V < table.upper_mps(); V += 7 * o.step_mps) {
    const SteadyPerformancePoint d = TrimmedPerformance(v, env, o, V), t = table.At(V);
    ASSERT_TRUE(d.ok && t.ok) << V << ": " << d.message << t.message;
    worst_p = std::max(worst_p, std::abs(t.propulsion_power_W / d.propulsion_power_W - 1));
    worst_n = std::max(worst_n, std::abs(t.n_rps / d.n_rps - 1));
    worst_q = std::max(worst_q, std::abs(t.motor_torque_Nm / d.motor_torque_Nm - 1));
  }
  RecordProperty("worst_power_relative_error", std::to_string(worst_p));
  std::printf(
      "table %d nodes, %d trims, [%.3f, %.3f] m/s; worst relative error at mid-grid: power %.3g, rpm "
      "%.3g, torque %.3g\n",
      table.nodes(), table.trims(), table.lower_mps(), table.upper_mps(), worst_p, worst_n, worst_q);
  EXPECT_LT(worst_p, kTablePowerTolerance);
  EXPECT_LT(worst_n, kTableRpmTolerance);
  EXPECT_LT(worst_q, kTableTorqueTolerance);
}

TEST(SteadyPerformance, PowerSlopeMatchesCentralDifferencesOfTheTable) {
  const Vehicle v = Theseus();
  const SteadyPerformance table(v, Environment{}, SteadyPerformanceOptions{});
  ASSERT_TRUE(table.ok());
  constexpr double kStep = 1e-6, kTolerance = 1e-5;  // relative; differences of a cubic
  for (double V : {0.43, 1.01, 1.777, 2.52}) {
    const double fd =
        (table.At(V + kStep).propulsion_power_W - table.At(V - kStep).propulsion_power_W) / (2 * kStep);
    EXPECT_NEAR(table.At(V).dpower_dstw, fd, kTolerance * std::abs(fd)) << V;
  }
}

TEST(SteadyPerformance, ZeroIncidencePoweringDiffersFromTrimByAtMostTwoPercent) {
  // The model the optimiser used before: the axial balance at zero incidence and zero planes,
  // over the shipped problems' speed bounds (0.8 to 2.6 m/s) and a little beyond.  Below
  // 0.8 m/s the gap grows fast (3.3 % at 0.7, 11.8 % at 0.5 m/s): the trim's pitch and planes.
  const Vehicle v = Theseus();
  const Environment env;
  double worst = 0, worst_at = 0;
  for (double V = 0.8; V <= 3.0 + 1e-9; V += 0.05) {
    double n = 0, p0 = 0;
    ASSERT_TRUE(SteadyPropellerSpeed(v, env, V, &n, &p0, 0.0));
    const SteadyPerformancePoint t = TrimmedPerformance(v, env, SteadyPerformanceOptions{}, V);
    ASSERT_TRUE(t.ok) << t.message;
    const double d = std::abs(p0 / t.propulsion_power_W - 1);
    if (d > worst) worst = d, worst_at = V;
  }
  std::printf(
      "zero-incidence vs trim: worst %.3f %% of propulsion power at %.2f m/s\n", 100 * worst, worst_at);
  EXPECT_LT(worst, 0.02);
  EXPECT_GT(worst, 0.0);
}

TEST(SteadyPerformance, TopSpeedIsWhereTheMotorTorqueRunsOut) {
  const Vehicle v = Theseus();
  const SteadyPerformance table(v, Environment{}, SteadyPerformanceOptions{});
  ASSERT_TRUE(table.ok());
  auto at = [&](double V) { return table.At(V); };
  const double top = TopSpeed(v, at, 0.5, table.upper_mps(), 0.0, INFINITY, 1e-9);
  if (top < table.upper_mps()) {
    EXPECT_TRUE(table.At(top).within_motor_limits);
    EXPECT_FALSE(table.At(top + 1e-6).within_motor_limits);
  }
  // A power ceiling below the top speed's power moves the top speed to where P = ceiling.
  const double ceiling = table.At(1.5).ElectricalPower(v, 50.0);
  const double capped = TopSpeed(v, at, 0.5, table.upper_mps(), 50.0, ceiling, 1e-10);
  EXPECT_NEAR(capped, 1.5, 1e-8);
}

}  // namespace
}  // namespace simauv
