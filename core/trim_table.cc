// Trim over a list of speeds: one row per speed with the endurance and range the battery gives.
#include "core/trim_table.h"

namespace simauv {

bool TrimTable::AllConverged() const {
  for (const TrimRow& r : rows)
    if (!r.trim.converged) return false;
  return true;
}

TrimTable SolveTrimTable(const Vehicle& vehicle, const std::vector<double>& speeds_mps, double depth_m,
    int control_mode, double rho_kgpm3) {
  TrimTable t;
  TrimConditions& c = t.conditions;
  c.vehicle = vehicle.name;
  c.depth_m = depth_m;
  c.water_density_kgpm3 = rho_kgpm3;
  c.control_mode = control_mode;
  if (control_mode >= 0 && control_mode < static_cast<int>(vehicle.mode_names.size()))
    c.control_mode_name = vehicle.mode_names[control_mode];
  c.hotel_W = vehicle.power.hotel_W;
  c.battery_capacity_J = vehicle.power.battery_capacity_J;
  c.initial_soc = vehicle.power.initial_soc;
  c.motor_torque_max_Nm = vehicle.propulsion.motor_torque_max_Nm;
  for (const auto& p : vehicle.planes) c.plane_names.push_back(p.name);
  Environment env;
  env.rho_kgpm3 = rho_kgpm3;
  for (double s : speeds_mps) {
    TrimOptions o;
    o.stw_mps = s;
    o.depth_m = depth_m;
    o.control_mode = control_mode;
    TrimRow row;
    row.trim = SolveTrim(vehicle, env, o);
    if (c.battery_capacity_J > 0 && row.trim.electrical_power_W > 0) {
      row.has_endurance = true;
      row.endurance_s = c.battery_capacity_J * c.initial_soc / row.trim.electrical_power_W;
      row.range_m = row.endurance_s * row.trim.stw_mps;
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace simauv
