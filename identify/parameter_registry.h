// The refittable quantities of a vehicle, environment and sensors, addressed by name.
#pragma once

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/hull_coefficients.h"
#include "core/quantity_table.h"
#include "core/vehicle.h"

namespace simauv::identify {

/// What a parameter changes.  Vehicle-file quantities are rows of core/quantity_table.h
/// (kQuantity); the other kinds are effects the vehicle files do not hold, or groups of rows.
enum class ParameterKind {
  kQuantity,        ///< one row of the quantity table (hull derivative, propulsion, mass, ...)
  kPlaneLiftSlope,  ///< a group of planes, lift slopes scaled together
  kPlaneOffset,     ///< per-plane offsets along weights (a group or a virtual command)
  kPlaneEffectiveness,
  kCurrentNorth,
  kCurrentEast,  ///< per run
  kPitchSensorOffset,
  kRollSensorOffset,
  kHeadingSensorOffset,
  /// Tide: the rate of change of the current, shared by the runs, about the logs' mid-time
  /// (file unit m/s per hour, internal m/s per s; identify/README.md, "Tide").
  kCurrentRateNorth,
  kCurrentRateEast,
  /// Sensor scale factors (measured = scale * true; 1 = calibrated): the speed log / DVL water
  /// track (u, v, w and STW), the depth (pressure) sensor, the tachometer (logged rpm).
  kSpeedLogScale,
  kDepthScale,
  kRpmScale,
  kNetWeight,  ///< weight minus buoyancy added at the hull's cg, kg
  kTowedDrag,  ///< drag area of a towed float or wire, m^2: axial drag only, no moment
  /// One row of ControlQuantityRows (control.yaml: `control.pitch_correction_deg`,
  /// `control.feedback.sternplane.pitch`, ...): it changes the ControllerGains, not the vehicle
  /// (ApplyControlParameters writes it; ApplyParameters leaves it alone).
  kControl,
};

/// A Gaussian prior in file units.
struct Prior {
  double mean = 0;
  double sigma = 1;
};

/// A resolved parameter.  The solver's variable s is dimensionless:
/// internal value = reference + scale * s (SI / rad inside; file value = internal * file_factor).
struct ParameterDef {
  std::string name;  ///< as registered, e.g. "Xuu", "tail.effectiveness", "current_north_mps"
  ParameterKind kind = ParameterKind::kQuantity;
  QuantityRow quantity;  ///< kQuantity, kControl: the table row it sets
  /// Names of the quantity-table rows whose file values it changes (the corrected vehicle
  /// folder rewrites these); empty for effects outside the vehicle (currents, sensor offsets).
  std::vector<std::string> quantities;
  std::vector<int> planes;  ///< plane indices (plane kinds)
  std::vector<double>
      plane_weight;  ///< offsets: per-plane weight; lift slope/effectiveness: base ratio to the first
  double reference = 0;    ///< the vehicle's (kControl: the gains') value (internal units)
  double scale = 1;        ///< internal units per unit of s
  double file_factor = 1;  ///< file units per internal unit
  std::string unit;        ///< file unit ("" for prime derivatives)
  bool per_run = false;
  int run = -1;  ///< per-run parameters: the run index it belongs to
  std::string run_label;
  std::optional<Prior> prior;
  /// Physical range of the value (internal units): the fits keep it inside, so that a
  /// poorly identified parameter stops at its bound (and says so) instead of leaving the
  /// model's validity (the B-series range of P/D, a positive lift slope).
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();

