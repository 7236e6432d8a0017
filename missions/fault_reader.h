// Reads a mission's `faults:` list (missions/README.md, "Faults") into MissionSpec::faults.
#pragma once

#include "core/controller.h"
#include "core/mission.h"
#include "core/vehicle.h"
#include "missions/quantity_reader.h"

namespace simauv {

/// Reads the list under key `faults` of mission map `r`: each entry an `at_s` within the
/// mission's time limit (spec->stop.max_time_s, so read the stop first), a `kind` and that
/// kind's keys, checked against the vehicle (plane names, plane stops, masses, tanks).
/// `mode` is the controller's mixing mode, for a jammed plane group.
/// @throws InputError naming file, line, key, value and expectation
void ReadFaults(MapReader& r, const Vehicle& vehicle, int mode, MissionSpec* spec);

}  // namespace simauv
