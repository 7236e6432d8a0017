// Writes a corrected vehicle folder: the source folder's files with the calibrated
// quantities rewritten in place (docs/vehicle_format.md quantities), everything else kept.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/vehicle.h"
#include "missions/vehicle_reader.h"

namespace simauv {

/// A quantity whose value changed: its file, its dotted key path as the readers record it
/// (`derivatives.Xuu`, `propeller.pitch_ratio`, `hull_interaction.wake_fraction`, `cg_m`,
/// `planes[2].offset_deg`, ...) and the note that replaces the old one (source: calibration).
struct CalibratedQuantity {
  std::string file;
  std::string key;
  std::string note;
  std::string source = "calibration";  ///< as written: `calibration`, or `derived` (simauv design)
};

/// The file and key of a vehicle quantity by its quantity-table name (core/quantity_table.h):
/// "Xuu" (any derivative), "pitch_ratio", "cg_x" (the key `cg_m`), "planes[2].offset_deg", or a
/// control.yaml quantity ("control.speed.kp_rpm_per_mps", ControlQuantityRows), ...
/// @throws std::invalid_argument for a name that is not a row of the table
CalibratedQuantity VehicleQuantityKey(
    const std::string& name, const Vehicle& vehicle, const std::string& note);

/// Copies every file of `source` to `out` (created), then rewrites each calibrated quantity
/// from `vehicle` (control.yaml quantities from `gains`) in file units as `{value: V, source: calibration, note: "..."}` on its own
/// line (inserted beside its siblings if the source file lacks it).  Untouched quantities keep
/// their text, source and note.  The folder is read back and compared.
/// @throws InputError if `source` does not read; std::runtime_error if `out` cannot be
///         written or does not read back to `vehicle`'s calibrated values
void WriteVehicleFolder(const std::filesystem::path& source, const Vehicle& vehicle,
    const std::vector<CalibratedQuantity>& calibrated, const std::filesystem::path& out,
    const ControllerGains* gains = nullptr);

}  // namespace simauv
