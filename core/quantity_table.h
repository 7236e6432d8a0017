// The named vehicle quantities: one row each (file, key, unit, range, registry name, solver
// scale, accessor), used by the vehicle reader (ranges), the vehicle writer (file and key of
// a refit quantity) and identify's parameter registry (names, units, scales, bounds).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/controller.h"
#include "core/interval.h"
#include "core/sensors.h"
#include "core/vehicle.h"

namespace simauv {

/// The vehicle field a quantity row reads and writes (QuantityRef).
enum class QuantityField {
  kHullPrime,  ///< hull.prime[index], index by core/hull_coefficients.h
  kCrossflowScale,
  kFrictionArea,  ///< hull.friction_area_m2
  kPitchRatio,
  kPropellerDiameter,
  kWakeFraction,
  kThrustDeduction,
  kMass,
  kVolume,
  kCg,  ///< mass.cg_m(index)
  kCb,  ///< mass.cb_m(index)
  kPlaneLiftSlope,
  kPlaneOffset,
  kPlaneEffectiveness,  ///< planes[index]
  // Trials effects (issue 11): fouling and hull compression.
  kThrustFactor,
  kTorqueFactor,
  kVolumeLoss,
  // control.yaml (ControllerGains: ControlRef)
  kControlRate,
  kPitchCorrection,
  kVirtualLimit,
  kIntegratorLimit,
  kSpeedKp,
  kSpeedKi,
  kSpeedKd,
  kSpeedIntegratorLimit,
  kDepthRateLimit,
  kHeadingRateLimit,
  kSpeedRateLimit,
  kFeedbackGain,     ///< feedback(index / kNumChannels, index % kNumChannels), [G]
  kIntegralGain,     ///< integral(...), [I]
  kFeedforwardGain,  ///< feedforward(...), [F]
  // control.yaml `emergency:` (EmergencyPlan: EmergencyRef)
  kEmergency,  ///< index: EmergencyField
  // sensors.yaml (SensorSpec: SensorRef)
  kSensor,  ///< index: the row's position in SensorQuantityRows
};

/// One named vehicle quantity.  Pattern rows (index -1) stand for one row per hull
/// derivative (`derivatives.*`) or per plane (`planes[*].attr`); QuantityRows expands them.
struct QuantityRow {
  std::string name;           ///< registry name: "pitch_ratio", "cg_x", "Xuu", "planes[1].offset_deg"
  std::string file;           ///< vehicle file: "propulsion.yaml"
  std::string key;            ///< dotted key path as the reader records it: "propeller.pitch_ratio"
  std::string unit;           ///< unit at the file ("" for a number without one)
  double file_factor = 1;     ///< file units per internal (SI, rad) unit
  Interval range;             ///< admissible file value (the reader refuses others)
  std::string why;            ///< added to the reader's expectation ("Wageningen B-series range"), or ""
  double scale = 1;           ///< typical change for the solver, internal units ...
  double relative_scale = 0;  ///< ... or this fraction of |value| if larger
  QuantityField field = QuantityField::kHullPrime;
  int index = -1;  ///< hull term, vector component or plane index; -1 in a pattern row
  /// The key holds a list: a 3-vector (`index` is the component) or a gain row of
  /// kNumChannels numbers (the component is `index % kNumChannels`).
  bool vector_component = false;

