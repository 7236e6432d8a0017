// Reads the open-loop pilot-commands CSV (`simauv simulate --pilot`) into a PilotSchedule.
#pragma once

#include <filesystem>

#include "core/simulator.h"
#include "core/vehicle.h"

namespace simauv {

/// Reads `path`: columns t_s and rpm, then virtual commands (rudder_deg, sternplane_deg,
/// bowplane_deg, roll_deg), mixed into plane deflections by the vehicle's mixing matrix of
/// `control_mode` (0, 1, 2), and/or per-plane `<name>_deg` columns, which are added;
/// optional fore_fill_kg, aft_fill_kg (absent: the tanks hold).  Degrees become radians.
/// @throws InputError naming file, line and column for an unknown column, times that do not
///         increase or do not start at 0, a negative rpm, and the CSV's own errors
///         (missions/csv_table.h)
PilotSchedule ReadPilotSchedule(
    const std::filesystem::path& path, const Vehicle& vehicle, int control_mode);

}  // namespace simauv
