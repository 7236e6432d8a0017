// Steady powering in straight level flight, templated: the thrust balance and power draw at
// a through-water speed and propeller speed, from the same physics as the 6-DOF model.
// The zero-incidence approximation: the control computer's still-water feed-forward table
// (core/controller.h SpeedFeedForward) is built from it.  The steady performance the
// optimiser, the endurance study and `simauv trim` share is trim's (core/steady_performance.h).
#pragma once

#include "core/dynamics.h"

namespace simauv {

/// The axial balance of a vehicle in steady, straight flight at zero incidence, with the
/// planes at zero deflection: speed V through the water (m/s), propeller n (rev/s).
template <typename T>
struct AxialBalance {
  T surplus_N;     ///< (1 - t) T - resistance: zero in steady flight
  T resistance_N;  ///< -X of hull and planes at speed V
  T thrust_N;
  T torque_Nm;
  T electrical_power_W;  ///< battery power, hotel load included
};

/// Evaluates StateDerivative's own force and power models at u = V, everything else zero
/// (no trim angles; 1.9 % below trim's propulsion power at 0.8 m/s on Theseus, 0.05 % at 2).
/// `hotel_W` < 0 means the vehicle's power.hotel_W.
template <typename T>
AxialBalance<T> SteadyAxialBalance(const VehicleT<T>& v, const EnvironmentT<T>& env, const T& stw_mps,
    const T& n_rps, double hotel_W = -1) {
  const double rho = env.rho_kgpm3;
  Vec6T<T> nu = Vec6T<T>::Zero();
  nu(0) = stw_mps;
  const Vec6T<T> hull = HullDerivativeWrench<T>(v.hull, rho, nu) +
                        CrossflowDragWrench<T>(v.hull, rho, nu) +
                        FrictionDragWrench<T>(v.hull, rho, env.kinematic_viscosity_m2ps, nu);
  T planes_x(0.0);
  for (const auto& p : v.planes) planes_x += PlaneWrench<T>(p, T(0.0), nu, rho)(0);
  PropellerLoad<T> load;
  const Vec6T<T> prop = PropellerWrench<T>(v.propulsion, n_rps, nu, rho, &load);
  AxialBalance<T> b;
  b.resistance_N = -(hull(0) + planes_x);
  b.thrust_N = load.thrust_N;
  b.torque_Nm = load.torque_Nm;
  b.surplus_N = prop(0) - b.resistance_N;
  const T motor_W = MotorMechanicalPower<T>(v.propulsion, n_rps, T(0.0), load.torque_Nm);
  PowerT power = v.power;
  if (hotel_W >= 0) power.hotel_W = hotel_W;
  b.electrical_power_W = BatteryPower<T>(power, v.propulsion.motor_efficiency, motor_W);
  return b;
}

/// Propeller speed (rev/s) that balances resistance at speed V, by Newton's method on the
/// double model; and the electrical power there.  Returns false if it does not converge.
inline bool SteadyPropellerSpeed(const Vehicle& v, const Environment& env, double stw_mps, double* n_rps,
    double* electrical_W, double hotel_W = -1) {
  const double D = v.propulsion.diameter_m;
  double n = stw_mps * (1 - v.propulsion.wake_fraction) / (0.6 * D);
  for (int it = 0; it < 60; ++it) {
    const double h = 1e-6 * std::max(1.0, n);
    const double f = SteadyAxialBalance<double>(v, env, stw_mps, n, hotel_W).surplus_N;
    const double fp = SteadyAxialBalance<double>(v, env, stw_mps, n + h, hotel_W).surplus_N;
    const double step = f * h / (fp - f);
    n -= step;
    if (n <= 0) n = 1e-3;
    if (std::abs(step) < 1e-12 * std::max(1.0, n)) {
      *n_rps = n;
      *electrical_W = SteadyAxialBalance<double>(v, env, stw_mps, n, hotel_W).electrical_power_W;
      return true;
    }
  }
  return false;
}

}  // namespace simauv
