// The pilot-commands CSV: virtual and per-plane commands mixed into plane set points.
#include "missions/pilot_reader.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/controller.h"
#include "core/units.h"
#include "missions/csv_table.h"
#include "missions/input_error.h"

namespace simauv {

PilotSchedule ReadPilotSchedule(const std::filesystem::path& path, const Vehicle& v, int mode) {
  const std::string file = path.string();
  const CsvTable t = ReadCsvTable(path);
  const int it = t.Require("t_s"), irpm = t.Require("rpm");
  const char* virt_names[kNumVirtualCommands] = {
      "rudder_deg", "sternplane_deg", "bowplane_deg", "roll_deg"};
  int ivirt[kNumVirtualCommands];
  for (int k = 0; k < kNumVirtualCommands; ++k) ivirt[k] = t.Find(virt_names[k]);
  std::vector<int> iplane;
  for (const auto& p : v.planes) iplane.push_back(t.Find(p.name + "_deg"));
  const int ifore = t.Find("fore_fill_kg"), iaft = t.Find("aft_fill_kg");
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    const std::string& name = t.columns[c];
    bool known = name == "t_s" || name == "rpm" || name == "fore_fill_kg" || name == "aft_fill_kg";
    for (auto* vn : virt_names) known = known || name == vn;
    for (const auto& p : v.planes) known = known || name == p.name + "_deg";
    if (!known) {
      std::string planes;
      for (const auto& p : v.planes) planes += ", " + p.name + "_deg";
      throw InputError(file, 1, "", "unknown column '" + name + "'",
          "t_s, rpm, rudder_deg, sternplane_deg, bowplane_deg, roll_deg, fore_fill_kg, aft_fill_kg" +
              planes);
    }
  }
  PilotSchedule s;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    if (!s.t_s.empty() && row[it] <= s.t_s.back())
      throw InputError(file, t.row_line[r], "t_s", fmt::format("{}", row[it]),
          fmt::format("a time after the previous row's {} s", s.t_s.back()));
    if (row[irpm] < 0)
      throw InputError(
          file, t.row_line[r], "rpm", fmt::format("{}", row[irpm]), "rpm >= 0 (astern is not modelled)");
    const double max_rpm = v.propulsion.motor_speed_max_rpm / v.propulsion.gear_ratio;
    if (row[irpm] > max_rpm)
      throw InputError(file, t.row_line[r], "rpm", fmt::format("{}", row[irpm]),
          fmt::format("rpm <= {:.1f}, the most the motor turns the screw (propulsion.yaml: "
                      "{} motor rpm through a {} gear)",
              max_rpm, v.propulsion.motor_speed_max_rpm, v.propulsion.gear_ratio));
    ActuatorCommand c;
    c.rpm = row[irpm];
    Eigen::Vector4d virt = Eigen::Vector4d::Zero();
    for (int k = 0; k < kNumVirtualCommands; ++k)
      if (ivirt[k] >= 0) virt(k) = row[ivirt[k]] / kDegPerRad;
    for (std::size_t i = 0; i < v.planes.size(); ++i) {
      c.plane_rad[i] = v.mixing[mode].row(i).dot(virt);
      if (iplane[i] >= 0) c.plane_rad[i] += row[iplane[i]] / kDegPerRad;
    }
    // A plane command beyond the plane's stop: name the columns that put it there.
    for (std::size_t i = 0; i < v.planes.size(); ++i) {
      const PlaneT<double>& p = v.planes[i];
      if (std::abs(c.plane_rad[i]) <= p.max_deflection_rad * (1 + 1e-12)) continue;
      std::string keys, values;
      for (int k = 0; k < kNumVirtualCommands; ++k) {
        if (ivirt[k] < 0 || v.mixing[mode](static_cast<int>(i), k) == 0.0 || row[ivirt[k]] == 0.0)
          continue;
        keys += fmt::format("{}{}", keys.empty() ? "" : "+", virt_names[k]);
        values += fmt::format("{}{}", values.empty() ? "" : ", ", row[ivirt[k]]);
      }
      if (iplane[i] >= 0 && row[iplane[i]] != 0.0) {
        keys += fmt::format("{}{}_deg", keys.empty() ? "" : "+", p.name);
        values += fmt::format("{}{}", values.empty() ? "" : ", ", row[iplane[i]]);
      }
      throw InputError(file, t.row_line[r], keys, values,
          fmt::format("commands that keep plane {} within its {:.1f} deg stop (planes.yaml "
                      "max_deflection; mixed: {:.1f} deg)",
              p.name, p.max_deflection_rad * kDegPerRad, c.plane_rad[i] * kDegPerRad));
    }
    const auto fill = [&](int column, const TankT& tank, const char* key) -> double {
      if (column < 0) return -1;
      const double kg = row[column];
      if (kg < 0 || kg > tank.capacity_kg)
        throw InputError(file, t.row_line[r], key, fmt::format("{}", kg),
            fmt::format("0 to {} kg, what the {} tank holds (mass.yaml)", tank.capacity_kg, tank.name));
      return kg;
    };
    c.fore_fill_kg = fill(ifore, v.mass.fore, "fore_fill_kg");
    c.aft_fill_kg = fill(iaft, v.mass.aft, "aft_fill_kg");
    s.t_s.push_back(row[it]);
    s.command.push_back(c);
  }
  if (s.t_s.front() > 0)
    throw InputError(
        file, t.row_line[0], "t_s", fmt::format("{}", s.t_s.front()), "the first row at t_s = 0");
  return s;
}

}  // namespace simauv
