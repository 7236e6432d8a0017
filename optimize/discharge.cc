// The optimiser's battery: BatterySpec to core/battery.h parameters.
#include "optimize/discharge.h"

namespace simauv::optimize {

DischargeModel MakeDischargeModel(
    const BatterySpec& spec, const PowerT& vehicle_power, double start_soc) {
  BatteryParameters b;
  b.model = spec.model;
  b.peukert_exponent = spec.peukert_exponent;
  b.reference_power_W = spec.reference_power_W;
  b.open_circuit_V = spec.open_circuit_V;
  b.resistance_ohm = spec.resistance_ohm;
  b.power_ceiling_fraction = spec.power_ceiling_fraction;
  b.max_power_W = spec.max_power_W;
  b.rated_capacity_J = spec.capacity_J > 0 ? spec.capacity_J : vehicle_power.battery_capacity_J;
  b.derating_factor = DeratingFactor(spec.derating);
  const double soc0 = spec.initial_soc > 0 ? spec.initial_soc : vehicle_power.initial_soc;
  b.initial_soc = start_soc > 0 ? start_soc : soc0;
  b.reserve_fraction = spec.reserve_fraction;
  return MakeBatteryDischarge(b);
}

}  // namespace simauv::optimize
