// The vehicle description: constant parameters built once from a vehicle folder.
//
// Frames and conventions (used by every file in core/):
//  * Body frame B: origin at the body reference point named by the vehicle file (Theseus:
//    the centre of buoyancy), x forward, y starboard, z down (SNAME 1950).
//  * NED frame N: north, east, down; depth = z_N.
//  * Velocity vector order [u v w p q r]; wrench order [X Y Z K M N].
//  * Positive plane deflection produces lift along the plane's +normal (see PlaneT).
//  * Parameters that identify/ refits are of scalar type T so Jets run the same physics.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/hull_coefficients.h"
#include "core/units.h"

namespace simauv {

template <typename T>
using Vec3T = Eigen::Matrix<T, 3, 1>;
using Vec3 = Vec3T<double>;

inline constexpr int kMaxPlanes = 8;
inline constexpr int kNumVirtualCommands = 4;
/// Order of the virtual control commands mixed onto the planes.
enum VirtualCommand { kRudder = 0, kSternplane = 1, kBowplane = 2, kRollCommand = 3 };
inline constexpr int kNumControlModes = 3;

/// Bare-hull hydrodynamics of the standard submarine equations.
/// The velocity derivatives exclude the ideal-fluid (Kirchhoff) coupling, which the
/// dynamics derive from the added-mass matrix; see docs/equations.md.
template <typename T>
struct HullT {
  double length_m = 1.0;                         ///< reference length L of the prime system
  double rho_ref_kgpm3 = kSeaWaterDensityKgpm3;  ///< density the primes were made with (informational)
  std::array<T, kNumHullTerms> prime{};          ///< nondimensional derivatives, index by HullIdx
  /// Crossflow-drag integral stations (body x, local diameter, 2-D drag coefficient).
  std::vector<double> station_x_m, station_diameter_m;
  std::vector<T> station_cd;
  T crossflow_scale = T(1.0);  ///< multiplies the whole crossflow integral (refit knob)
  /// Frictional axial drag X = -1/2 rho friction_area_m2 [C_F(Re) + friction_roughness] u|u|,
  /// C_F the ITTC-57 line at Re = |u| length_m / nu (core/hull_forces.h FrictionDragWrench).
  /// The area is form factor x wetted area, the calibrated multiplier; 0 turns the model off
  /// (the hull's axial drag is then Xuu alone, a constant coefficient).
  T friction_area_m2 = T(0.0);
  double friction_roughness = 0.0;  ///< roughness allowance added to C_F
};

/// One hydroplane, actuated on its own.  Span direction s = [0, cos(dihedral), sin(dihedral)]
/// points outboard; normal n = x_B cross s.  A positive deflection gives lift along +n.
template <typename T>
struct PlaneT {
  std::string name;
  Vec3 position_m = Vec3::Zero();  ///< centre of pressure in B
  double dihedral_rad = 0;         ///< 0: starboard horizontal, pi: port horizontal
  double area_m2 = 0;              ///< planform area of this one plane
  T lift_slope_per_rad = T(0);     ///< dCL/dalpha of this plane on the hull
  double aspect_ratio = 1;         ///< effective aspect ratio for induced drag
  double cd0 = 0.01;               ///< section profile drag coefficient
  double stall_rad = 0.35;         ///< lift saturates smoothly beyond this angle of attack
  double max_deflection_rad = 0.44;
  double max_rate_radps = 0.5;
  double natural_frequency_radps = 10;
  double damping_ratio = 0.8;
  T offset_rad = T(0);     ///< zero error of the plane (identify: hydroplane offset)
  T effectiveness = T(1);  ///< lift multiplier (identify: effectiveness change)
};

/// Propeller, hull interaction, gearbox and motor.
template <typename T>
struct PropulsionT {
  T diameter_m = T(0.6);
  int blades = 4;
  double area_ratio = 0.55;
  T pitch_ratio = T(1.0);
  T wake_fraction = T(0.2);
  T thrust_deduction = T(0.12);
  /// Thrust multiplier 1 + k sin^2(beta) for inflow at crossflow angle beta at the screw.
  double crossflow_thrust_coeff = 0.0;
  /// Multipliers on the open-water thrust and torque at a given rpm and advance (fouling,
  /// a damaged blade): 1 is the clean screw of the B-series polynomials.
  T thrust_factor = T(1.0);
  T torque_factor = T(1.0);
  Vec3 position_m = Vec3::Zero();
  int rotation = 1;         ///< +1 right-handed (clockwise seen from aft)
  double gear_ratio = 5.5;  ///< motor speed / propeller speed
  double gear_efficiency = 0.96;
  double shaft_inertia_kgm2 = 1.0;  ///< at the propeller shaft, incl. entrained water
  double motor_torque_max_Nm = 30;  ///< up to motor_base_speed_rpm
  double motor_base_speed_rpm = 1500;
  double motor_power_max_W = 5000;  ///< above base speed the torque is power-limited
  double motor_speed_max_rpm = 1800;
  double motor_efficiency = 0.9;
  double rpm_natural_frequency_radps = 2.0;  ///< second-order response to commanded rpm
  double rpm_damping_ratio = 0.9;
};

/// A variable-ballast tank: water mass at a fixed point.
struct TankT {
  std::string name;
  Vec3 position_m = Vec3::Zero();
  double capacity_kg = 0;
  double fill_rate_kgps = 0;  ///< pump or flood rate, either way
  double initial_fill_kg = 0;
};

/// Rigid-body mass properties, hydrostatics and ballast.
template <typename T>
struct MassT {
  T mass_kg = T(0);  ///< everything moving with the hull except ballast and payload
  Vec3T<T> cg_m = Vec3T<T>::Zero();
  Eigen::Matrix3d inertia_cg_kgm2 = Eigen::Matrix3d::Identity();  ///< about cg, body axes
  T volume_m3 = T(0);                                             ///< displaced volume of the envelope
  /// Hull compression: displaced volume lost per metre of depth (m^3/m), from the surface;
  /// buoyancy rho g (volume_m3 - volume_loss_m3_per_m * depth) acts at cb.
  T volume_loss_m3_per_m = T(0);
  Vec3T<T> cb_m = Vec3T<T>::Zero();
  TankT fore, aft;
  double payload_kg = 0;
  Vec3 payload_position_m = Vec3::Zero();
};

/// Battery and electrical loads.
struct PowerT {
  double battery_capacity_J = 0;
  double initial_soc = 1.0;
  double hotel_W = 0;
  double drive_efficiency = 0.96;  ///< motor controller / inverter
  double distribution_efficiency = 0.98;
};

/// A vehicle: constant description, templated on the scalar of its refittable parameters.
template <typename T>
struct VehicleT {
  std::string name;
  std::string folder;
  HullT<T> hull;
  std::vector<PlaneT<T>> planes;
  /// mixing[mode](i, j): deflection of plane i per unit of virtual command j.
  std::array<Eigen::Matrix<double, kMaxPlanes, kNumVirtualCommands>, kNumControlModes> mixing{};
  std::array<std::string, kNumControlModes> mode_names;
  PropulsionT<T> propulsion;
  MassT<T> mass;
  PowerT power;

