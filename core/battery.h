// Battery and electrical loads: bus power from motor power and hotel load, state of charge.
#pragma once

#include "core/vehicle.h"

namespace simauv {

/// Power drawn from the battery (W): P_motor / (eta_m eta_drive eta_dist) + P_hotel / eta_dist.
template <typename T>
T BatteryPower(const PowerT& power, double motor_efficiency, const T& motor_mechanical_W) {
  return motor_mechanical_W /
             (motor_efficiency * power.drive_efficiency * power.distribution_efficiency) +
         power.hotel_W / power.distribution_efficiency;
}

/// State of charge after drawing energy_J from a battery that started at power.initial_soc.
inline double StateOfCharge(const PowerT& power, double energy_J) {
  if (power.battery_capacity_J <= 0) return 0.0;
  return power.initial_soc - energy_J / power.battery_capacity_J;
}

}  // namespace simauv
