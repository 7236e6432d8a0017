// Steady flight at one speed on the core's model: propeller speed, power, motor torque, dP/dV.
#pragma once

#include <memory>

#include "core/vehicle.h"

namespace simauv::optimize {

/// The steady state at speed V through the water, from core/powering.h.
struct SteadyPoint {
  bool ok = false;  ///< the balance converged
  double speed_mps = 0;
  double n_rps = 0;
  double propulsion_power_W = 0;  ///< battery power for propulsion alone (no hotel)
  double dpower_dspeed = 0;       ///< d(propulsion_power)/dV along the balance, W/(m/s)
  double motor_torque_Nm = 0;
  double motor_speed_radps = 0;
  double torque_available_Nm = 0;  ///< core/motor.h MotorTorqueAvailable at that speed
  bool within_motor_limits = false;

  double rpm() const { return 60.0 * n_rps; }
  /// Battery power with hotel load (W): propulsion + hotel / distribution efficiency.
  double ElectricalPower(const Vehicle& v, double hotel_W) const {
    return propulsion_power_W + hotel_W / v.power.distribution_efficiency;
  }
};

/// Evaluates steady points of one vehicle; caches the vehicle cast to the AD type.
/// Not thread-safe to construct concurrently with use; const methods are reentrant.
class SteadyModel {
 public:
  SteadyModel(const Vehicle& vehicle, const Environment& env);
  ~SteadyModel();
  SteadyModel(const SteadyModel&) = delete;
  SteadyModel& operator=(const SteadyModel&) = delete;

  /// Solves the balance by core SteadyPropellerSpeed and differentiates it by the implicit
  /// function theorem on Jet derivatives of SteadyAxialBalance: dn/dV = -S_V / S_n.
  SteadyPoint At(double speed_mps) const;
  /// The largest V in [v_lo, v_hi] at which the motor gives the torque (core/motor.h) and
  /// the battery power with `hotel_W` stays within `power_ceiling_W`, by bisection; returns
  /// a value below v_lo if even v_lo is beyond the limits.
  double TopSpeed(double v_lo, double v_hi, double hotel_W, double power_ceiling_W) const;

  const Vehicle& vehicle() const { return vehicle_; }
  const Environment& environment() const { return env_; }

 private:
  struct Impl;
  const Vehicle& vehicle_;
  Environment env_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace simauv::optimize