  /// The same vehicle with every refittable parameter converted to scalar type U.
  template <typename U>
  VehicleT<U> Cast() const;
};

using Vehicle = VehicleT<double>;

/// Water and gravity; the current is uniform in space and linear in time (a tide):
///   c_N(t) = current_N_mps + current_rate_N_mps2 * (t - current_reference_time_s),
/// t the mission time (s).  StateDerivative has no time argument and reads current_N_mps:
/// callers that integrate in time evaluate it with AtTime(t) (core/simulator.cc's right-hand
/// side, core/mission.cc's measurements).  The current is of scalar type T so identify/ can
/// estimate it (and its rate) with Jets.
template <typename T>
struct EnvironmentT {
  double rho_kgpm3 = kSeaWaterDensityKgpm3;
  double gravity_mps2 = kStandardGravityMps2;
  double kinematic_viscosity_m2ps = kSeaWaterKinematicViscosityM2ps;  ///< for Reynolds numbers
  Vec3T<T> current_N_mps = Vec3T<T>::Zero();                          ///< at current_reference_time_s
  Vec3T<T> current_rate_N_mps2 = Vec3T<T>::Zero();  ///< d(current)/dt, m/s per s (tide)
  double current_reference_time_s = 0;              ///< mission time of current_N_mps

  /// True when the current changes in time (a non-zero rate).
  bool HasCurrentRate() const {
    for (int i = 0; i < 3; ++i)
      if (current_rate_N_mps2(i) != 0.0) return true;
    return false;
  }
  /// The same water referred to time t: current_N_mps is the current at t (the rate kept).
  EnvironmentT AtTime(double t_s) const {
    EnvironmentT e = *this;
    e.current_N_mps = current_N_mps + current_rate_N_mps2 * T(t_s - current_reference_time_s);
    e.current_reference_time_s = t_s;
    return e;
  }

