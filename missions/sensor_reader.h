// Reads a vehicle's optional sensors.yaml (core/sensors.h SensorSpec): the instruments'
// datasheet error figures, each a quantity {value, source, note}.
#pragma once

#include <filesystem>

#include "core/sensors.h"
#include "missions/quantity_reader.h"

namespace simauv {

/// True when `folder` has a sensors.yaml.
bool HasSensorsFile(const std::filesystem::path& folder);

/// Reads `folder`/sensors.yaml.  Sections depth, attitude, dvl, speed_log, beacon, gps, each
/// optional (absent: that instrument is perfect, or the fix source unused), each with all
/// its keys; every number against its row of SensorQuantityRows (core/quantity_table.h: key,
/// unit, range).  Converts degrees, deg/h, deg/sqrt(h) and percent to radians, rad/s,
/// rad/sqrt(s) and fractions.  The attitude and dvl sections are required (the filter dead
/// reckons with them).
/// @param provenance  if not null, receives each quantity's provenance by key path
/// @throws InputError naming file, line, key, value and expectation for any bad input,
///         including a missing file
SensorSpec ReadSensors(const std::filesystem::path& folder, ProvenanceMap* provenance = nullptr);

}  // namespace simauv
