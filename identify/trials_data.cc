// Building fit inputs from log columns and steady-table rows (file units -> SI).
#include "identify/trials_data.h"

#include <optional>
#include <stdexcept>

namespace simauv::identify {

LoggedRun LoggedRunFromColumns(std::string label, std::map<std::string, std::vector<double>> columns,
    const Vehicle& vehicle, int mode, std::vector<int> line) {
  LoggedRun r;
  r.label = std::move(label);
  auto get = [&](const std::string& name) -> std::vector<double>* {
    const auto it = columns.find(name);
    return it == columns.end() ? nullptr : &it->second;
  };
  // Moves a column out (its storage becomes the run's), converted to SI in place.
  auto take = [](std::vector<double>* col, double divisor) {
    std::vector<double> out = std::move(*col);
    if (divisor != 1)
      for (double& x : out) x /= divisor;
    return out;
  };
  std::vector<double>* t = get("t_s");
  std::vector<double>* rpm = get("rpm");
  if (!t || !rpm) throw std::invalid_argument(r.label + ": a log needs the columns t_s and rpm");
  const std::size_t n = t->size();
  for (const auto& [name, col] : columns)
    if (col.size() != n)
      throw std::invalid_argument(r.label + ": column '" + name + "' has a different length");
  const std::size_t np = vehicle.planes.size();
  bool any_plane = false;
  for (const auto& p : vehicle.planes) any_plane = any_plane || get(p.name + "_deg");
  if (!any_plane) {
    static const char* kVirtual[kNumVirtualCommands] = {
        "rudder_deg", "sternplane_deg", "bowplane_deg", "roll_cmd_deg"};
    bool any_virtual = false;
    for (const char* c : kVirtual) any_virtual = any_virtual || get(c);
    if (!any_virtual)
      throw std::invalid_argument(
          r.label + ": a log needs the plane angles (<plane>_deg) or the virtual commands");
  }
  r.t_s = take(t, 1);
  r.rpm = take(rpm, 1);
  for (int c = 0; c < kNumLogChannels; ++c)
    if (auto* col = get(kChannelColumns[c])) r.y[c] = take(col, kChannelFileFactor[c]);
  r.plane_rad.resize(np);
  if (any_plane) {
    for (std::size_t i = 0; i < np; ++i) {
      if (auto* col = get(vehicle.planes[i].name + "_deg")) {
        r.plane_rad[i] = take(col, kDegPerRad);
      } else {
        r.plane_rad[i].assign(n, 0.0);
      }
    }
  } else {
    static const char* kVirtual[kNumVirtualCommands] = {
        "rudder_deg", "sternplane_deg", "bowplane_deg", "roll_cmd_deg"};
    for (std::size_t i = 0; i < np; ++i) r.plane_rad[i].assign(n, 0.0);
    for (int c = 0; c < kNumVirtualCommands; ++c) {
      auto* col = get(kVirtual[c]);
      if (!col) continue;
      for (std::size_t i = 0; i < np; ++i)
        for (std::size_t k = 0; k < n; ++k)
          r.plane_rad[i][k] += vehicle.mixing[mode](static_cast<int>(i), c) * (*col)[k] / kDegPerRad;
      std::vector<double>().swap(*col);  // done with it
    }
  }
  if (auto* c = get("fore_kg")) r.fore_kg = take(c, 1);
  if (auto* c = get("aft_kg")) r.aft_kg = take(c, 1);
  if (auto* c = get("payload_kg")) r.payload_kg = take(c, 1);
  r.line = std::move(line);
  return r;
}

SteadyRun SteadyRunFromValues(std::string label, const std::map<std::string, double>& row, int line) {
  SteadyRun s;
  s.label = std::move(label);
  s.line = line;
  auto get = [&](const char* name) -> std::optional<double> {
    const auto it = row.find(name);
    return it == row.end() ? std::nullopt : std::optional<double>(it->second);
  };
  const auto sp = get("sog_setpoint_mps"), speed = get("stw_mps"), rpm = get("rpm");
  if (!rpm || !(speed || sp))
    throw std::invalid_argument(s.label + ": a steady run needs stw_mps and rpm");
  s.sog_setpoint_mps = sp.value_or(speed.value_or(0));
  s.stw_mps = speed.value_or(s.sog_setpoint_mps);
  s.stw_sigma_mps = get("stw_sigma_mps").value_or(0);
  s.rpm = *rpm;
  s.rpm_sigma = get("rpm_sigma").value_or(0);
  if (const auto p = get("pitch_deg")) {
    s.has_pitch = true;
    s.pitch_rad = *p / kDegPerRad;
    s.pitch_sigma_rad = get("pitch_sigma_deg").value_or(0) / kDegPerRad;
  }
  if (const auto p = get("roll_deg")) {
    s.has_roll = true;
    s.roll_rad = *p / kDegPerRad;
    s.roll_sigma_rad = get("roll_sigma_deg").value_or(0) / kDegPerRad;
  }
  s.depth_m = get("depth_m").value_or(50.0);
  s.heading_rad = get("heading_deg").value_or(0.0) / kDegPerRad;
  return s;
}

}  // namespace simauv::identify
