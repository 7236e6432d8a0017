// Reads a vehicle's control.yaml (docs/vehicle_format.md, "control.yaml") into ControllerGains.
#pragma once

#include <filesystem>

#include "core/controller.h"
#include "core/vehicle.h"
#include "missions/quantity_reader.h"

namespace simauv {

/// The file spelling of the gain-matrix rows, in VirtualCommand order.
inline constexpr const auto& kGainRowNames = kVirtualCommandNames;

/// Reads `folder`/control.yaml, the vehicle's control computer: rate_hz, mode (a name of
/// `vehicle.mode_names`), the [G], [I], [F] matrices of the paper's set-point law (one
/// quantity per virtual command, 8 numbers in ControlChannel order), the pitch correction,
/// the virtual-command and integrator limits, the speed PID and the set-point rate limits.
/// Converts `_deg` and `_degps` to radians.  Checks every key, each number against its row
/// of ControlQuantityRows (core/quantity_table.h: its range, for a gain entry the sign sense
/// of its loop) and ControllerGains::IsValid.
/// @param provenance  if not null, receives each quantity's provenance by key path (gain rows
///                    as `feedback.rudder`)
/// @throws InputError naming file, line, key, value and expectation for any bad input,
///         including a missing file
ControllerGains ReadControllerGains(
    const std::filesystem::path& folder, const Vehicle& vehicle, ProvenanceMap* provenance = nullptr);

/// As above, reading the vehicle folder first for its mode names.
ControllerGains ReadControllerGains(const std::filesystem::path& folder);

}  // namespace simauv
