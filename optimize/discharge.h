// Battery discharge models: the rate rated capacity is used at a delivered power, the budget.
#pragma once

#include <cmath>
#include <string>

#include "core/vehicle.h"
#include "optimize/speed_problem.h"

namespace simauv::optimize {

/// A battery as the optimiser sees it.  Energies are *effective*: rated capacity used, so
/// SOC = initial_soc - E / capacity_J for every model (optimize/README.md §1).
struct DischargeModel {
  BatteryModel model = BatteryModel::kIdeal;
  double exponent = 1.0;           ///< Peukert k
  double reference_power_W = 1.0;  ///< Peukert P_ref
  double open_circuit_V = 0, resistance_ohm = 0;
  double rated_capacity_J = 0;   ///< before derating
  double derating_factor = 1.0;  ///< temperature derating of capacity
  double capacity_J = 0;         ///< rated x derating: C_eff
  double initial_soc = 1.0;      ///< at the start of this plan
  double reserve_fraction = 0;
  double budget_J = 0;            ///< (initial_soc - reserve) C_eff, may be <= 0
  double power_ceiling_W = kInf;  ///< min(max_power, fraction E_oc^2 / 4R)

  /// Effective drain rate g(P) (W) at delivered power P (W), optimize/README.md §1.
  /// The OCV-R current is written as 2P / (E_oc + sqrt(E_oc^2 - 4RP)) to avoid cancellation;
  /// beyond E_oc^2 / 4R the sqrt argument is negative and the result NaN (callers bound P).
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

/// Capacity factor at the derating's water temperature (1 when not enabled).
double DeratingFactor(const TemperatureDerating& derating);

/// The discharge model of `spec`, taking capacity and initial SOC from the vehicle where
/// the spec leaves them unset; `start_soc` (< 0: the initial SOC) is the SOC at the plan's
/// start.  Assumes spec is valid (SpeedProblem::IsValid).
DischargeModel MakeDischargeModel(
    const BatterySpec& spec, const PowerT& vehicle_power, double start_soc);

}  // namespace simauv::optimize
