// Reads trials data for identify/: time-series logs and steady-run tables (identify/README.md).
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/vehicle.h"

namespace simauv {

/// One run of a time-series log: columns in file units by name (t_s first), one entry per row.
struct TrialsLogRun {
  int run = 0;                                         ///< the `run` column's value (0 without one)
  std::vector<int> line;                               ///< file line of each row
  std::map<std::string, std::vector<double>> columns;  ///< the recognised columns only
};

struct TrialsLog {
  std::string file;
  std::vector<TrialsLogRun> runs;
  std::vector<std::string> used_columns, ignored_columns;
};

/// The columns a time-series log may have besides t_s and run: rpm, the measured outputs,
/// `<plane>_deg` for the vehicle's planes, the virtual plane commands and the tank masses.
std::set<std::string> KnownLogColumns(const Vehicle& vehicle);
/// True for a measured-output column (north_m ... stw_mps).
bool KnownLogOutputColumn(const std::string& column);

/// Reads a time-series log: CSV with unit-carrying headers (every `simauv simulate`
/// timeseries.csv is one).  Recognised columns: t_s, run, rpm, north_m, east_m, depth_m,
/// roll_deg, pitch_deg, heading_deg, u_mps, v_mps, w_mps, p_dps, q_dps, r_dps, sog_mps,
/// stw_mps, `<plane>_deg` for the vehicle's planes, rudder_deg, sternplane_deg, bowplane_deg,
/// roll_cmd_deg, fore_kg, aft_kg, payload_kg; others are ignored (listed).
/// @throws InputError naming file, line and column for: a missing t_s or rpm, no plane input,
///         no measured output, a known quantity in another unit (`pitch_rad`), NaN or a
///         non-number, a short or long row, time not increasing within a run, a run that
///         reappears after another, a non-integer run
TrialsLog ReadTrialsLog(const std::filesystem::path& file, const Vehicle& vehicle);

/// ReadTrialsLog in one pass without holding the file: the text is read a line at a time and
/// parsed straight into the current run's columns (doubles); each run, once complete and
/// checked, is trimmed to its size and handed to `on_run` (moved), so the reader holds one
/// run besides what the caller keeps.  Returns the log without its runs (file and columns).
/// @throws InputError as ReadTrialsLog (the first error in file order)
TrialsLog StreamTrialsLog(const std::filesystem::path& file, const Vehicle& vehicle,
    const std::function<void(TrialsLogRun&&)>& on_run);

/// A steady-run table: one row per steady level run, columns by name in file units.
struct SteadyRunTable {
  std::string file;
  std::vector<int> line;
  std::vector<std::map<std::string, double>> rows;
};

/// Reads a steady-run table: sog_setpoint_mps, stw_mps, stw_sigma_mps, rpm, rpm_sigma,
/// pitch_deg, pitch_sigma_deg, roll_deg, roll_sigma_deg, depth_m, heading_deg (rpm and one of
/// the speeds required; others optional; unknown columns rejected).
/// @throws InputError naming file, line and column for bad input, including wrong units and
///         negative sigmas
SteadyRunTable ReadSteadyRuns(const std::filesystem::path& file);

}  // namespace simauv
