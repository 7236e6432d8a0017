// The trim table as JSON: one shape for one speed or many.
#include "missions/trim_io.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/units.h"
#include "missions/output_files.h"

namespace simauv {

namespace {

nlohmann::json RowJson(const TrimRow& row, const TrimConditions& c) {
  const TrimResult& r = row.trim;
  nlohmann::json j;
  j["stw_mps"] = JsonNumber(r.stw_mps, 4);
  j["converged"] = r.converged;
  j["rpm"] = JsonNumber(r.rpm, 3);
  j["motor_rpm"] = JsonNumber(r.motor_rpm, 2);
  j["pitch_deg"] = JsonNumber(r.pitch_rad * kDegPerRad, 4);
  j["roll_deg"] = JsonNumber(r.roll_rad * kDegPerRad, 4);
  j["sway_mps"] = JsonNumber(r.sway_mps, 5);
  j["sternplane_deg"] = JsonNumber(r.sternplane_rad * kDegPerRad, 4);
  j["rudder_deg"] = JsonNumber(r.rudder_rad * kDegPerRad, 4);
  j["bowplane_deg"] = JsonNumber(r.bowplane_rad * kDegPerRad, 4);
  nlohmann::json planes = nlohmann::json::object();
  for (std::size_t i = 0; i < c.plane_names.size() && i < r.plane_rad.size(); ++i)
    planes[c.plane_names[i] + "_deg"] = JsonNumber(r.plane_rad[i] * kDegPerRad, 4);
  j["planes"] = planes;
  j["thrust_N"] = JsonNumber(r.thrust_N, 3);
  j["drag_N"] = JsonNumber(r.drag_N, 3);
  j["advance_ratio"] = JsonNumber(r.advance_ratio, 5);
  j["KT"] = JsonNumber(r.KT, 5);
  j["KQ"] = JsonNumber(r.KQ, 6);
  j["propeller_efficiency"] = JsonNumber(r.propeller_efficiency, 4);
  j["hull_efficiency"] = JsonNumber(r.hull_efficiency, 4);
  j["propeller_torque_Nm"] = JsonNumber(r.propeller_torque_Nm, 3);
  j["motor_torque_Nm"] = JsonNumber(r.motor_torque_Nm, 3);
  j["motor_limited"] = r.motor_limited;
  j["shaft_power_W"] = JsonNumber(r.shaft_power_W, 2);
  j["electrical_power_W"] = JsonNumber(r.electrical_power_W, 2);
  if (row.has_endurance) {
    j["endurance_h"] = JsonNumber(row.endurance_s / 3600, 3);
    j["range_km"] = JsonNumber(row.range_m / 1000, 2);
  }
  j["residual"] = JsonNumber(r.residual_norm);
  if (!r.converged) j["message"] = r.message;
  return j;
}

}  // namespace

std::string TrimTableJson(const TrimTable& table) {
  const TrimConditions& c = table.conditions;
  nlohmann::json j;
  j["conditions"] = {{"vehicle", c.vehicle}, {"depth_m", c.depth_m},
      {"water_density_kgpm3", c.water_density_kgpm3}, {"control_mode", c.control_mode + 1},
      {"control_mode_name", c.control_mode_name}, {"hotel_W", c.hotel_W},
      {"battery_capacity_kWh", c.battery_capacity_J / kJPerKWh}, {"initial_soc", c.initial_soc},
      {"motor_torque_max_Nm", c.motor_torque_max_Nm}};
  nlohmann::json rows = nlohmann::json::array();
  for (const TrimRow& r : table.rows) rows.push_back(RowJson(r, c));
  j["rows"] = rows;
  return j.dump(2);
}

}  // namespace simauv
