// The time-history CSV of `simauv simulate` (timeseries.csv): one column table for the
// open-loop and the mission runs, written and read back.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/mission.h"
#include "core/simulator.h"
#include "core/vehicle.h"
#include "missions/csv_table.h"
#include "missions/geo_frame.h"

namespace simauv {

/// Which column groups a time history has.  The plant group is always there, first, in
/// the open-loop order: t_s, north_m, east_m, depth_m, roll_deg, pitch_deg, heading_deg,
/// u_mps, v_mps, w_mps, p_dps, q_dps, r_dps, sog_mps, stw_mps, rpm, rpm_cmd, thrust_N,
/// shaft_power_W, electrical_power_W, energy_Wh, soc, fore_kg, aft_kg, then per plane
/// `<name>_deg`, `<name>_cmd_deg`.  The closed-loop group (missions) adds depth_sp_m,
/// heading_sp_deg, pitch_sp_deg, sog_sp_mps, rudder_deg, sternplane_deg, bowplane_deg,
/// roll_cmd_deg, fore_cmd_kg, aft_cmd_kg, payload_kg, cross_track_m, leg,
/// distance_ground_m, distance_water_m; the geographic group latitude_deg, longitude_deg;
/// the navigation group (missions flown on the `estimated` solution) nav_north_m,
/// nav_east_m (the filter's estimate), nav_error_north_m, nav_error_east_m (estimated minus
/// true) and nav_error_m (its horizontal length).
struct TimeSeriesLayout {
  bool closed_loop = false;
  bool geographic = false;
  bool navigation = false;
};

/// The column names, in order, for a vehicle (its planes name columns) and a layout.
std::vector<std::string> TimeSeriesColumns(const Vehicle& vehicle, const TimeSeriesLayout& layout);

/// Header and one row per sample of an open-loop run (plant group only).
std::string TimeSeriesCsv(
    const Vehicle& vehicle, const Environment& env, const SimulationResult& result);

/// Header and one row per sample of a mission; with a frame, the geographic group too.
std::string TimeSeriesCsv(const Vehicle& vehicle, const Environment& env, const MissionResult& result,
    const LocalGeoFrame* frame = nullptr);

/// The columns of a mission's time history as numbers at full precision (the Python
/// module's arrays): the names and values of TimeSeriesCsv, column by column.
struct TimeSeriesValues {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  ///< [column][sample]
};
TimeSeriesValues TimeSeriesColumnValues(const Vehicle& vehicle, const Environment& env,
    const MissionResult& result, const LocalGeoFrame* frame = nullptr);

/// Reads a timeseries.csv back: the columns it has (any of the groups above), one row per
/// sample.  @throws InputError for the CSV's errors (missions/csv_table.h: no rows, a cell
///         that is not a finite number, ...) or no t_s column
CsvTable ReadTimeSeries(const std::filesystem::path& path);

}  // namespace simauv
