// The sea surface: submerged hull, screw and planes against quadratures written here, the
// floating equilibrium against the hull profile's buoyancy, and an open-loop run that
// surfaces and floats.
#include "core/free_surface.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "core/dynamics.h"
#include "core/pilot_run.h"
#include "core/units.h"
#include "missions/vehicle_reader.h"
#include "tests/core/test_vehicle.h"

namespace simauv {
namespace {

using I = StateIndex;

// Composite Simpson rule of f over [a, b] with n (even) intervals.
double Simpson(const std::function<double(double)>& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}

// Submerged area and first moment of a disc by integrating chords 2 sqrt(a^2 - t^2) across
// it (t: distance along the deeper direction, the surface at t = -d): no segment formula.
void ChordQuadrature(double d, double a, double* area, double* moment, int n = 2000) {
  const double lo = std::clamp(-d, -a, a);
  // Substitute t = a sin(phi) so the integrand is smooth at t = +-a.
  const double plo = std::asin(lo / a);
  auto chord = [a](double phi) { return 2.0 * a * std::cos(phi) * a * std::cos(phi); };
  auto first = [a](double phi) {
    return a * std::sin(phi) * 2.0 * a * std::cos(phi) * a * std::cos(phi);
  };
  *area = Simpson(chord, plo, M_PI / 2, n);
  *moment = Simpson(first, plo, M_PI / 2, n);
}

TEST(FreeSurface, DiscSegmentMatchesChordQuadrature) {
  const double a = 0.65;
  for (double s : {1.0, 0.7, 0.2}) {
    for (double depth : {-0.7, -0.4, -0.1, 0.0, 0.05, 0.3, 0.44, 0.64}) {
      const DiscSubmergence<double> d = SubmergedDisc<double>(depth, a, s);
      double area, moment;
      ChordQuadrature(depth / s, a, &area, &moment);
      EXPECT_NEAR(d.area_m2, area, 1e-9) << "depth " << depth << " s " << s;
      EXPECT_NEAR(d.moment_m3, moment, 1e-9) << "depth " << depth << " s " << s;
    }
  }
  EXPECT_TRUE(SubmergedDisc<double>(0.66, a, 1.0).whole);
  EXPECT_DOUBLE_EQ(SubmergedDisc<double>(-0.66, a, 1.0).area_m2, 0.0);
}

// A cylinder of radius a, length L, hull stations every 0.1 m.
Vehicle CylinderVehicle(double a, double L, double mass_kg) {
  Vehicle v = testing::MakeTestTorpedo();
  v.hull.station_x_m.clear();
  v.hull.station_diameter_m.clear();
  v.hull.station_cd.clear();
  const int n = static_cast<int>(std::lround(L / 0.1));
  for (int k = 0; k <= n; ++k) {
    v.hull.station_x_m.push_back(-L / 2 + k * L / n);
    v.hull.station_diameter_m.push_back(2 * a);
    v.hull.station_cd.push_back(1.1);
  }
  v.mass.volume_m3 = M_PI * a * a * L;
  v.mass.mass_kg = mass_kg;
  v.mass.cg_m = Vec3(0, 0, 0.05);
  v.mass.cb_m = Vec3::Zero();
  v.mass.volume_loss_m3_per_m = 0.0;
  return v;
}

// Depth of the body origin at which the level hull's hydrostatic heave force vanishes.
double LevelFloatDepth(const Vehicle& v, const Environment& env, double fore_kg, double aft_kg) {
  const MassProperties<double> mp = CombinedMass<double>(v, fore_kg, aft_kg, 0.0);
  const Vec3 down(0, 0, 1);
  double lo = -2.0, hi = 2.0;  // Z > 0 (sinks) at lo ... Z < 0 at hi
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const HullSubmergence<double> sub = SubmergedHull<double>(v.hull, mid, down);
    const double Z = HydrostaticWrench<double>(v, mp, down, env, mid, &sub)(2);
    (Z > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(FreeSurface, CylinderFloatsAtTheAnalyticFreeboard) {
  const double a = 0.5, L = 6.0, rho = 1025.0;
  const double fraction = 0.62;  // of the volume under water
  const Vehicle v = CylinderVehicle(a, L, fraction * rho * M_PI * a * a * L);
  Environment env;
  env.rho_kgpm3 = rho;
  const double depth = LevelFloatDepth(v, env, 0.0, 0.0);
  // Independent: the depth d of the axis at which the chord quadrature gives fraction pi a^2.
  double lo = -a, hi = a;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    double area, moment;
    ChordQuadrature(mid, a, &area, &moment);
    (area < fraction * M_PI * a * a ? lo : hi) = mid;
  }
  const double expected_freeboard = a - 0.5 * (lo + hi);
  EXPECT_NEAR(a - depth, expected_freeboard, 1e-6);
  EXPECT_GT(a - depth, 0.0);
}

// Theseus with empty tanks (250 kg light) floats level at the freeboard of its profile:
// the profile is integrated here piecewise linearly between stations, 20 slices each,
// with the chord quadrature per slice, and scaled to the declared displacement.
TEST(FreeSurface, TheseusFreeboardMatchesItsProfile) {
  const Vehicle v = ReadVehicle(std::string(SIMAUV_DATA_DIR) + "/vehicles/theseus");
  Environment env;
  const double depth = LevelFloatDepth(v, env, 0.0, 0.0);
  const std::vector<double>& xs = v.hull.station_x_m;
  const std::vector<double>& ds = v.hull.station_diameter_m;
  auto profile_volume = [&](double axis_depth) {
    double vol = 0;
    for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
      const int m = 20;
      const double dx = (xs[k + 1] - xs[k]) / m;
      for (int j = 0; j < m; ++j) {
        const double t = (j + 0.5) / m;
        const double a = 0.5 * ((1 - t) * ds[k] + t * ds[k + 1]);
        if (a <= 0) continue;
        double area, moment;
        ChordQuadrature(axis_depth, a, &area, &moment, 200);
        vol += area * std::abs(dx);
      }
    }
    return vol;
  };
  const double whole = profile_volume(10.0);
  const double mass = v.mass.mass_kg;  // tanks empty, no payload
  const double wanted = mass / (env.rho_kgpm3 * v.mass.volume_m3);
  double lo = -1.0, hi = 1.0;
  for (int i = 0; i < 36; ++i) {
    const double mid = 0.5 * (lo + hi);
    (profile_volume(mid) / whole < wanted ? lo : hi) = mid;
  }
  const double expected = 0.5 * (lo + hi);
  // The dynamics integrate the stations by the trapezoid rule: a few millimetres.
  EXPECT_NEAR(depth, expected, 0.005);
  EXPECT_GT(0.65 - depth, 0.02);  // floats with freeboard: 250 kg is 2 % of its displacement
}

// Deep, the surface changes nothing: the same wrench, to the bit.
TEST(FreeSurface, DeepHydrostaticsUnchanged) {
  const Vehicle v = ReadVehicle(std::string(SIMAUV_DATA_DIR) + "/vehicles/theseus");
  Environment env;
  const MassProperties<double> mp = CombinedMass<double>(v, 100.0, 140.0, 0.0);
  const Vec3 down = Vec3(0.2, 0.1, 0.97).normalized();
  for (double depth : {6.5, 20.0, 300.0}) {
    const HullSubmergence<double> sub = SubmergedHull<double>(v.hull, depth, down);
    EXPECT_TRUE(sub.whole);
    EXPECT_EQ(HydrostaticWrench<double>(v, mp, down, env, depth, &sub),
        HydrostaticWrench<double>(v, mp, down, env, depth));
    EXPECT_EQ(PropellerImmersion<double>(v.propulsion, depth, down), 1.0);
  }
  // Just breaking the surface: less buoyancy, centre lower.
  const HullSubmergence<double> sub = SubmergedHull<double>(v.hull, 0.3, Vec3(0, 0, 1));
  EXPECT_FALSE(sub.whole);
  EXPECT_LT(sub.volume_fraction, 1.0);
  EXPECT_GT(sub.centroid_shift_m(2), 0.0);
  // Out of the water altogether.
  EXPECT_EQ(SubmergedHull<double>(v.hull, -1.0, Vec3(0, 0, 1)).volume_fraction, 0.0);
}

// DeepBelow is a true bound: at that depth, in any attitude, every station disc, the screw
// and every plane pass the free surface's own tests (whole, factor 1); and the right-hand
// side that skips those tests there is bit for bit the one that makes them.
TEST(FreeSurface, DeepBelowIsABoundAndItsShortcutChangesNothing) {
  for (const char* name : {"theseus", "remus100"}) {
    const Vehicle v = ReadVehicle(std::string(SIMAUV_DATA_DIR) + "/vehicles/" + name);
    Environment env;
    const double deep = DeepBelow(v);
    ASSERT_TRUE(std::isfinite(deep)) << name;
    EXPECT_LT(deep, 0.5 * v.hull.length_m + 1.5) << name;  // a bounding sphere, not a guess
    for (double pitch = -90; pitch <= 90; pitch += 7.5) {
      for (double roll = -180; roll < 180; roll += 22.5) {
        const Eigen::Vector4d q = QuaternionFromEuler(roll * kRadPerDeg, pitch * kRadPerDeg, 0.3);
        const Eigen::Matrix3d R = RotationFromQuaternion<double>(q(0), q(1), q(2), q(3));
        const Vec3 down = R.transpose().col(2);
        EXPECT_TRUE(SubmergedHull<double>(v.hull, deep, down).whole)
            << name << " " << pitch << " " << roll;
        EXPECT_EQ(PropellerImmersion<double>(v.propulsion, deep, down), 1.0) << name;
        for (const PlaneT<double>& pl : v.planes)
          EXPECT_EQ(PlaneImmersion<double>(pl, deep, down), 1.0) << name;
      }
    }
    // The shortcut: the same state just below the bound with the tests forced (an infinite
    // bound) and skipped.
    StateVector<double> x = InitialState(v, deep + 1e-9, 1.5, 600, 0.4);
    x.segment<6>(I::kU) << 1.5, 0.1, -0.2, 0.03, -0.02, 0.05;
    x.segment<4>(I::kQw) = QuaternionFromEuler(0.2, -0.5, 0.4);
    for (int i = 0; i < static_cast<int>(v.planes.size()); ++i) x(I::kDelta + i) = 0.05 * (i + 1);
    ActuatorCommand cmd;
    cmd.rpm = 600;
    MassModel<double> skip =
        MassModelAt<double>(v, env.rho_kgpm3, x(I::kFore), x(I::kAft), v.mass.payload_kg);
    MassModel<double> test = skip;
    test.deep_below_m = std::numeric_limits<double>::infinity();
    ASSERT_LE(skip.deep_below_m, x(I::kDown));
    EXPECT_EQ(
        StateDerivative<double>(v, env, x, cmd, skip), StateDerivative<double>(v, env, x, cmd, test))
        << name;
  }
}

// The surface terms carry derivatives: Jets against central differences at a state where
// the hull, the screw and the planes all cross the surface.
TEST(FreeSurface, JetDerivativesMatchFiniteDifferencesAtTheSurface) {
  using J = ceres::Jet<double, 3>;
  const Vehicle v = testing::MakeTestTorpedo();
  Environment env;
  StateVector<double> x = InitialState(v, -0.2, 0.0, 0.0);
  const double pitch = 0.12;
  x(I::kQw) = std::cos(pitch / 2);
  x(I::kQy) = std::sin(pitch / 2);
  x(I::kU) = 1.5;
  x(I::kPropN) = 8.0;
  ActuatorCommand cmd;
  const VehicleT<J> vj = v.Cast<J>();
  StateVector<J> xj = x.cast<J>();
  const int idx[3] = {I::kDown, I::kQy, I::kQx};
  for (int k = 0; k < 3; ++k) xj(idx[k]).v(k) = 1.0;
  const StateVector<J> fj = StateDerivative<J>(vj, env.Cast<J>(), xj, cmd);
  for (int k = 0; k < 3; ++k) {
    const double h = 1e-6;
    StateVector<double> xp = x, xm = x;
    xp(idx[k]) += h;
    xm(idx[k]) -= h;
    const StateVector<double> fd =
        (StateDerivative<double>(v, env, xp, cmd) - StateDerivative<double>(v, env, xm, cmd)) / (2 * h);
    for (int r = I::kU; r < I::kU + 6; ++r)
      EXPECT_NEAR(fj(r).v(k), fd(r), 1e-4 * (1 + std::abs(fd(r)))) << "row " << r << " wrt " << idx[k];
  }
}

// The open-loop run: rudder 5 deg at 60 s, sternplane -3 deg at 120 s from a trim
// at 2 m/s and 50 m.  Without a surface it climbed to -262 m; now it surfaces and floats.
TEST(FreeSurface, OpenLoopClimbSurfacesAndFloats) {
  const Vehicle v = ReadVehicle(std::string(SIMAUV_DATA_DIR) + "/vehicles/theseus");
  PilotRun run;
  run.start_stw_mps = 2.0;
  run.depth_m = 50;
  run.duration_s = 900;
  run.output_interval_s = 1.0;
  PilotRun hold = run;  // the trim's command, to keep its rpm and planes
  hold.duration_s = 1.0;
  const PilotResult trimmed = FlyPilot(v, hold);
  ASSERT_EQ(trimmed.status, PilotStatus::kDone);
  const ActuatorCommand c = trimmed.trim.command;
  run.schedule.t_s = {0.0, 60.0, 120.0};
  ActuatorCommand c1 = c, c2 = c;
  for (std::size_t i = 0; i < v.planes.size(); ++i) {
    const Eigen::Vector4d rudder(5 / kDegPerRad, 0, 0, 0), both(5 / kDegPerRad, -3 / kDegPerRad, 0, 0);
    c1.plane_rad[i] = c.plane_rad[i] + v.mixing[0].row(i).dot(rudder);
    c2.plane_rad[i] = c.plane_rad[i] + v.mixing[0].row(i).dot(both);
  }
  run.schedule.command = {c, c1, c2};
  const PilotResult r = FlyPilot(v, run);
  ASSERT_EQ(r.status, PilotStatus::kDone) << r.message;
  const RunExtremes& e = r.summary.extremes;
  ASSERT_FALSE(e.surfacings.empty());
  EXPECT_GT(e.surfacings.front().start_s, 120.0);
  // Never far out of the water: the origin stays within a hull diameter of the surface.
  EXPECT_GT(e.min_depth_m, -1.3);
  // It ends floating, part of the hull out of the water: the neutral vehicle at rest would
  // float awash (origin at the 0.65 m radius); under way it rides within a radius of that.
  const double final_depth = r.summary.final_state.depth_m;
  EXPECT_GT(final_depth, 0.0);
  EXPECT_LT(final_depth, 1.3);
  EXPECT_LT(r.simulation.samples.back().out.hull_immersion, 1.0);
}

}  // namespace
}  // namespace simauv