  /// Name with the run for per-run parameters: "current_north_mps[trials.csv run 2]".
  std::string Label() const { return per_run ? name + "[" + run_label + "]" : name; }
  double FileValue(double s) const { return (reference + scale * s) * file_factor; }
  double FileSigma(double sigma_s) const { return scale * sigma_s * file_factor; }
  /// s for a value in file units.
  double SFromFile(double file_value) const { return (file_value / file_factor - reference) / scale; }
  /// The range of s that keeps the value in [lower, upper] (scale > 0).
  double SLower() const { return (lower - reference) / scale; }
  double SUpper() const { return (upper - reference) / scale; }
  bool Bounded() const { return std::isfinite(lower) || std::isfinite(upper); }
};

/// Every name the registry knows, for help and errors (plane names expanded, then the
/// control.yaml quantities `control.*` of ControlQuantityRows).
std::vector<std::string> KnownParameterNames(const Vehicle& vehicle);

/// Resolves `name` for `vehicle` and its control computer `gains` (see identify/README.md,
/// "Parameter registry"): a `control.*` name becomes a kControl parameter whose reference is
/// its value in `gains`, every other name as the two-argument form.
/// Per-run parameters come back with run = -1; the fit expands them per run.
/// @throws std::invalid_argument for an unknown name, naming the nearest known one
ParameterDef ResolveParameter(
    const std::string& name, const Vehicle& vehicle, const ControllerGains& gains);

/// As above for the vehicle's quantities and effects only.
/// @throws std::invalid_argument for an unknown name, and for a `control.*` name (its
///         reference value is in the gains: use the three-argument form)
ParameterDef ResolveParameter(const std::string& name, const Vehicle& vehicle);

/// Height of the top of the hull above the axis (m, z_B); kTowedDrag no longer uses it (the
/// added drag is axial, issue 11), the argument of ApplyParameters stays for its callers.
double TowPointZ(const Vehicle& vehicle);

/// The measurement model's sensor errors: offsets of the measured attitude (measured = true +
/// offset, rad) and scale factors (measured = scale * true) of the speed log / DVL water
/// track (u, v, w, STW), the depth sensor and the tachometer (the logged rpm, an input: the
/// true shaft speed is logged / rpm_scale).
template <typename T>
struct SensorOffsets {
  T roll{0.0}, pitch{0.0}, heading{0.0};
  T speed_scale{1.0}, depth_scale{1.0}, rpm_scale{1.0};
};

/// Writes the values `s` of `defs` into a vehicle, environment and sensor offsets already
/// holding the reference values; per-run parameters apply only when def.run == run.
/// Setting parameters are applied before additive ones (net weight, towed drag), so those
/// add to a refit base value.
template <typename T>
void ApplyParameters(const std::vector<ParameterDef>& defs, const T* s, int run, double tow_z,
    VehicleT<T>* v, EnvironmentT<T>* env, SensorOffsets<T>* sensors) {
  static_cast<void>(tow_z);  // the towed drag is axial: no tow-point moment
  for (std::size_t k = 0; k < defs.size(); ++k) {
    const ParameterDef& d = defs[k];
    if (d.per_run && d.run != run) continue;
    const T value = T(d.reference) + d.scale * s[k];
    switch (d.kind) {
      case ParameterKind::kQuantity:
        QuantityRef(*v, d.quantity) = value;
        break;
      case ParameterKind::kPlaneLiftSlope:
        for (std::size_t i = 0; i < d.planes.size(); ++i)
          v->planes[d.planes[i]].lift_slope_per_rad = value * d.plane_weight[i];
        break;
      case ParameterKind::kPlaneOffset:
        for (std::size_t i = 0; i < d.planes.size(); ++i)
          v->planes[d.planes[i]].offset_rad =
              v->planes[d.planes[i]].offset_rad + d.plane_weight[i] * (value - d.reference);
        break;
      case ParameterKind::kPlaneEffectiveness:
        for (std::size_t i = 0; i < d.planes.size(); ++i)
          v->planes[d.planes[i]].effectiveness = value * d.plane_weight[i];
        break;
      // The currents add their change to the reference: a model (or the score test's joint
      // columns) may hold the tide's one current and the per-run currents at once, and a set
      // would let the last overwrite the other's derivative.
      case ParameterKind::kCurrentNorth:
        env->current_N_mps(0) = env->current_N_mps(0) + (value - d.reference);
        break;
      case ParameterKind::kCurrentEast:
        env->current_N_mps(1) = env->current_N_mps(1) + (value - d.reference);
        break;
      case ParameterKind::kPitchSensorOffset:
        sensors->pitch = value;
        break;
      case ParameterKind::kRollSensorOffset:
        sensors->roll = value;
        break;
      case ParameterKind::kHeadingSensorOffset:
        sensors->heading = value;
        break;
      case ParameterKind::kCurrentRateNorth:
        env->current_rate_N_mps2(0) = env->current_rate_N_mps2(0) + (value - d.reference);
        break;
      case ParameterKind::kCurrentRateEast:
        env->current_rate_N_mps2(1) = env->current_rate_N_mps2(1) + (value - d.reference);
        break;
      case ParameterKind::kSpeedLogScale:
        sensors->speed_scale = value;
        break;
      case ParameterKind::kDepthScale:
        sensors->depth_scale = value;
        break;
      case ParameterKind::kRpmScale:
        sensors->rpm_scale = value;
        break;
      case ParameterKind::kNetWeight:
      case ParameterKind::kTowedDrag:
        break;  // additive: below
      case ParameterKind::kControl:
        break;  // the gains, not the vehicle: ApplyControlParameters
    }
  }
  for (std::size_t k = 0; k < defs.size(); ++k) {
    const ParameterDef& d = defs[k];
    if (d.per_run && d.run != run) continue;
    const T value = T(d.reference) + d.scale * s[k];
    if (d.kind == ParameterKind::kNetWeight) {
      v->mass.mass_kg = v->mass.mass_kg + value;
    } else if (d.kind == ParameterKind::kTowedDrag) {
      const double L = v->hull.length_m;
      constexpr int kXuu = HullIdx("Xuu");
      // Axial only (issue 11): a float or wire towed from near the axis pulls aft; a moment
      // from a tow-point height would need a sternplane "correction" on a purely axial drag.
      v->hull.prime[kXuu] = v->hull.prime[kXuu] - value / (L * L);
    }
  }
}

/// Writes the values `s` of the kControl parameters of `defs` into `gains` (already holding
/// the reference values; other kinds are skipped): gains = reference + scale * s, internal
/// units (`control.pitch_correction_deg` sets gains->pitch_correction_rad).  Per-run
/// parameters apply only when def.run == run.  In double: the closed-loop fits (steady trim,
/// manoeuvres) differentiate numerically.
void ApplyControlParameters(
    const std::vector<ParameterDef>& defs, const double* s, int run, ControllerGains* gains);

/// The gains with the kControl values `s` of `defs` written in: what the corrected vehicle
/// folder's control.yaml holds.
ControllerGains GainsWithValues(
    const ControllerGains& gains, const std::vector<ParameterDef>& defs, const std::vector<double>& s);

/// The vehicle with the parameter values (file units) written in: what the corrected
/// vehicle folder holds.  Per-run parameters (currents) and sensor offsets do not belong to
/// the vehicle and are skipped.
Vehicle VehicleWithValues(
    const Vehicle& vehicle, const std::vector<ParameterDef>& defs, const std::vector<double>& s);

}  // namespace simauv::identify
