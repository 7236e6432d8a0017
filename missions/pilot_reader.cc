// The pilot-commands CSV: virtual and per-plane commands mixed into plane set points.
#include "missions/pilot_reader.h"

#include <fmt/format.h>

#include <numbers>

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
    ActuatorCommand c;
    c.rpm = row[irpm];
    Eigen::Vector4d virt = Eigen::Vector4d::Zero();
    for (int k = 0; k < kNumVirtualCommands; ++k)
      if (ivirt[k] >= 0) virt(k) = row[ivirt[k]] / kDegPerRad;
    for (std::size_t i = 0; i < v.planes.size(); ++i) {
      c.plane_rad[i] = v.mixing[mode].row(i).dot(virt);
      if (iplane[i] >= 0) c.plane_rad[i] += row[iplane[i]] / kDegPerRad;
    }
    c.fore_fill_kg = ifore >= 0 ? row[ifore] : -1;
    c.aft_fill_kg = iaft >= 0 ? row[iaft] : -1;
    s.t_s.push_back(row[it]);
    s.command.push_back(c);
  }
  if (s.t_s.front() > 0)
    throw InputError(
        file, t.row_line[0], "t_s", fmt::format("{}", s.t_s.front()), "the first row at t_s = 0");
  return s;
}

}  // namespace simauv
