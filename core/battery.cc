// The battery: temperature derating, effective capacity, budget and power ceiling.
#include "core/battery.h"

#include <algorithm>

namespace simauv {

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

BatteryDischarge MakeBatteryDischarge(const BatteryParameters& b) {
  BatteryDischarge m;
  m.model = b.model;
  m.exponent = b.model == BatteryModel::kPeukert ? b.peukert_exponent : 1.0;
  m.reference_power_W = b.model == BatteryModel::kPeukert ? b.reference_power_W : 1.0;
  m.open_circuit_V = b.open_circuit_V;
  m.resistance_ohm = b.resistance_ohm;
  m.rated_capacity_J = b.rated_capacity_J;
  m.state_of_health = b.state_of_health;
  m.derating_factor = b.derating_factor;
  m.capacity_J = m.rated_capacity_J * m.state_of_health * m.derating_factor;
  m.initial_soc = b.initial_soc;
  m.reserve_fraction = b.reserve_fraction;
  m.budget_J = (m.initial_soc - m.reserve_fraction) * m.capacity_J;
  m.power_ceiling_W = b.max_power_W;
  if (b.model == BatteryModel::kOcvResistance) {
    const double pmax = b.open_circuit_V * b.open_circuit_V / (4.0 * b.resistance_ohm);
    m.power_ceiling_W = std::min(m.power_ceiling_W, b.power_ceiling_fraction * pmax);
  }
  return m;
}

}  // namespace simauv
