// The shipped Theseus vehicle against the paper: Table 1 rpm bands, roll from torque, sanity.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/hull_forces.h"
#include "core/simulator.h"
#include "core/trim.h"
#include "core/units.h"
#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"

namespace simauv {
namespace {

const Vehicle& Theseus() {
  static const Vehicle v = ReadVehicle(std::string(SIMAUV_DATA_DIR) + "/vehicles/theseus");
  return v;
}

TrimResult TrimAt(double speed) {
  TrimOptions o;
  o.stw_mps = speed;
  return SolveTrim(Theseus(), Environment{}, o);
}

// Table 1 (1996 Nanoose trials): 1.534 +- 0.04 m/s at 173.9 +- 2.1 rpm and 2.064 m/s at
// 230.2 +- 2.1 rpm.  The drag is calibrated to these two points (hydrodynamics.yaml
// friction_area_m2, the ITTC-57 friction line at each speed),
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

// One g: the mass and volume of mass.yaml and the simulation's weight and buoyancy use the
// same standard gravity, so the declared vehicle is neutral with its tanks half full (the
// file's net weight, 0) and its envelope displaces the paper's 119 kN (Figure 1 caption).
TEST(Theseus, WeightEqualsBuoyancyPlusDeclaredNetWeightWithOneG) {
  constexpr double kDeclaredNetWeightKg = 0.0;  // mass.yaml: "neutral buoyancy ... half full"
  constexpr double kPaperDisplacementN = 119e3;
  const Environment env{};
  EXPECT_EQ(env.gravity_mps2, kStandardGravityMps2);
  const Vehicle& v = Theseus();
  const double g = env.gravity_mps2, rho = env.rho_kgpm3;
  const double m =
      v.mass.mass_kg + v.mass.fore.initial_fill_kg + v.mass.aft.initial_fill_kg + v.mass.payload_kg;
  // 0.01 kg: the files' five significant figures.
  EXPECT_NEAR(m * g, rho * g * v.mass.volume_m3 + kDeclaredNetWeightKg * g, 0.01 * g);
  EXPECT_NEAR(rho * g * v.mass.volume_m3, kPaperDisplacementN, 1.0);
  // The hydrostatic wrench the dynamics apply, level: no net heave force.
  const MassProperties<double> mp = CombinedMass<double>(
      v, v.mass.fore.initial_fill_kg, v.mass.aft.initial_fill_kg, v.mass.payload_kg);
  EXPECT_NEAR(
      HydrostaticWrench<double>(v, mp, Vec3(0, 0, 1), env)(2), kDeclaredNetWeightKg * g, 0.01 * g);
}

// The paper's pitch correction (s4.0): "set to correct one degree of pitch with a preset
// virtual sternplane deflection, regardless of speed, so this corrective action is more
// effective as speed increases".  In the model it is a constant sternplane bias of
// -G(sternplane, pitch) x 1 deg (core/controller.cc), i.e. the pitch loop's set point moved
// 1 deg nose up.  Closed-loop steady state (depth held by the bow planes' integral, flight
// path level, so w = U theta): the moment balance U^2 [a theta + b (theta - theta_c)] =
// K_h theta, hydrodynamics ~ U^2 (a: hull and bow planes, b: the P loop through the tail),
// hydrostatics K_h = W BG speed-independent, gives the pitch the correction adds as
//   theta / (theta_c - theta) = r(U) with 1 / r = a / (-b) + K_h / (-b U^2):
// 1/r is linear in 1/U^2, and the pitch grows with speed towards theta_c b / (a + b).
TEST(Theseus, PitchCorrectionIsAPresetSternplaneWhoseEffectGrowsWithSpeed) {
  const ControllerGains with = ReadControllerGains(std::string(SIMAUV_DATA_DIR) + "/vehicles/theseus");
  ControllerGains without = with;
  without.pitch_correction_rad = 0;
  ASSERT_NEAR(with.pitch_correction_rad, kRadPerDeg, 1e-12);  // control.yaml: 1 deg (paper)
  const double speeds[] = {1.0, 1.5, 2.0, 2.3};
  double added[4], inv_r[4];
  for (int i = 0; i < 4; ++i) {
    TrimOptions o;
    o.stw_mps = speeds[i];
    o.controller = &with;
    const TrimResult a = SolveTrim(Theseus(), Environment{}, o);
    o.controller = &without;
    const TrimResult b = SolveTrim(Theseus(), Environment{}, o);
    ASSERT_TRUE(a.converged && b.converged) << a.message << b.message;
    added[i] = a.pitch_rad - b.pitch_rad;
    inv_r[i] = (with.pitch_correction_rad - added[i]) / added[i];
    std::printf(
        "U %.1f m/s: pitch %.3f deg with the correction, %.3f without: adds %.3f deg "
        "(%.0f %% of 1 deg); virtual sternplane %.3f vs %.3f deg\n",
        speeds[i], a.pitch_rad * kDegPerRad, b.pitch_rad * kDegPerRad, added[i] * kDegPerRad,
        100 * added[i] / with.pitch_correction_rad, a.sternplane_rad * kDegPerRad,
        b.sternplane_rad * kDegPerRad);
  }
  for (int i = 0; i < 4; ++i) {
    EXPECT_GT(added[i], 0.0);
    EXPECT_LT(added[i], with.pitch_correction_rad);
    if (i > 0) {
      EXPECT_GT(added[i], added[i - 1]) << "more effective as speed increases";
    }
  }
  // 1/r linear in 1/U^2: the line through 1.0 and 2.3 m/s predicts 1.5 and 2.0 m/s within 3 %
  // (what is not ~U^2: the propeller's Reynolds-dependent load, plane stall, roll coupling).
  constexpr double kLinearityTolerance = 0.03;
  const auto x = [&](int i) { return 1.0 / (speeds[i] * speeds[i]); };
  const double slope = (inv_r[3] - inv_r[0]) / (x(3) - x(0));
  for (int i : {1, 2}) {
    const double predicted = inv_r[0] + slope * (x(i) - x(0));
    EXPECT_NEAR(inv_r[i], predicted, kLinearityTolerance * std::abs(inv_r[i])) << speeds[i];
  }
  EXPECT_GT(slope, 0.0);  // the hydrostatic restoring is what the correction works against
}

}  // namespace
}  // namespace simauv