  template <typename U>
  EnvironmentT<U> Cast() const {
    EnvironmentT<U> e;
    e.rho_kgpm3 = rho_kgpm3;
    e.gravity_mps2 = gravity_mps2;
    e.kinematic_viscosity_m2ps = kinematic_viscosity_m2ps;
    e.current_N_mps = current_N_mps.template cast<U>();
    e.current_rate_N_mps2 = current_rate_N_mps2.template cast<U>();
    e.current_reference_time_s = current_reference_time_s;
    return e;
  }
};

using Environment = EnvironmentT<double>;

template <typename T>
template <typename U>
VehicleT<U> VehicleT<T>::Cast() const {
  VehicleT<U> out;
  out.name = name;
  out.folder = folder;
  out.hull.length_m = hull.length_m;
  out.hull.rho_ref_kgpm3 = hull.rho_ref_kgpm3;
  for (int i = 0; i < kNumHullTerms; ++i) out.hull.prime[i] = U(hull.prime[i]);
  out.hull.station_x_m = hull.station_x_m;
  out.hull.station_diameter_m = hull.station_diameter_m;
  for (const T& c : hull.station_cd) out.hull.station_cd.push_back(U(c));
  out.hull.crossflow_scale = U(hull.crossflow_scale);
  out.hull.friction_area_m2 = U(hull.friction_area_m2);
  out.hull.friction_roughness = hull.friction_roughness;
  for (const PlaneT<T>& p : planes) {
    PlaneT<U> q;
    q.name = p.name;
    q.position_m = p.position_m;
    q.dihedral_rad = p.dihedral_rad;
    q.area_m2 = p.area_m2;
    q.lift_slope_per_rad = U(p.lift_slope_per_rad);
    q.aspect_ratio = p.aspect_ratio;
    q.cd0 = p.cd0;
    q.stall_rad = p.stall_rad;
    q.max_deflection_rad = p.max_deflection_rad;
    q.max_rate_radps = p.max_rate_radps;
    q.natural_frequency_radps = p.natural_frequency_radps;
    q.damping_ratio = p.damping_ratio;
    q.offset_rad = U(p.offset_rad);
    q.effectiveness = U(p.effectiveness);
    out.planes.push_back(q);
  }
  out.mixing = mixing;
  out.mode_names = mode_names;
  const PropulsionT<T>& a = propulsion;
  PropulsionT<U>& b = out.propulsion;
  b.diameter_m = U(a.diameter_m);
  b.blades = a.blades;
  b.area_ratio = a.area_ratio;
  b.pitch_ratio = U(a.pitch_ratio);
  b.wake_fraction = U(a.wake_fraction);
  b.thrust_deduction = U(a.thrust_deduction);
  b.crossflow_thrust_coeff = a.crossflow_thrust_coeff;
  b.thrust_factor = U(a.thrust_factor);
  b.torque_factor = U(a.torque_factor);
  b.position_m = a.position_m;
  b.rotation = a.rotation;
  b.gear_ratio = a.gear_ratio;
  b.gear_efficiency = a.gear_efficiency;
  b.shaft_inertia_kgm2 = a.shaft_inertia_kgm2;
  b.motor_torque_max_Nm = a.motor_torque_max_Nm;
  b.motor_base_speed_rpm = a.motor_base_speed_rpm;
  b.motor_power_max_W = a.motor_power_max_W;
  b.motor_speed_max_rpm = a.motor_speed_max_rpm;
  b.motor_efficiency = a.motor_efficiency;
  b.rpm_natural_frequency_radps = a.rpm_natural_frequency_radps;
  b.rpm_damping_ratio = a.rpm_damping_ratio;
  out.mass.mass_kg = U(mass.mass_kg);
  out.mass.cg_m = mass.cg_m.template cast<U>();
  out.mass.inertia_cg_kgm2 = mass.inertia_cg_kgm2;
  out.mass.volume_m3 = U(mass.volume_m3);
  out.mass.volume_loss_m3_per_m = U(mass.volume_loss_m3_per_m);
  out.mass.cb_m = mass.cb_m.template cast<U>();
  out.mass.fore = mass.fore;
  out.mass.aft = mass.aft;
  out.mass.payload_kg = mass.payload_kg;
  out.mass.payload_position_m = mass.payload_position_m;
  out.power = power;
  return out;
}

}  // namespace simauv
