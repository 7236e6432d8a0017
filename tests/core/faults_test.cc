// Faults in a flown mission (core/faults.h, core/fault_runner.h) against independent
// answers: the rigid body after a point-mass change against CombinedMass's point-mass
// payload, the steady ascent after a drop weight and the steady sink after a flood against
// the terminal velocity of the buoyancy change on the hull's and planes' heave drag, and the
// saturation count of a plane jammed at its stop against the time it was jammed there.
#include "core/faults.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/mission.h"
#include "core/rigid_body.h"
#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;
using I = StateIndex;

fs::path TheseusFolder() { return fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus"; }

const Vehicle& Theseus() {
  static const Vehicle v = ReadVehicle(TheseusFolder());
  return v;
}

ControllerGains GainsWithoutEmergency() {
  ControllerGains g = ReadControllerGains(TheseusFolder(), Theseus());
  g.emergency = EmergencyPlan{};
  return g;
}

// A point mass added to the hull is the same rigid body as CombinedMass with that mass as
// its payload at the same point (a second path: the payload term of CombinedMass).
TEST(Faults, PointMassMatchesCombinedMassPayload) {
  Vehicle v = Theseus();
  const Vec3 r(1.7, -0.2, 0.4);
  const double dm = 321.0;
  v.mass.payload_position_m = r;
  const MassProperties<double> as_payload = CombinedMass<double>(v, 10.0, 20.0, dm);
  Vehicle w = Theseus();
  AddPointMass(&w.mass, dm, r);
  const MassProperties<double> as_hull = CombinedMass<double>(w, 10.0, 20.0, 0.0);
  EXPECT_NEAR(as_hull.mass_kg, as_payload.mass_kg, 1e-9);
  EXPECT_LT((as_hull.cg_m - as_payload.cg_m).norm(), 1e-12);
  EXPECT_LT((as_hull.inertia_origin_kgm2 - as_payload.inertia_origin_kgm2).norm(), 1e-6);
  // And removing it gives the hull back.
  AddPointMass(&w.mass, -dm, r);
  EXPECT_NEAR(w.mass.mass_kg, Theseus().mass.mass_kg, 1e-9);
  EXPECT_LT((w.mass.cg_m - Theseus().mass.cg_m).norm(), 1e-12);
  EXPECT_LT((w.mass.inertia_cg_kgm2 - Theseus().mass.inertia_cg_kgm2).norm(), 1e-6);
  EXPECT_THROW(AddPointMass(&w.mass, -2 * w.mass.mass_kg, r), std::invalid_argument);
}

// Heave drag area C_D A of the vehicle in pure heave (u = 0), from the vehicle's data
// alone: the hull's crossflow stations, sum cd_k D_k dx_k (trapezoid weights), and each
// plane at 90 deg angle of attack, whose normal force coefficient is the lift curve's
// saturation a s tanh(pi / 2 / s) (planes.yaml: lift slope a, stall scale s), on the plane
// area times the share of the heave velocity normal to it (cos G) and the share of its
// force that is vertical (cos G again).
double HeaveDragArea(const Vehicle& v) {
  const HullT<double>& h = v.hull;
  double cda = 0;
  const std::size_t n = h.station_x_m.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double lo = h.station_x_m[k == 0 ? 0 : k - 1], hi = h.station_x_m[k + 1 == n ? k : k + 1];
    cda += h.station_cd[k] * h.station_diameter_m[k] * 0.5 * std::abs(hi - lo);
  }
  cda *= h.crossflow_scale;
  for (const PlaneT<double>& p : v.planes) {
    const double c = std::abs(std::cos(p.dihedral_rad));
    const double cn = p.lift_slope_per_rad * p.stall_rad * std::tanh(M_PI / 2 / p.stall_rad);
    cda += p.area_m2 * cn * c * c;
  }
  return cda;
}

// A mission at 200 m, the screw stopped from the start and the vehicle nearly at rest
// (0.1 m/s, the trim's lowest speed is 0.05 m/s), with `fault` at 5 s.
MissionSpec AtRest(const Fault& fault, double duration_s) {
  MissionSpec s;
  s.name = "at_rest";
  s.start_depth_m = 200;
  s.start_stw_mps = 0.1;
  TimedSetPoints tp;
  tp.set_points.depth_m = 200;
  tp.set_points.speed_control = false;
  tp.set_points.rpm = 0;
  s.schedule = {tp};
  s.output_interval_s = 5;
  s.stop.max_time_s = duration_s;
  s.faults = {fault};
  return s;
}

