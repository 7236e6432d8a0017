// The battery: bus power from motor power and hotel load, the discharge laws (ideal,
// Peukert, open-circuit voltage and resistance), temperature derating, state of health and
// the state of charge from effective energy.  One model for the mission runner, the
// optimiser and the endurance study.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "core/vehicle.h"

namespace simauv {

/// Power drawn from the battery (W): P_motor / (eta_m eta_drive eta_dist) + P_hotel / eta_dist.
template <typename T>
T BatteryPower(const PowerT& power, double motor_efficiency, const T& motor_mechanical_W) {
  return motor_mechanical_W /
             (motor_efficiency * power.drive_efficiency * power.distribution_efficiency) +
         power.hotel_W / power.distribution_efficiency;
}

/// State of charge after drawing (effective) energy_J from a battery that started at
/// power.initial_soc: SOC = SOC_0 - E / C.
inline double StateOfCharge(const PowerT& power, double energy_J) {
  if (power.battery_capacity_J <= 0) return 0.0;
  return power.initial_soc - energy_J / power.battery_capacity_J;
}

/// How the battery's rated capacity is used up by the power it delivers.
enum class BatteryModel { kIdeal, kPeukert, kOcvResistance };

/// Capacity derating with water temperature: factor interpolated linearly, held at the ends.
struct TemperatureDerating {
  bool enabled = false;
  double water_temperature_C = 15;
  std::vector<double> temperature_C;    ///< strictly increasing
  std::vector<double> capacity_factor;  ///< > 0, same length
};

/// Capacity factor at the derating's water temperature (1 when not enabled).
double DeratingFactor(const TemperatureDerating& derating);

/// What a battery is: its law, capacity, health, temperature factor, charge and reserve.
struct BatteryParameters {
  BatteryModel model = BatteryModel::kIdeal;
  double peukert_exponent = 1.0;         ///< Peukert k
  double reference_power_W = 1.0;        ///< Peukert P_ref: the power the capacity is rated at
  double open_circuit_V = 0;             ///< OCV-R E_oc
  double resistance_ohm = 0;             ///< OCV-R R
  double power_ceiling_fraction = 0.95;  ///< OCV-R: of E_oc^2 / 4R
  double max_power_W = std::numeric_limits<double>::infinity();  ///< any model
  double rated_capacity_J = 0;
  double state_of_health = 1.0;  ///< ageing: fraction of the rated capacity left, (0, 1]
  double derating_factor = 1.0;  ///< temperature (DeratingFactor)
  double initial_soc = 1.0;
  double reserve_fraction = 0;  ///< of the effective capacity, kept unused
};

/// A battery as the energy bookkeeping sees it.  Energies are *effective*: rated capacity
/// used, so SOC = initial_soc - E / capacity_J for every law (optimize/README.md §1).
struct BatteryDischarge {
  BatteryModel model = BatteryModel::kIdeal;
  double exponent = 1.0;           ///< Peukert k
  double reference_power_W = 1.0;  ///< Peukert P_ref
  double open_circuit_V = 0, resistance_ohm = 0;
  double rated_capacity_J = 0;  ///< before health and derating
  double state_of_health = 1.0;
  double derating_factor = 1.0;  ///< temperature derating of capacity
  double capacity_J = 0;         ///< rated x health x derating: C_eff
  double initial_soc = 1.0;      ///< at the start
  double reserve_fraction = 0;
  double budget_J = 0;  ///< (initial_soc - reserve) C_eff, may be <= 0
  double power_ceiling_W =
      std::numeric_limits<double>::infinity();  ///< min(max_power, fraction E_oc^2 / 4R)

  /// Effective drain rate g(P) (W) at delivered power P (W): P (ideal), P_ref (P / P_ref)^k
  /// (Peukert), E_oc I with I = 2P / (E_oc + sqrt(E_oc^2 - 4RP)) (OCV-R, written so to
  /// avoid cancellation; beyond E_oc^2 / 4R the result is NaN: callers bound P).
  template <typename T>
  T Drain(const T& P) const {
    using std::pow;
    using std::sqrt;
    switch (model) {
      case BatteryModel::kIdeal:
        return P;
      case BatteryModel::kPeukert:
        if (P <= 0.0 || exponent == 1.0) return P;
        return reference_power_W * pow(P / reference_power_W, exponent);
      case BatteryModel::kOcvResistance: {
        const double e = open_circuit_V, r = resistance_ohm;
        const T current = 2.0 * P / (e + sqrt(e * e - 4.0 * r * P));
        return e * current;
      }
    }
    return P;
  }

  /// State of charge after drawing effective energy E (J).
  double Soc(double energy_J) const { return initial_soc - energy_J / capacity_J; }
};

/// The discharge of `battery`: effective capacity, budget above the reserve, power ceiling.
BatteryDischarge MakeBatteryDischarge(const BatteryParameters& battery);

}  // namespace simauv
