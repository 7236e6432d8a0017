// The shipped REMUS 100 against Prestero (2001): trim at his trial point, and its own
// control computer settling a depth step and a heading step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/state.h"
#include "core/trim.h"
#include "core/units.h"
#include "missions/simulation_run.h"
#include "missions/vehicle_reader.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;

const Vehicle& Remus() {
  static const Vehicle v = ReadVehicle(fs::path(SIMAUV_DATA_DIR) / "vehicles" / "remus100");
  return v;
}

// Prestero (2001): the vehicle at about 1500 rpm made 1.51 m/s; his propeller model is the
// constant thrust X_prop = 3.86 N and torque K_prop = -0.543 N m, in water of 1030 kg/m^3.
constexpr double kTrialSpeedMps = 1.51;
constexpr double kTrialRpm = 1500;
constexpr double kPresteroThrustN = 3.86;
constexpr double kPresteroTorqueNm = 0.543;

TrimResult TrimAtTrial() {
  Environment env;
  env.rho_kgpm3 = 1030;
  TrimOptions o;
  o.stw_mps = kTrialSpeedMps;
  o.depth_m = 10;
  return SolveTrim(Remus(), env, o);
}

// rpm: the screw diameter is calibrated to this point (propulsion.yaml), so this is the
// calibration holding; the band is the precision of "about 1500 rpm", 2 %.
// Thrust: the force on the hull, (1 - t) T, balances the drag; Prestero's 3.86 N is his
// hull drag X_uu u^2 at 3 kn (1.543 m/s: 1.62 x 1.543^2), 4 % above the drag of his hull at
// 1.51 m/s, and his model has no fin drag, which simauv's planes add (4 fins, cd0 0.015:
// 0.47 N, 12 % of the hull's).  Together they put the two figures up to 10 % apart.
TEST(Remus100, TrimAtPresteroTrialSpeedTurnsHisRpmAndGivesHisThrust) {
  const TrimResult r = TrimAtTrial();
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_FALSE(r.motor_limited);
  EXPECT_NEAR(r.rpm, kTrialRpm, 0.02 * kTrialRpm);
  const double net_thrust_N = (1 - Remus().propulsion.thrust_deduction) * r.thrust_N;
  EXPECT_NEAR(net_thrust_N, r.drag_N, 1e-6 * r.drag_N) << "steady: the net thrust balances the drag";
  EXPECT_NEAR(net_thrust_N, kPresteroThrustN, 0.10 * kPresteroThrustN);
  std::printf(
      "REMUS trim at %.2f m/s: %.1f rpm, thrust %.3f N (net %.3f N), torque %.4f N m, J %.3f, "
      "eta0 %.3f, electrical %.1f W\n",
      kTrialSpeedMps, r.rpm, r.thrust_N, net_thrust_N, r.propeller_torque_Nm, r.advance_ratio,
      r.propeller_efficiency, r.electrical_power_W);
}

