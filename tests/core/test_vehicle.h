// A small torpedo built in code, for physics tests that must not depend on data files.
#pragma once

#include <cmath>

#include "core/hull_coefficients.h"
#include "core/vehicle.h"

namespace simauv::testing {

/// Lamb's k1, k2, k' for a prolate spheroid of length L and diameter D.
inline void LambFactors(double L, double D, double* k1, double* k2, double* kp) {
  const double a = L / 2, b = D / 2, e = std::sqrt(1 - b * b / (a * a));
  const double lg = std::log((1 + e) / (1 - e));
  const double a0 = 2 * (1 - e * e) / (e * e * e) * (0.5 * lg - e);
  const double b0 = 1 / (e * e) - (1 - e * e) / (2 * e * e * e) * lg;
  *k1 = a0 / (2 - a0);
  *k2 = b0 / (2 - b0);
  *kp = std::pow(e, 4) * (b0 - a0) / ((2 - e * e) * (2 * e * e - (2 - e * e) * (b0 - a0)));
}

/// A 5 m x 0.5 m spheroid-like torpedo, neutrally buoyant, cg `bg_m` below cb, four
/// cruciform tail fins, a B4-55 screw.  Origin at the centre of buoyancy.
inline Vehicle MakeTestTorpedo(double bg_m = 0.02, bool with_damping = true) {
  Vehicle v;
  v.name = "test torpedo";
  const double L = 5.0, D = 0.5, rho = 1025.0;
  v.hull.length_m = L;
  v.hull.rho_ref_kgpm3 = rho;
  const double vol = M_PI / 6 * L * D * D;
  const double m = rho * vol;
  double k1, k2, kp;
  LambFactors(L, D, &k1, &k2, &kp);
  const double Iy_sph = m * (L * L / 4 + D * D / 4) / 5;
  const auto set = [&](const char* name, double dim, int lpow) {
    v.hull.prime[*HullTermIndex(name)] = dim / (0.5 * rho * std::pow(L, lpow));
  };
  set("Xudot", -k1 * m, 3);
  set("Yvdot", -k2 * m, 3);
  set("Zwdot", -k2 * m, 3);
  set("Mqdot", -kp * Iy_sph, 5);
  set("Nrdot", -kp * Iy_sph, 5);
  set("Kpdot", -0.02 * m * D * D / 8, 5);
  if (with_damping) {
    set("Xuu", -0.5 * rho * 0.15 * M_PI * D * D / 4, 2);
    set("Zw", -0.5 * rho * D * D * 0.6, 2);
    set("Yv", -0.5 * rho * D * D * 0.6, 2);
    set("Mw", 0.5 * rho * D * D * 0.6 * 0.8, 3);
    set("Nv", -0.5 * rho * D * D * 0.6 * 0.8, 3);
    set("Kp", -0.5 * rho * std::pow(L, 4) * 1e-5, 4);
    set("Mq", -0.5 * rho * std::pow(L, 4) * 4e-3, 4);
    set("Nr", -0.5 * rho * std::pow(L, 4) * 4e-3, 4);
    for (int k = 0; k <= 20; ++k) {
      const double x = L / 2 - k * L / 20;
      const double xi = 2 * x / L;
      v.hull.station_x_m.push_back(x);
      v.hull.station_diameter_m.push_back(D * std::sqrt(std::max(0.0, 1 - xi * xi)));
      v.hull.station_cd.push_back(1.1);
    }
    const double dih[4] = {0.0, M_PI / 2, M_PI, 3 * M_PI / 2};
    const char* names[4] = {"stern_starboard", "rudder_lower", "stern_port", "rudder_upper"};
    for (int i = 0; i < 4; ++i) {
      PlaneT<double> p;
      p.name = names[i];
      p.position_m = Vec3(-2.2, 0.35 * std::cos(dih[i]), 0.35 * std::sin(dih[i]));
      p.dihedral_rad = dih[i];
      p.area_m2 = 0.04;
      p.lift_slope_per_rad = 3.0;
      p.aspect_ratio = 2.0;
      p.max_deflection_rad = 25 * M_PI / 180;
      p.max_rate_radps = 10 * M_PI / 180;
      p.natural_frequency_radps = 8;
      p.damping_ratio = 0.8;
      v.planes.push_back(p);
    }
    // Plane normals: starboard [0,0,1], lower [0,-1,0], port [0,0,-1], upper [0,1,0].
    // Sternplane +: Z < 0 at tail -> starboard -1, port +1.  Rudder +: Y > 0 at tail ->
    // lower -1, upper +1.  Roll +: K > 0 from all four.
    for (int mode = 0; mode < kNumControlModes; ++mode) {
      auto& mx = v.mixing[mode];
      mx.setZero();
      mx.row(0) << 0, -1, 0, 0.25;
      mx.row(1) << -1, 0, 0, 0.25;
      mx.row(2) << 0, 1, 0, 0.25;
      mx.row(3) << 1, 0, 0, 0.25;
      v.mode_names[mode] = "cruciform";
    }
  }
  v.propulsion.diameter_m = 0.3;
  v.propulsion.blades = 4;
  v.propulsion.area_ratio = 0.55;
  v.propulsion.pitch_ratio = 1.0;
  v.propulsion.position_m = Vec3(-2.5, 0, 0);
  v.propulsion.gear_ratio = 3.0;
  v.propulsion.shaft_inertia_kgm2 = 0.05;
  v.mass.mass_kg = m;
  v.mass.volume_m3 = vol;
  v.mass.cb_m = Vec3::Zero();
  v.mass.cg_m = Vec3(0, 0, bg_m);
  v.mass.inertia_cg_kgm2 = Eigen::Vector3d(m * D * D / 8 * 0.7, Iy_sph, Iy_sph).asDiagonal();
  v.mass.fore.name = "fore";
  v.mass.fore.position_m = Vec3(1.5, 0, 0);
  v.mass.fore.capacity_kg = 10;
  v.mass.fore.fill_rate_kgps = 0.1;
  v.mass.aft.name = "aft";
  v.mass.aft.position_m = Vec3(-1.5, 0, 0);
  v.mass.aft.capacity_kg = 10;
  v.mass.aft.fill_rate_kgps = 0.1;
  v.power.battery_capacity_J = 10e3 * 3600;
  v.power.hotel_W = 100;
  return v;
}

}  // namespace simauv::testing
