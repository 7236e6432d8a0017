// The shipped Theseus vehicle against the paper: Table 1 rpm bands, roll from torque, sanity.
#include <gtest/gtest.h>

#include "core/hull_forces.h"
#include "core/simulator.h"
#include "core/trim.h"
#include "missions/vehicle_reader.h"

namespace simauv {
namespace {

const Vehicle& Theseus() {
  static const Vehicle v = ReadVehicle(std::string(SIMAUV_DATA_DIR) + "/vehicles/theseus");
  return v;
}

TrimResult TrimAt(double speed) {
  TrimOptions o;
  o.speed_mps = speed;
  return SolveTrim(Theseus(), Environment{}, o);
}

// Table 1 (1996 Nanoose trials): 1.534 +- 0.04 m/s at 173.9 +- 2.1 rpm and 2.064 m/s at
// 230.2 +- 2.1 rpm.  The drag is calibrated to these two points (hydrodynamics.yaml Xuu),
// so this is the calibration holding, not a validation.
TEST(Theseus, TrimRpmInsideTable1OneSigmaBand) {
  const TrimResult a = TrimAt(1.534), b = TrimAt(2.064);
  ASSERT_TRUE(a.converged && b.converged);
  EXPECT_NEAR(a.rpm, 173.9, 2.1);
  EXPECT_NEAR(b.rpm, 230.2, 2.1);
  EXPECT_FALSE(a.motor_limited);
  EXPECT_FALSE(b.motor_limited);
}

// "propeller torque (which by itself would roll Theseus about 1.5 degrees)" (s4.0): the
// metacentric height is set from this at 2 m/s with the roll planes at zero.
TEST(Theseus, PropellerTorqueAloneRollsAboutOneAndAHalfDegrees) {
  const TrimResult r = TrimAt(2.0);
  EXPECT_NEAR(std::abs(r.roll_rad) * 180 / M_PI, 1.5, 0.1);
}

TEST(Theseus, AddedMassSymmetricPositiveDefiniteAndPlausible) {
  const Mat6T<double> MA = AddedMassMatrix<double>(Theseus().hull, 1025.0);
  EXPECT_LT((MA - MA.transpose()).norm(), 1e-9 * MA.norm());
  Eigen::SelfAdjointEigenSolver<Mat6T<double>> es(MA);
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  // Heave added mass of a slender body is about its displaced mass (Lamb k2 ~ 0.95); the
  // two large horizontal bow planes and the X tail add to it (fin-span strip correction).
  const double k_heave = MA(2, 2) / (1025 * Theseus().mass.volume_m3);
  EXPECT_GT(k_heave, 0.9);
  EXPECT_LT(k_heave, 1.5);
  // Sway sees the X tail but not the horizontal bow planes: less than heave.
  EXPECT_LT(MA(1, 1), MA(2, 2));
}

// The trimmed vehicle flies on without planes or rpm changing: 30 min open loop.
TEST(Theseus, OpenLoopHalfHourFromTrimStaysLevel) {
  const TrimResult r = TrimAt(2.0);
  PilotSchedule s{{0.0}, {r.command}};
  const SimulationResult sim = SimulatePilot(Theseus(), Environment{}, r.state, s, 1800.0, 60.0);
  ASSERT_TRUE(sim.ok) << sim.message;
  const auto& xf = sim.samples.back().x;
  EXPECT_NEAR(xf(StateIndex::kDown), r.state(StateIndex::kDown), 0.05);
  EXPECT_NEAR(xf(StateIndex::kU), r.state(StateIndex::kU), 1e-4);
}

}  // namespace
}  // namespace simauv