// Mean vertical speed over the last `window_s` of the run (m/s, down positive).
double FinalDepthRate(const MissionResult& r, double window_s) {
  const MissionSample& last = r.samples.back();
  for (const MissionSample& s : r.samples)
    if (s.t_s >= last.t_s - window_s) return (last.x(I::kDown) - s.x(I::kDown)) / (last.t_s - s.t_s);
  return 0;
}

// Steady heave: buoyancy change dm g = 1/2 rho C_D A w^2.  The hull's own velocity
// derivatives (Z'w u w, ...) scale with the surge speed, which the drag takes from 0.1 m/s
// to about 0.02 m/s here; that, the plane deflections and the pitch the asymmetric crossflow
// gives are inside the 5 % band.
double TerminalSpeed(double dm_kg) {
  const double rho = kSeaWaterDensityKgpm3;
  return std::sqrt(2 * std::abs(dm_kg) * kStandardGravityMps2 / (rho * HeaveDragArea(Theseus())));
}

TEST(Faults, DropWeightAtNeutralBuoyancyRisesAtTheTerminalVelocity) {
  Fault f;
  f.kind = FaultKind::kDropWeight;
  f.at_s = 5;
  f.mass_kg = 100;
  f.position_m = Theseus().mass.cb_m;
  const MissionResult r = RunMission(Theseus(), GainsWithoutEmergency(), AtRest(f, 250));
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.fault_events.size(), 1u);
  EXPECT_EQ(r.fault_events[0].what, "drop_weight_release");
  EXPECT_NEAR(r.fault_events[0].t_s, 5.0, 1e-9);
  const double w = FinalDepthRate(r, 60);
  const double expected = -TerminalSpeed(100);
  std::printf("drop weight: rise %.4f m/s, terminal velocity %.4f m/s\n", -w, -expected);
  EXPECT_NEAR(w, expected, 0.05 * std::abs(expected)) << "rise " << w << " m/s";
}

TEST(Faults, FloodAtTheCentreOfBuoyancySinksAtTheTerminalVelocity) {
  Fault f;
  f.kind = FaultKind::kFlood;
  f.at_s = 5;
  f.rate_kgps = 10;
  f.until_kg = 100;
  f.position_m = Theseus().mass.cb_m;
  const MissionResult r = RunMission(Theseus(), GainsWithoutEmergency(), AtRest(f, 250));
  ASSERT_TRUE(r.ok) << r.message;
  const double w = FinalDepthRate(r, 60);
  const double expected = TerminalSpeed(100);
  std::printf("flood: sink %.4f m/s, terminal velocity %.4f m/s\n", w, expected);
  EXPECT_NEAR(w, expected, 0.05 * expected) << "sink " << w << " m/s";
}

// A plane jammed at its stop from t = 100 s of a 300 s mission whose controller never
// takes it there: its command is at the stop for exactly the 200 s after the jam, in one
// episode (the count is per controller tick: within one tick).
TEST(Faults, PlaneJammedAtItsStopCountsTheTimeJammed) {
  const Vehicle& v = Theseus();
  const int plane = 0;
  Fault f;
  f.kind = FaultKind::kPlaneJam;
  f.at_s = 100;
  f.planes = {plane};
  f.plane_angle_rad = {v.planes[plane].max_deflection_rad};
  MissionSpec s;
  s.name = "jam";
  s.start_depth_m = 50;
  s.start_stw_mps = 2.0;
  TimedSetPoints tp;
  tp.set_points.depth_m = 50;
  tp.set_points.sog_mps = 2.0;
  s.schedule = {tp};
  s.output_interval_s = 10;
  s.stop.max_time_s = 300;
  s.faults = {f};
  const ControllerGains g = GainsWithoutEmergency();
  const MissionResult r = RunMission(v, g, s);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.saturations.size(), v.planes.size() + 5);
  const SaturationCount& c = r.saturations[plane];
  EXPECT_NE(c.what.find(v.planes[plane].name), std::string::npos) << c.what;
  EXPECT_EQ(c.episodes, 1);
  EXPECT_NEAR(c.time_s, 200.0, 1.0 / g.rate_hz + 1e-9);
  // The plane went there at its rate limit and stayed (its actuator's response: the jam
  // command is clamped below the stop by the overshoot allowance, core/hydroplanes.h).
  const double final_angle = r.samples.back().x(I::kDelta + plane);
  EXPECT_GT(final_angle, 0.8 * v.planes[plane].max_deflection_rad);
  EXPECT_LE(final_angle, v.planes[plane].max_deflection_rad);
}

}  // namespace
}  // namespace simauv