// Torque: an actuator disc of the screw's area giving this thrust at this inflow has the
// ideal efficiency 2 / (1 + sqrt(1 + C_T)), so no screw needs less torque than
// T V_a / (eta_ideal 2 pi n); real screws reach 50-85 % of ideal, so the torque lies
// between Q_ideal and 2 Q_ideal.  Prestero's 0.543 N m is about 11 Q_ideal (85 W of shaft
// power for 5.8 W of thrust power, more than the brochure's whole 45 W budget for 22 h on
// 1 kWh): it is not a shaft torque this screw can have, and simauv does not reproduce it.
TEST(Remus100, TrimTorqueIsAPropellerTorqueNotPresterosRollMoment) {
  const TrimResult r = TrimAtTrial();
  ASSERT_TRUE(r.converged) << r.message;
  const PropulsionT<double>& p = Remus().propulsion;
  const double va = (1 - p.wake_fraction) * kTrialSpeedMps;
  const double disc_m2 = M_PI * p.diameter_m * p.diameter_m / 4;
  const double ct = r.thrust_N / (0.5 * 1030 * va * va * disc_m2);
  const double eta_ideal = 2 / (1 + std::sqrt(1 + ct));
  const double n_rps = r.rpm / 60;
  const double q_ideal = r.thrust_N * va / (eta_ideal * 2 * M_PI * n_rps);
  std::printf(
      "REMUS torque %.4f N m against the ideal disc's %.4f N m (C_T %.3f, eta_ideal %.3f); Prestero "
      "%.3f\n",
      r.propeller_torque_Nm, q_ideal, ct, eta_ideal, kPresteroTorqueNm);
  EXPECT_GT(r.propeller_torque_Nm, q_ideal);
  EXPECT_LT(r.propeller_torque_Nm, 2 * q_ideal);
  EXPECT_GT(kPresteroTorqueNm, 5 * q_ideal) << "Prestero's K_prop is far above any screw's torque";
  // The brochure: about 22 h at 3 kn on about 1 kWh, 45.5 W in all.
  EXPECT_LT(r.electrical_power_W, 1000.0 / 22 * 1.05);
}

// The control file's own loops at their own rate (10 Hz), flown as `simulate` flies the
// example: a 10 m depth order at 20 s, ramped at the 0.5 m/s depth-rate limit (so 20 s of
// the settling time is the ramp), and a 30 deg heading order at 120 s.  Bands: settled
// within 2 % of the depth step (0.2 m) 50 s after the order, overshoot under 0.3 m (3 %);
// heading within 1 deg 15 s after its order, overshoot under 4 deg; and still there at the
// end (with the earlier yaw-rate gain 0.5 s the heading swung +-6 deg for ever).
// Measured: depth overshoot 0.08 m, settled 41.6 s; heading overshoot 2.5 deg, settled 9.6 s.
TEST(Remus100, DepthAndHeadingStepsSettle) {
  const fs::path mission =
      fs::path(SIMAUV_DATA_DIR).parent_path() / "missions" / "remus100" / "step_depth_heading.yaml";
  const MissionRun run = FlyMissionFile(mission);
  const MissionResult& r = run.result;
  ASSERT_TRUE(r.ok) << r.message;
  double depth_peak = 0, heading_peak_deg = 0, depth_settled_s = 0, heading_settled_s = 0;
  double late_heading_error_deg = 0;
  for (const MissionSample& s : r.samples) {
    const double depth = s.x(StateIndex::kDown);
    const Eigen::Vector3d euler = EulerFromQuaternion(
        s.x(StateIndex::kQw), s.x(StateIndex::kQx), s.x(StateIndex::kQy), s.x(StateIndex::kQz));
    const double heading_deg = std::remainder(euler(2), 2 * M_PI) / kRadPerDeg;
    if (s.t_s >= 20 && s.t_s < 120) {
      depth_peak = std::max(depth_peak, depth);
      if (std::abs(depth - 20) > 0.2) depth_settled_s = s.t_s - 20;
    }
    if (s.t_s >= 120) {
      heading_peak_deg = std::max(heading_peak_deg, heading_deg);
      if (std::abs(heading_deg - 30) > 1.0) heading_settled_s = s.t_s - 120;
    }
    if (s.t_s >= 200)
      late_heading_error_deg = std::max(late_heading_error_deg, std::abs(heading_deg - 30));
  }
  std::printf(
      "REMUS steps: depth overshoot %.3f m, settled %.1f s; heading overshoot %.2f deg, settled %.1f "
      "s\n",
      depth_peak - 20, depth_settled_s, heading_peak_deg - 30, heading_settled_s);
  EXPECT_LT(depth_peak - 20, 0.3);
  EXPECT_LT(depth_settled_s, 50);
  EXPECT_LT(heading_peak_deg - 30, 4.0);
  EXPECT_LT(heading_settled_s, 15);
  EXPECT_LT(late_heading_error_deg, 0.5);
}

}  // namespace
}  // namespace simauv
