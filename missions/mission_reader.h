// Reads a mission file (missions/README.md) into the MissionSpec that RunMission flies.
#pragma once

#include <filesystem>
#include <limits>
#include <optional>
#include <string>

#include "core/controller.h"
#include "core/manoeuvre_metrics.h"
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
  /// The `integrator:` block over IntegratorOptions' defaults (a per-run accuracy trade,
  /// e.g. a looser actuator tolerance for a small vehicle with fast fins; bench/README.md).
  IntegratorOptions integrator;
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
