// The planes in any direction of flow: the force on one plane against the flat-plate
// formula written here (flow from astern and broadside), the mirror symmetry of a symmetric
// section turned round, continuity through flow from astern, and a buoyant vehicle drifting
// astern at the surface that slows down floating.
#include "core/hydroplanes.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/free_surface.h"
#include "core/simulator.h"
#include "core/units.h"
#include "missions/vehicle_reader.h"

namespace simauv {
namespace {

using Vec6d = Vec6T<double>;
constexpr double kRho = 1025.0;

// Depth of the body origin at which the level hull's hydrostatic heave force vanishes
// (bisection on the surface model, which tests/core/free_surface_test.cc checks against a
// quadrature of the hull profile).
double LevelFloatDepth(const Vehicle& v, const Environment& env) {
  const MassProperties<double> mp = CombinedMass<double>(v, 0.0, 0.0, 0.0);
  const Vec3 down(0, 0, 1);
  double lo = -2.0, hi = 2.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const HullSubmergence<double> sub = SubmergedHull<double>(v.hull, mid, down);
    const double Z = HydrostaticWrench<double>(v, mp, down, env, mid, &sub)(2);
    (Z > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// A horizontal starboard plane (normal +z) at the tail.
PlaneT<double> TestPlane(double stall_rad) {
  PlaneT<double> p;
  p.name = "test";
  p.position_m = Vec3(-3.0, 0.8, 0.0);
  p.dihedral_rad = 0.0;
  p.area_m2 = 0.4;
  p.lift_slope_per_rad = 2.5;
  p.aspect_ratio = 1.2;
  p.cd0 = 0.01;
  p.stall_rad = stall_rad;
  return p;
}

// Body velocity (no rotation) for which the water meets the plane at flow angle phi in the
// plane's (x, n) plane: the water's relative velocity U (-cos phi, sin phi) along (x_B, n),
// so phi = 0 is flow from ahead and phi = pi flow from astern.
Vec6d BodyVelocityForFlow(double speed, double phi) {
  Vec6d nu = Vec6d::Zero();
  nu(0) = speed * std::cos(phi);   // the plane moves against the water
  nu(2) = -speed * std::sin(phi);  // n = +z: the water's +n velocity is the body's -w
  return nu;
}

// The flat plate, independently: a plate at angle a to the flow feels a normal force
// q S C_N sin a on its face (towards the flow's normal side) and the skin friction
// q S C_D0 along the flow; with the water's relative velocity w (components along x and n):
// F = 1/2 rho S |w| (C_N w_n n + C_D0 w).
Vec3 FlatPlateForce(const PlaneT<double>& p, double speed, double phi) {
  const double wx = -speed * std::cos(phi), wn = speed * std::sin(phi);
  const Vec3 n = PlaneNormal(p.dihedral_rad);
  const double k = 0.5 * kRho * p.area_m2 * speed;
  return k * (kPlateNormalForceCoeff * wn * n + p.cd0 * (wx * Vec3::UnitX() + wn * n));
}

TEST(Hydroplanes, FlatPlateBeyondStallInAnyFlowDirection) {
  const PlaneT<double> p = TestPlane(0.25);  // the plate holds alone beyond 0.5 rad
  ASSERT_NEAR(PlateTakeoverAngle(p.stall_rad), 0.5, 1e-12);
  // Flow angles whose angle to the chord line is 35 deg or more: broadside, from astern at
  // an angle, from below and above, either side of the trailing edge.
  for (double phi_deg : {35.0, 60.0, 90.0, 120.0, 145.0, 215.0, 240.0, 270.0, 300.0, 325.0, -100.0}) {
    const double phi = phi_deg / kDegPerRad;
    const Vec6d nu = BodyVelocityForFlow(1.5, phi);
    const Vec6d w = PlaneWrench<double>(p, 0.0, nu, kRho);
    const Vec3 f = FlatPlateForce(p, 1.5, phi);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(w(k), f(k), 1e-9 * (1 + f.norm())) << phi_deg << " deg, axis " << k;
    const Vec3 m = p.position_m.cross(f);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(w(3 + k), m(k), 1e-9 * (1 + m.norm())) << phi_deg << " deg";
  }
}

// Flow exactly from astern, a small deflection: the plate meets the flow at the deflection
// (from its trailing edge), the attached-flow lift with its sign set by the geometry (a
// plate tilted trailing edge up in flow from astern is pushed down), the drag forwards.
TEST(Hydroplanes, FlowFromAsternAtSmallDeflection) {
  const PlaneT<double> p = TestPlane(0.35);
  const double u = 0.8, delta = 0.1;
  const Vec6d nu = BodyVelocityForFlow(u, M_PI);  // the vehicle moves astern at u
  const Vec6d w = PlaneWrench<double>(p, delta, nu, kRho);
  const double q = 0.5 * kRho * u * u * p.area_m2;
  const double cl = p.lift_slope_per_rad * p.stall_rad * std::tanh(delta / p.stall_rad);
  const double cd = p.cd0 + cl * cl / (M_PI * 0.9 * 2.0 * p.aspect_ratio);
  EXPECT_NEAR(w(0), q * cd, 1e-9 * q);   // drag along the flow: forwards
  EXPECT_NEAR(w(2), -q * cl, 1e-9 * q);  // and ahead: +q cl at the same deflection
  const Vec6d ahead = PlaneWrench<double>(p, delta, BodyVelocityForFlow(u, 0.0), kRho);
  EXPECT_NEAR(ahead(2), q * cl, 1e-9 * q);
  EXPECT_NEAR(ahead(0), -q * cd, 1e-9 * q);
}

// A symmetric section turned round: mirroring the flow front to back (x -> -x) and the
// deflection (delta -> -delta) mirrors the force (Fx -> -Fx, Fn unchanged), at every flow
// angle (attached, blended and flat-plate ranges).
TEST(Hydroplanes, MirrorSymmetryFrontToBack) {
  const PlaneT<double> p = TestPlane(0.35);
  for (double delta : {0.0, 0.15, -0.3}) {
    for (double phi_deg = -180.0; phi_deg <= 180.0; phi_deg += 7.5) {
      const double phi = phi_deg / kDegPerRad;
      const Vec6d a = PlaneWrench<double>(p, delta, BodyVelocityForFlow(1.2, phi), kRho);
      const Vec6d b = PlaneWrench<double>(p, -delta, BodyVelocityForFlow(1.2, M_PI - phi), kRho);
      EXPECT_NEAR(a(0), -b(0), 1e-9 * (1 + std::abs(a(0)))) << phi_deg << " deg, delta " << delta;
      EXPECT_NEAR(a(2), b(2), 1e-9 * (1 + std::abs(a(2)))) << phi_deg << " deg, delta " << delta;
    }
  }
}

// Continuous in the flow angle all the way round (the old model's lift jumped from +max to
// -max as the flow from astern crossed the chord line), and the Jet derivative matches a
// central difference in each region, including flow from astern.
TEST(Hydroplanes, SmoothAllTheWayRound) {
  const PlaneT<double> p = TestPlane(0.35);
  const double q = 0.5 * kRho * 1.0 * p.area_m2;
  double worst = 0;
  const int n = 36000;
  Vec6d prev = PlaneWrench<double>(p, 0.05, BodyVelocityForFlow(1.0, -M_PI), kRho);
  for (int i = 1; i <= n; ++i) {
    const double phi = -M_PI + 2 * M_PI * i / n;
    const Vec6d w = PlaneWrench<double>(p, 0.05, BodyVelocityForFlow(1.0, phi), kRho);
    worst = std::max(worst, (w.head<3>() - prev.head<3>()).norm());
    prev = w;
  }
  // Steps of 0.01 deg: a continuous force moves by a slope (a few q per rad) times the
  // step; the old model's jump was 2 q C_L,max (1.3 q here).
  EXPECT_LT(worst, 10.0 * q * (2 * M_PI / n));

  using J = ceres::Jet<double, 2>;
  PlaneT<J> pj;
  pj.position_m = p.position_m;
  pj.dihedral_rad = p.dihedral_rad;
  pj.area_m2 = p.area_m2;
  pj.lift_slope_per_rad = J(p.lift_slope_per_rad);
  pj.aspect_ratio = p.aspect_ratio;
  pj.cd0 = p.cd0;
  pj.stall_rad = p.stall_rad;
  for (double phi_deg : {3.0, 25.0, 50.0, 80.0, 175.0, 181.0, 200.0, 250.0}) {
    const double phi = phi_deg / kDegPerRad;
    const Vec6d nu = BodyVelocityForFlow(1.0, phi);
    Vec6T<J> nuj;
    for (int k = 0; k < 6; ++k) nuj(k) = J(nu(k));
    nuj(0).v(0) = 1.0;  // d/du
    nuj(2).v(1) = 1.0;  // d/dw
    const Vec6T<J> wj = PlaneWrench<J>(pj, J(0.05), nuj, kRho);
    const double h = 1e-6;
    for (int d = 0; d < 2; ++d) {
      Vec6d up = nu, dn = nu;
      up(d == 0 ? 0 : 2) += h;
      dn(d == 0 ? 0 : 2) -= h;
      const Vec6d fd =
          (PlaneWrench<double>(p, 0.05, up, kRho) - PlaneWrench<double>(p, 0.05, dn, kRho)) / (2 * h);
      for (int k = 0; k < 6; ++k)
        EXPECT_NEAR(wj(k).v(d), fd(k), 1e-5 * (1 + std::abs(fd(k)))) << phi_deg << " deg, row " << k;
    }
  }
  // At rest: no force and finite (zero) derivatives.
  Vec6T<J> rest;
  for (int k = 0; k < 6; ++k) rest(k) = J(0.0);
  rest(0).v(0) = 1.0;
  const Vec6T<J> w0 = PlaneWrench<J>(pj, J(0.05), rest, kRho);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(w0(k).a, 0.0);
    EXPECT_TRUE(std::isfinite(w0(k).v(0)));
  }
}

// A buoyant Theseus (tanks empty), screw stopped, drifting astern at the surface at
// 0.5 m/s.  The old plane model pushed it further astern (drag along -x whatever the flow)
// until CVODE gave up.  Now every sample slows it, as a quadratic drag does: 1/u grows
// at a nearly constant rate (u(t) = u0 / (1 + k u0 t)), and it floats level at the depth
// where its buoyancy holds its weight (LevelFloatDepth above).
TEST(Hydroplanes, VehicleDriftingAsternSlowsAndFloats) {
  const Vehicle v = ReadVehicle(std::string(SIMAUV_DATA_DIR) + "/vehicles/theseus");
  Environment env;
  const double float_depth = LevelFloatDepth(v, env);
  StateVector<double> x0 = InitialState(v, float_depth, -0.5, 0.0);
  x0(StateIndex::kFore) = 0.0;
  x0(StateIndex::kAft) = 0.0;
  PilotSchedule schedule;
  schedule.t_s = {0.0};
  ActuatorCommand c;
  c.rpm = 0.0;
  c.fore_fill_kg = 0.0;
  c.aft_fill_kg = 0.0;
  schedule.command = {c};
  const SimulationResult r = SimulatePilot(v, env, x0, schedule, 600.0, 10.0);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.samples.size(), 61u);
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    const StateVector<double>& x = r.samples[i].x;
    EXPECT_LT(x(StateIndex::kU), 0.0) << "t " << r.samples[i].t_s;  // still astern, never reversed
    EXPECT_LT(std::abs(x(StateIndex::kU)), std::abs(r.samples[i - 1].x(StateIndex::kU)))
        << "t " << r.samples[i].t_s;
    EXPECT_NEAR(x(StateIndex::kDown), float_depth, 0.01) << "t " << r.samples[i].t_s;
    const double pitch = EulerFromQuaternion<double>(
        x(StateIndex::kQw), x(StateIndex::kQx), x(StateIndex::kQy), x(StateIndex::kQz))(1);
    EXPECT_LT(std::abs(pitch), 1.0 / kDegPerRad) << "t " << r.samples[i].t_s;
  }
  // Quadratic drag: d(1/|u|)/dt over the last 300 s within 0.8-1.5 of the first 300 s (the
  // friction coefficient grows slowly as the Reynolds number falls).
  auto inv = [&](int i) { return 1.0 / std::abs(r.samples[i].x(StateIndex::kU)); };
  const double first = inv(30) - inv(0), second = inv(60) - inv(30);
  EXPECT_GT(first, 0.0);
  EXPECT_GT(second / first, 0.8);
  EXPECT_LT(second / first, 1.5);
  EXPECT_LT(std::abs(r.samples.back().x(StateIndex::kU)), 0.25);  // less than half the start
}

}  // namespace
}  // namespace simauv
