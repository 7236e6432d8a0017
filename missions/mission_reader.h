// Reads a mission file (missions/README.md) into the MissionSpec that RunMission flies.
#pragma once

#include <filesystem>
#include <limits>
#include <optional>
#include <string>

#include "core/controller.h"
#include "core/mission.h"
#include "missions/geo_frame.h"

namespace simauv {

/// What a mission changes in the vehicle's control.yaml.
struct ControllerOverrides {
  std::optional<double> rate_hz;
  std::optional<int> mode;  ///< index into the vehicle's mode_names

  /// Replaces the fields that are set.
  void ApplyTo(ControllerGains* gains) const;
};

/// The dive-and-climb analysis of Table 2 (core/manoeuvre_metrics.h): the times the depth
/// set point was ordered down and back up, and the crossing depths.  In pilot and heading
/// modes the times default to the schedule's first deeper and next shallower entries; in
/// waypoint mode, absent times are left to the caller to take from the run (the leg
/// changes are known only then).
struct DiveClimbRequest {
  std::optional<double> dive_order_s;
  std::optional<double> climb_order_s;
  double upper_m = 6.0;
  double lower_m = 12.0;
};

/// Averages over a window of steady flight (Table 1: speed, rpm and pitch achieved).
struct SteadyRequest {
  double from_s = 0;
  double to_s = std::numeric_limits<double>::infinity();
};

/// A mission file as read: the vehicle it names, what to fly, and what to report.
struct MissionFile {
  std::filesystem::path file;            ///< as opened
  std::string vehicle;                   ///< as written in the file
  std::filesystem::path vehicle_folder;  ///< resolved: relative to the file, or built-in
  MissionSpec spec;                      ///< positions in the local plane, SI units, radians
  ControllerOverrides controller;
  /// Geographic missions (a latitude/longitude start or an `origin`): the local plane's origin.
  std::optional<GeoPoint> origin;
  std::optional<DiveClimbRequest> dive_climb;
  std::optional<SteadyRequest> steady;
};

/// Reads `path`.  Reads the vehicle folder it names too (ReadVehicle), to check the control
/// mode name, the tank fills against their capacities and the payload compensation, and
/// to default the payload to the vehicle's.  Geographic positions are converted to the
/// local north/east plane by LocalGeoFrame about the origin (the start, or `origin`).
/// @throws InputError naming file, line, key, value and expectation for any bad input:
///         unknown, missing or duplicate keys, wrong types, values out of range, both or
///         neither of two alternative keys, times that do not increase, an unknown vehicle or
///         mode; also the vehicle folder's own errors
MissionFile ReadMission(const std::filesystem::path& path);

}  // namespace simauv
