// A simulate run folder: timeseries.csv and summary.json (with the effective configuration)
// written from the typed run, and summary.json read back into a typed stored summary.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/mission_summary.h"
#include "missions/geo_frame.h"
#include "missions/simulation_run.h"

namespace simauv {

/// summary.json of a mission run, pretty-printed (what `simulate --json` prints).
std::string SummaryJsonText(const MissionRun& run);
/// summary.json of an open-loop run.
std::string SummaryJsonText(const PilotFlight& flight);

/// Writes `out`/timeseries.csv (missions/time_series_log.h) and `out`/summary.json.
/// @throws InputError naming the file when it cannot be written
void WriteRunFolder(const std::filesystem::path& out, const MissionRun& run);
void WriteRunFolder(const std::filesystem::path& out, const PilotFlight& flight);

/// The initial trim of an open-loop run, as stored.
struct StoredTrim {
  double stw_mps = 0, rpm = 0, pitch_rad = 0;
};

/// summary.json of a simulate run as read back: SI units and radians again (the stored
/// figures are rounded as written).
struct StoredSimulation {
  std::string kind;  ///< "simulation"
  bool open_loop = false;
  std::string status;  ///< "done", "failed" (missions), "integrator_failure" (open loop)
  std::string name;    ///< the mission's name; "pilot" in open loop
  std::string vehicle;
  std::string navigation_mode;  ///< missions: pilot, heading, waypoint
  RunSummary summary;           ///< ok, message, stop_reason and the figures
  std::optional<GeoPoint> final_position_geo;
  std::optional<StoredTrim> initial_trim;  ///< open loop
  std::string integrator_method;
  double cpu_time_s = 0, total_wall_time_s = 0;  ///< missions
  /// The mission's waypoints (north, east in m) from the stored configuration.
  std::vector<std::pair<double, double>> waypoints_ne_m;
  std::string configuration_text;  ///< the effective configuration, pretty-printed JSON
};

/// Reads `file` (a summary.json written by WriteRunFolder).
/// @throws InputError naming the file and the key for a missing file, invalid JSON, a
///         missing key or a value of the wrong type
StoredSimulation ReadSimulationSummary(const std::filesystem::path& file);

/// The `kind` a summary.json declares ("simulation", "endurance", ...), or nullopt when it
/// has none or is not a JSON object.  @throws InputError for an unreadable file or bad JSON
std::optional<std::string> ReadSummaryKind(const std::filesystem::path& file);

}  // namespace simauv
