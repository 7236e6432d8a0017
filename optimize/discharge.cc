// Battery discharge models: derating and the budget.
#include "optimize/discharge.h"

#include <algorithm>

namespace simauv::optimize {

double DeratingFactor(const TemperatureDerating& d) {
  if (!d.enabled || d.temperature_C.empty()) return 1.0;
  const std::vector<double>& x = d.temperature_C;
  const std::vector<double>& y = d.capacity_factor;
  const double T = d.water_temperature_C;
  if (T <= x.front()) return y.front();
  if (T >= x.back()) return y.back();
  const std::size_t k = std::upper_bound(x.begin(), x.end(), T) - x.begin();
  const double a = (T - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + a * (y[k] - y[k - 1]);
}

DischargeModel MakeDischargeModel(
    const BatterySpec& spec, const PowerT& vehicle_power, double start_soc) {
  DischargeModel m;
  m.model = spec.model;
  m.exponent = spec.model == BatteryModel::kPeukert ? spec.peukert_exponent : 1.0;
  m.reference_power_W = spec.model == BatteryModel::kPeukert ? spec.reference_power_W : 1.0;
  m.open_circuit_V = spec.open_circuit_V;
  m.resistance_ohm = spec.resistance_ohm;
  m.rated_capacity_J = spec.capacity_J > 0 ? spec.capacity_J : vehicle_power.battery_capacity_J;
  m.derating_factor = DeratingFactor(spec.derating);
  m.capacity_J = m.rated_capacity_J * m.derating_factor;
  const double soc0 = spec.initial_soc > 0 ? spec.initial_soc : vehicle_power.initial_soc;
  m.initial_soc = start_soc > 0 ? start_soc : soc0;
  m.reserve_fraction = spec.reserve_fraction;
  m.budget_J = (m.initial_soc - m.reserve_fraction) * m.capacity_J;
  m.power_ceiling_W = spec.max_power_W;
  if (spec.model == BatteryModel::kOcvResistance) {
    const double pmax = spec.open_circuit_V * spec.open_circuit_V / (4.0 * spec.resistance_ohm);
    m.power_ceiling_W = std::min(m.power_ceiling_W, spec.power_ceiling_fraction * pmax);
  }
  return m;
}

}  // namespace simauv::optimize
