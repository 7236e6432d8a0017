// Propulsion motor and shaft: second-order rpm response limited by the motor's torque.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/vehicle.h"

namespace simauv {

/// Torque the motor can give at motor speed omega_m (rad/s): the torque limit up to the
/// base speed, constant power above it, falling linearly to zero over the last 5 % below
/// the maximum speed (continuous, so the integrator sees no jump).
inline double MotorTorqueAvailable(const PropulsionT<double>& p, double omega_m) {
  const double base = p.motor_base_speed_rpm * 2.0 * M_PI / 60.0;
  const double top = p.motor_speed_max_rpm * 2.0 * M_PI / 60.0;
  if (omega_m >= top) return 0.0;
  const double q = omega_m <= base ? p.motor_torque_max_Nm
                                   : std::min(p.motor_torque_max_Nm, p.motor_power_max_W / omega_m);
  const double taper_start = 0.95 * top;
  return omega_m <= taper_start ? q : q * (top - omega_m) / (top - taper_start);
}

template <typename T>
double ValueOf(const T& x) {
  if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<double>(x);
  } else {
    return ValueOf(x.a);
  }
}

/// Shaft acceleration (rev/s^2).  For small signals n'' = wn^2 (n_c - n) - 2 zeta wn n'.
/// The motor torque bounds the shaft acceleration, 2 pi J n' <= N eta_g Q_max(omega_m) - Q
/// (and the mirror image when braking); a stiff, continuous restoring term holds n' at that
/// bound, so the torque limit binds without switching the right-hand side.
template <typename T>
T ShaftAcceleration(const PropulsionT<T>& p, double rpm_command, const T& n, const T& n_dot,
    const T& propeller_torque_Nm) {
  constexpr double kLimitTime = 0.01;  // s: relaxation onto the torque-limited acceleration
  const double n_c = std::clamp(rpm_command, 0.0, p.motor_speed_max_rpm / p.gear_ratio) / 60.0;
  const double wn = p.rpm_natural_frequency_radps, zeta = p.rpm_damping_ratio;
  T acc = wn * wn * (n_c - n) - 2.0 * zeta * wn * n_dot;
  PropulsionT<double> pd;
  pd.motor_base_speed_rpm = p.motor_base_speed_rpm;
  pd.motor_speed_max_rpm = p.motor_speed_max_rpm;
  pd.motor_torque_max_Nm = p.motor_torque_max_Nm;
  pd.motor_power_max_W = p.motor_power_max_W;
  const double q_avail = MotorTorqueAvailable(pd, 2.0 * M_PI * ValueOf(n) * p.gear_ratio);
  const double two_pi_j = 2.0 * M_PI * p.shaft_inertia_kgm2;
  const T ndot_max = (p.gear_ratio * p.gear_efficiency * q_avail - propeller_torque_Nm) / two_pi_j;
  const T ndot_min = (-p.gear_ratio * q_avail / p.gear_efficiency - propeller_torque_Nm) / two_pi_j;
  // Past a bound a stiff term pulls n' back (continuous in n', so no switching).  At a
  // sustained limit the torque overshoots by kLimitTime * acc * 2 pi J / N: well under 1 %.
  if (n_dot > ndot_max) acc -= (n_dot - ndot_max) / kLimitTime;
  if (n_dot < ndot_min) acc += (ndot_min - n_dot) / kLimitTime;
  return acc;
}

/// Mechanical power the motor delivers (W) to turn the shaft at n (rev/s) accelerating at
/// n_dot against propeller torque Q; negative (braking) power is not recovered (returns 0).
template <typename T>
T MotorMechanicalPower(
    const PropulsionT<T>& p, const T& n, const T& n_dot, const T& propeller_torque_Nm) {
  const T shaft_torque = 2.0 * M_PI * p.shaft_inertia_kgm2 * n_dot + propeller_torque_Nm;
  const T shaft_power = shaft_torque * 2.0 * M_PI * n;
  if (shaft_power <= 0.0) return T(0.0);
  return shaft_power / p.gear_efficiency;
}

}  // namespace simauv
