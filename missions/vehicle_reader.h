// Reads a vehicle folder (docs/vehicle_format.md) into a Vehicle; writes hydrodynamics.yaml.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "core/derivative_estimate.h"
#include "core/vehicle.h"
#include "missions/quantity_reader.h"

namespace simauv {

/// File name (`mass.yaml`) -> provenance of every quantity and table read from that file.
using FolderProvenance = std::map<std::string, ProvenanceMap>;

/// Reads vehicle.yaml, hydrodynamics.yaml, planes.yaml, propulsion.yaml, mass.yaml and
/// power.yaml of `folder`, as docs/vehicle_format.md specifies, checking every key and the
/// physical ranges listed there.  Converts at the boundary: `_deg` and `_degps` to radians,
/// `battery_capacity_kWh` to joules, `rotation: right|left` to +1/-1; rpm stays rpm.
/// Derivatives not given are zero; mixing rows of planes beyond the last are zero.
/// The added-mass symmetry is not checked here (the dynamics check it).
/// @param provenance  if not null, receives the provenance of each quantity, by file name
/// @throws InputError naming file, line, key, value and expectation for any bad input,
///         including a missing folder or file
Vehicle ReadVehicle(const std::filesystem::path& folder, FolderProvenance* provenance = nullptr);

/// Reads the optional `geometry.yaml` of `folder` (docs/vehicle_format.md, "geometry.yaml"),
/// the hull profile `simauv derive` estimates derivatives from.
/// @return nullopt if the folder has no geometry.yaml
/// @throws InputError for any bad input in the file
std::optional<HullGeometry> ReadHullGeometry(
    const std::filesystem::path& folder, ProvenanceMap* provenance = nullptr);

/// Writes `hull` as a hydrodynamics.yaml that ReadVehicle reads back to the same values
/// (numbers in shortest round-trip form).  A derivative is written if it is nonzero or has a
/// note: with `source: empirical` and its note from `method_notes` (keyed by SNAME name, e.g.
/// `Zw`), else `source: assumption`.  Optional notes keyed `reference_length_m`,
/// `reference_density_kgpm3`, `crossflow` and `crossflow_scale` replace the default notes of
/// those entries; other keys are ignored.  The file is written to a temporary file in the
/// same folder and renamed over `file`, so a failure leaves any previous file untouched.
/// @throws std::invalid_argument if the hull would not read back (non-finite number,
///         non-positive length or density, unequal or non-monotonic stations)
/// @throws std::runtime_error if the file cannot be written
void WriteHydrodynamicsYaml(const HullT<double>& hull,
    const std::map<std::string, std::string>& method_notes, const std::filesystem::path& file);

/// `simauv derive --json`: the estimate as JSON text, {vehicle, reference_length_m, rho_kgpm3,
/// derivatives: {SNAME: {value, method}} (nonzero ones), planes: [{name, lift_slope_per_rad,
/// aspect_ratio}]}, and if `totals` is given, totals: [{name, value, method}] (SI, in its order;
/// core/derivative_estimate.h, TotalDerivatives).
std::string DerivativeEstimateJson(const DerivativeEstimate& estimate, const Vehicle& vehicle,
    double rho_kgpm3, const std::vector<TotalDerivative>* totals = nullptr);

}  // namespace simauv