  /// The solver scale at a value (internal units).
  double ScaleAt(double value) const;
};

/// The table as declared, pattern rows included.
const std::vector<QuantityRow>& QuantityTable();

/// The table for `vehicle`: fixed rows, then one row per hull derivative and per plane
/// attribute (names `Xuu`, `planes[2].offset_deg`).
std::vector<QuantityRow> QuantityRows(const Vehicle& vehicle);

/// The row named `name` for `vehicle`, or nullopt.
std::optional<QuantityRow> FindQuantity(std::string_view name, const Vehicle& vehicle);

/// The declared row (pattern rows by their pattern key, e.g. `planes[*].offset_deg`) of a
/// file and key, for the reader's ranges.
/// @throws std::logic_error if the table has no such row (a programming error)
const QuantityRow& QuantityAt(std::string_view file, std::string_view key);

/// The vehicle's field of `row` (internal units), for double and ceres::Jet vehicles alike.
template <typename V>
auto& QuantityRef(V& vehicle, const QuantityRow& row) {
  switch (row.field) {
    case QuantityField::kCrossflowScale:
      return vehicle.hull.crossflow_scale;
    case QuantityField::kFrictionArea:
      return vehicle.hull.friction_area_m2;
    case QuantityField::kPitchRatio:
      return vehicle.propulsion.pitch_ratio;
    case QuantityField::kPropellerDiameter:
      return vehicle.propulsion.diameter_m;
    case QuantityField::kWakeFraction:
      return vehicle.propulsion.wake_fraction;
    case QuantityField::kThrustDeduction:
      return vehicle.propulsion.thrust_deduction;
    case QuantityField::kMass:
      return vehicle.mass.mass_kg;
    case QuantityField::kVolume:
      return vehicle.mass.volume_m3;
    case QuantityField::kCg:
      return vehicle.mass.cg_m.coeffRef(row.index);
    case QuantityField::kCb:
      return vehicle.mass.cb_m.coeffRef(row.index);
    case QuantityField::kPlaneLiftSlope:
      return vehicle.planes.at(row.index).lift_slope_per_rad;
    case QuantityField::kPlaneOffset:
      return vehicle.planes.at(row.index).offset_rad;
    case QuantityField::kPlaneEffectiveness:
      return vehicle.planes.at(row.index).effectiveness;
    case QuantityField::kThrustFactor:
      return vehicle.propulsion.thrust_factor;
    case QuantityField::kTorqueFactor:
      return vehicle.propulsion.torque_factor;
    case QuantityField::kVolumeLoss:
      return vehicle.mass.volume_loss_m3_per_m;
    default:
      break;  // kHullPrime; a control.yaml row has no vehicle field (at(-1) throws)
  }
  return vehicle.hull.prime.at(row.index);
}

/// The control computer's quantities of control.yaml: the scalars (names `control.rate_hz`,
/// `control.pitch_correction_deg`, `control.speed.kp_rpm_per_mps`, ...: rate, pitch
/// correction, limits, the speed PID and the set-point limits), then one row per entry of the
/// gain matrices, `control.<matrix>.<command>.<channel>` with matrix `feedback` ([G]),
/// `integral` ([I]) or `feedforward` ([F]), command a kVirtualCommandNames entry and channel
/// a kControlChannelNames entry (`control.feedback.sternplane.pitch`), in file key
/// `<matrix>.<command>` (a list of kNumChannels numbers), rows in channel order.  Units per
/// channel kind: [G] and [F] in rad/rad, rad/(rad/s), rad/m, rad/(m/s); [I] per second of the
/// integrated error: rad/(rad s), rad/rad, rad/(m s), rad/m.  The ranges of the entries are
/// the sign senses of core/controller.h on the loop each command closes (feedback: P and D,
/// integral: P); the other entries take any finite number.  Not in QuantityRows (they are
/// not vehicle fields).
const std::vector<QuantityRow>& ControlQuantityRows();

/// The row of ControlQuantityRows named `name`, or nullopt.
std::optional<QuantityRow> FindControlQuantity(std::string_view name);

/// The gains' field of a control.yaml row (internal units).
/// @throws std::invalid_argument for a row that is not a control.yaml quantity
double& ControlRef(ControllerGains& gains, const QuantityRow& row);
double ControlValue(const ControllerGains& gains, const QuantityRow& row);

/// The numbers of control.yaml's optional `emergency:` section (core/faults.h EmergencyPlan),
/// `control.emergency.<key>`: trigger thresholds, the blow rate, the drop weight's mass.
/// Logic thresholds, not fitted: not in ControlQuantityRows, so identify/ does not offer them.
const std::vector<QuantityRow>& EmergencyQuantityRows();

/// The plan's field of an EmergencyQuantityRows row (internal units).
/// @throws std::invalid_argument for another row
double& EmergencyRef(EmergencyPlan& plan, const QuantityRow& row);

/// The instruments' error figures of the optional sensors.yaml (core/sensors.h SensorSpec),
/// `sensors.<instrument>.<key>`: depth, attitude (and heading), dvl, speed_log, beacon, gps.
/// Datasheet figures, not fitted: not in QuantityRows.
const std::vector<QuantityRow>& SensorQuantityRows();

/// The spec's field of a SensorQuantityRows row (internal units).
/// @throws std::invalid_argument for another row
double& SensorRef(SensorSpec& spec, const QuantityRow& row);

/// The value of `row` in file units.
inline double FileValue(const Vehicle& vehicle, const QuantityRow& row) {
  return QuantityRef(vehicle, row) * row.file_factor;
}

}  // namespace simauv
