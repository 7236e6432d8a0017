// The quantity table: one row per named vehicle quantity (docs/vehicle_format.md).
#include "core/quantity_table.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/hull_coefficients.h"
#include "core/units.h"

namespace simauv {
namespace {
constexpr double kLengthScale = 1e-3;  // 1 mm of cg or cb shift
constexpr double kAngleScale = 1e-3;   // rad, 0.057 deg
using F = QuantityField;

QuantityRow Row(std::string name, std::string file, std::string key, std::string unit,
    double file_factor, Interval range, double scale, F field, int index = -1, std::string why = "") {
  QuantityRow r;
  r.name = std::move(name);
  r.file = std::move(file);
  r.key = std::move(key);
  r.unit = std::move(unit);
  r.file_factor = file_factor;
  r.range = range;
  r.why = std::move(why);
  r.scale = scale;
  r.field = field;
  r.index = index;
  r.vector_component = field == F::kCg || field == F::kCb;
  return r;
}

QuantityRow Relative(QuantityRow r, double relative_scale) {
  r.relative_scale = relative_scale;
  return r;
}

// Adding a refittable quantity is one row here.
std::vector<QuantityRow> MakeTable() {
  const Interval any = Interval::Any(), positive = Interval::Positive();
  const std::string B = "Wageningen B-series range";
  return {
      // name                  file                 key                                 unit    factor  range
      Relative(
          Row("derivatives.*", "hydrodynamics.yaml", "derivatives.*", "", 1, any, 1e-4, F::kHullPrime),
          0.05),
      Row("crossflow_scale", "hydrodynamics.yaml", "crossflow_scale", "", 1, positive, 0.01,
          F::kCrossflowScale),
      Relative(Row("friction_area_m2", "hydrodynamics.yaml", "friction_area_m2", "m^2", 1,
                   Interval::NonNegative(), 0.1, F::kFrictionArea, -1,
                   "form factor x wetted area of the ITTC-57 friction drag; 0 turns it off"),
          0.01),
      Row("pitch_ratio", "propulsion.yaml", "propeller.pitch_ratio", "", 1, Interval::Closed(0.5, 1.4),
          0.01, F::kPitchRatio, -1, B),
      Row("propeller_diameter_m", "propulsion.yaml", "propeller.diameter_m", "m", 1, positive, 0.005,
          F::kPropellerDiameter),
      Row("wake_fraction", "propulsion.yaml", "hull_interaction.wake_fraction", "", 1,
          Interval::ClosedOpen(0, 1), 0.01, F::kWakeFraction),
      Row("thrust_deduction", "propulsion.yaml", "hull_interaction.thrust_deduction", "", 1,
          Interval::ClosedOpen(0, 1), 0.01, F::kThrustDeduction),
      Row("mass_kg", "mass.yaml", "mass_kg", "kg", 1, positive, 1.0, F::kMass),
      Row("volume_m3", "mass.yaml", "volume_m3", "m^3", 1, positive, 1e-3, F::kVolume),
      Row("cg_x", "mass.yaml", "cg_m", "m", 1, any, kLengthScale, F::kCg, 0),
      Row("cg_y", "mass.yaml", "cg_m", "m", 1, any, kLengthScale, F::kCg, 1),
      Row("cg_z", "mass.yaml", "cg_m", "m", 1, any, kLengthScale, F::kCg, 2),
      Row("cb_x", "mass.yaml", "cb_m", "m", 1, any, kLengthScale, F::kCb, 0),
      Row("cb_y", "mass.yaml", "cb_m", "m", 1, any, kLengthScale, F::kCb, 1),
      Row("cb_z", "mass.yaml", "cb_m", "m", 1, any, kLengthScale, F::kCb, 2),
      Relative(Row("planes[*].lift_slope_per_rad", "planes.yaml", "planes[*].lift_slope_per_rad",
                   "1/rad", 1, positive, 0, F::kPlaneLiftSlope),
          0.01),
      Row("planes[*].offset_deg", "planes.yaml", "planes[*].offset_deg", "deg", kDegPerRad,
          Interval::Closed(-90, 90), kAngleScale, F::kPlaneOffset),
      Row("planes[*].effectiveness", "planes.yaml", "planes[*].effectiveness", "", 1, positive, 0.01,
          F::kPlaneEffectiveness),
      // Trials effects (issue 11); absent from a file: 1, 1, 0 (the clean, rigid vehicle).
      Row("thrust_factor", "propulsion.yaml", "thrust_factor", "", 1, Interval::Closed(0.2, 2), 0.01,
          F::kThrustFactor, -1, "multiplier on the B-series thrust (fouling)"),
      Row("torque_factor", "propulsion.yaml", "torque_factor", "", 1, Interval::Closed(0.2, 2), 0.01,
          F::kTorqueFactor, -1, "multiplier on the B-series torque (fouling)"),
      Row("volume_loss_m3_per_m", "mass.yaml", "volume_loss_m3_per_m", "m^3/m", 1,
          Interval::Closed(-1e-3, 1e-3), 1e-6, F::kVolumeLoss, -1,
          "hull compression, displaced volume lost per metre of depth"),
  };
}

// The sign senses of core/controller.h on the loop each virtual command closes.
struct SignSense {
  int command, channel, sign;
  const char* why;
};
constexpr SignSense kSenses[] = {
    {kRudder, kYaw, +1,
        "a positive yaw error (heading to starboard of the set point) wants a positive rudder (turn to "
        "port)"},
    {kRudder, kYawRate, +1, "a positive yaw rate wants a positive rudder"},
    {kSternplane, kPitch, +1,
        "a positive pitch error (nose too high) wants a positive sternplane (nose-down moment)"},
    {kSternplane, kPitchRate, +1, "a positive pitch rate wants a positive sternplane"},
    {kBowplane, kDepth, +1, "a positive depth error (too deep) wants a positive bowplane (rising)"},
    {kBowplane, kDepthRate, +1, "a positive depth rate (sinking) wants a positive bowplane"},
    {kRollCommand, kRoll, -1, "a positive roll error (starboard down) wants a negative roll command"},
    {kRollCommand, kRollRate, -1, "a positive roll rate wants a negative roll command"},
};

bool IsRateChannel(int c) {
  return c == kYawRate || c == kPitchRate || c == kRollRate || c == kDepthRate;
}

// The unit of a gain entry: the virtual command (rad) per the channel's error; `integral`
// multiplies the error integrated over time.
std::string GainUnit(int channel, bool integral) {
  const bool depth = channel == kDepth || channel == kDepthRate;
  if (integral) {
    if (IsRateChannel(channel)) return depth ? "rad/m" : "rad/rad";
    return depth ? "rad/(m s)" : "rad/(rad s)";
  }
  if (IsRateChannel(channel)) return depth ? "rad/(m/s)" : "rad/(rad/s)";
  return depth ? "rad/m" : "rad/rad";
}

// One row per entry of [G], [I] and [F].  The sign senses bound [G] (P and D) and [I] (P).
void AddGainRows(std::vector<QuantityRow>* rows) {
  constexpr double kGainScale = 1e-3, kGainRelativeScale = 0.05;
  const struct {
    const char* matrix;
    F field;
  } matrices[] = {{"feedback", F::kFeedbackGain}, {"integral", F::kIntegralGain},
      {"feedforward", F::kFeedforwardGain}};
  for (const auto& m : matrices)
    for (int k = 0; k < kNumVirtualCommands; ++k)
      for (int c = 0; c < kNumChannels; ++c) {
        const std::string key = std::string(m.matrix) + "." + kVirtualCommandNames[k];
        Interval range = Interval::Any();
        std::string why;
        const bool signed_entry =
            m.field == F::kFeedbackGain || (m.field == F::kIntegralGain && !IsRateChannel(c));
        for (const SignSense& s : kSenses)
          if (signed_entry && s.command == k && s.channel == c) {
            range = s.sign > 0 ? Interval::NonNegative() : Interval::AtMost(0);
            why = std::string(s.why) + " (core/controller.h sign senses)";
          }
        QuantityRow r = Row("control." + key + "." + kControlChannelNames[c], "control.yaml", key,
            GainUnit(c, m.field == F::kIntegralGain), 1, range, kGainScale, m.field,
            k * kNumChannels + c, why);
        r.relative_scale = kGainRelativeScale;
        r.vector_component = true;
        rows->push_back(r);
      }
}

std::vector<QuantityRow> MakeControlScalars() {
  const Interval positive = Interval::Positive(), non_negative = Interval::NonNegative();
  const std::string file = "control.yaml";
  return {
      Row("control.rate_hz", file, "rate_hz", "Hz", 1, Interval::OpenClosed(0, 1000), 0.1,
          F::kControlRate, -1, "the control computer's update rate"),
      Row("control.pitch_correction_deg", file, "pitch_correction_deg", "deg", kDegPerRad,
          Interval::Closed(-10, 10), kAngleScale, F::kPitchCorrection),
      Row("control.virtual_limit_deg", file, "virtual_limit_deg", "deg", kDegPerRad,
          Interval::OpenClosed(0, 90), kAngleScale, F::kVirtualLimit),
      Row("control.integrator_limit", file, "integrator_limit", "", 1, positive, 0.1,
          F::kIntegratorLimit, -1, "rad s or m s of integrated error per channel"),
      Row("control.speed.kp_rpm_per_mps", file, "speed.kp_rpm_per_mps", "rpm/(m/s)", 1, non_negative, 1,
          F::kSpeedKp),
      Row("control.speed.ki_rpm_per_m", file, "speed.ki_rpm_per_m", "rpm/m", 1, non_negative, 0.1,
          F::kSpeedKi),
      Row("control.speed.kd_rpm_s_per_mps", file, "speed.kd_rpm_s_per_mps", "rpm s/(m/s)", 1,
          non_negative, 0.1, F::kSpeedKd),
      Row("control.speed.integrator_limit_m", file, "speed.integrator_limit_m", "m", 1, positive, 1,
          F::kSpeedIntegratorLimit),
      Row("control.set_point_limits.depth_rate_mps", file, "set_point_limits.depth_rate_mps", "m/s", 1,
          positive, 0.01, F::kDepthRateLimit),
      Row("control.set_point_limits.heading_rate_degps", file, "set_point_limits.heading_rate_degps",
          "deg/s", kDegPerRad, positive, kAngleScale, F::kHeadingRateLimit),
      Row("control.set_point_limits.speed_rate_mps2", file, "set_point_limits.speed_rate_mps2", "m/s^2",
          1, positive, 1e-3, F::kSpeedRateLimit),
  };
}

std::vector<QuantityRow> MakeControlTable() {
  std::vector<QuantityRow> rows = MakeControlScalars();
  AddGainRows(&rows);
  return rows;
}

// EmergencyRef's index of each row.
enum EmergencyField {
  kMaxDepth,
  kMaxPitch,
  kNoThrustTime,
  kNoThrustSpeed,
  kLeak,
  kBlowRate,
  kDropMass,
  kDropX
};

std::vector<QuantityRow> MakeEmergencyTable() {
  const std::string file = "control.yaml";
  const Interval positive = Interval::Positive(), non_negative = Interval::NonNegative();
  std::vector<QuantityRow> rows = {
      Row("control.emergency.max_depth_m", file, "emergency.max_depth_m", "m", 1,
          Interval::OpenClosed(0, 11000), 0.1, F::kEmergency, kMaxDepth,
          "the depth that starts the reaction"),
      Row("control.emergency.max_pitch_deg", file, "emergency.max_pitch_deg", "deg", kDegPerRad,
          Interval::OpenClosed(0, 90), kAngleScale, F::kEmergency, kMaxPitch,
          "the |pitch| that starts the reaction"),
      Row("control.emergency.no_thrust_s", file, "emergency.no_thrust_s", "s", 1, positive, 0.1,
          F::kEmergency, kNoThrustTime, "how long the speed may stay low with the screw turning"),
      Row("control.emergency.no_thrust_speed_mps", file, "emergency.no_thrust_speed_mps", "m/s", 1,
          Interval::Closed(0, 10), 0.01, F::kEmergency, kNoThrustSpeed,
          "the log speed counted as no thrust"),
      Row("control.emergency.leak_kg", file, "emergency.leak_kg", "kg", 1, positive, 0.1, F::kEmergency,
          kLeak, "the flooded mass the leak detector reports"),
      Row("control.emergency.blow_rate_kgps", file, "emergency.blow_rate_kgps", "kg/s", 1, non_negative,
          0.01, F::kEmergency, kBlowRate, "0: the pumps empty the tanks at their rate"),
      Row("control.emergency.drop_weight_kg", file, "emergency.drop_weight_kg", "kg", 1, positive, 0.1,
          F::kEmergency, kDropMass, "the drop weight carried in the hull's mass"),
  };
  for (int i = 0; i < 3; ++i) {
    QuantityRow r = Row(std::string("control.emergency.drop_weight_") + "xyz"[i] + "_m", file,
        "emergency.drop_weight_position_m", "m", 1, Interval::Any(), kLengthScale, F::kEmergency,
        kDropX + i, "the drop weight's body position");
    r.vector_component = true;
    rows.push_back(r);
  }
  return rows;
}

std::vector<QuantityRow> MakeSensorTable() {
  const std::string file = "sensors.yaml";
  const double deg = kDegPerRad, deg_per_h = kDegPerRad * 3600.0, deg_per_sqrt_h = kDegPerRad * 60.0;
  struct Spec {
    const char* key;
    const char* unit;
    double factor;
    double max;
    const char* why;
  };
  // In SensorRef's order.
  const Spec specs[] = {
      {"depth.noise_m", "m", 1, 10, "1-sigma per sample"},
      {"depth.bias_m", "m", 1, 50, "1-sigma of the run's constant offset"},
      {"depth.rate_noise_mps", "m/s", 1, 1, "1-sigma per sample of the INS's vertical velocity"},
      {"attitude.roll_pitch_noise_deg", "deg", deg, 10, "1-sigma per sample"},
      {"attitude.roll_pitch_bias_deg", "deg", deg, 10, "1-sigma of the run's constant offset"},
      {"attitude.rate_noise_degps", "deg/s", deg, 10, "1-sigma per sample of p, q, r"},
      {"attitude.heading_noise_deg", "deg", deg, 10, "1-sigma per sample"},
      {"attitude.heading_bias_deg", "deg", deg, 20, "1-sigma of the initial heading offset"},
      {"attitude.heading_drift_degph", "deg/h", deg_per_h, 100, "1-sigma of a constant drift rate"},
      {"attitude.heading_random_walk_deg_per_sqrt_h", "deg/sqrt(h)", deg_per_sqrt_h, 10,
          "angle random walk of the heading offset"},
      {"dvl.max_altitude_m", "m", 1, 6000, "bottom lock up to this height above the sea floor"},
      {"dvl.scale_error_pct", "%", 100, 10, "1-sigma of the scale factor error"},
      {"dvl.misalignment_deg", "deg", deg, 10, "1-sigma of the yaw misalignment to the body axes"},
      {"dvl.bottom_track_noise_mps", "m/s", 1, 1, "1-sigma per axis per sample"},
      {"dvl.water_track_noise_mps", "m/s", 1, 1, "1-sigma per axis per sample"},
      {"speed_log.noise_mps", "m/s", 1, 1, "1-sigma per sample"},
      {"speed_log.scale_error_pct", "%", 100, 20, "1-sigma of the scale factor error"},
      {"beacon.fix_noise_m", "m", 1, 1000, "1-sigma per axis of a fix"},
      {"beacon.fix_interval_s", "s", 1, 3600, "time between fixes within range"},
      {"gps.noise_m", "m", 1, 100, "1-sigma per axis of a fix"},
      {"gps.max_depth_m", "m", 1, 10, "the antenna is clear of the water above this depth"},
      {"gps.fix_interval_s", "s", 1, 3600, "time between fixes at the surface"},
  };
  std::vector<QuantityRow> rows;
  int i = 0;
  for (const Spec& q : specs) {
    const bool interval = std::string(q.key).find("interval") != std::string::npos;
    rows.push_back(Row(std::string("sensors.") + q.key, file, q.key, q.unit, q.factor,
        interval ? Interval::OpenClosed(0, q.max) : Interval::Closed(0, q.max), 1e-3, F::kSensor, i++,
        q.why));
  }
  return rows;
}

bool IsPattern(const QuantityRow& r) { return r.key.find('*') != std::string::npos; }

std::string Replace(std::string s, const std::string& with) {
  const auto at = s.find('*');
  return at == std::string::npos ? s : s.replace(at, 1, with);
}

}  // namespace

double QuantityRow::ScaleAt(double value) const {
  return std::max(scale, relative_scale * std::abs(value));
}

const std::vector<QuantityRow>& QuantityTable() {
  static const std::vector<QuantityRow> table = MakeTable();
  return table;
}

std::vector<QuantityRow> QuantityRows(const Vehicle& vehicle) {
  std::vector<QuantityRow> out;
  for (const QuantityRow& r : QuantityTable()) {
    if (!IsPattern(r)) {
      out.push_back(r);
    } else if (r.field == F::kHullPrime) {
      for (int i = 0; i < kNumHullTerms; ++i) {
        QuantityRow e = r;
        e.name = kHullTerms[i].name;
        e.key = Replace(r.key, e.name);
        e.index = i;
        out.push_back(e);
      }
    } else {
      for (std::size_t i = 0; i < vehicle.planes.size(); ++i) {
        QuantityRow e = r;
        e.name = Replace(r.name, std::to_string(i));
        e.key = Replace(r.key, std::to_string(i));
        e.index = static_cast<int>(i);
        out.push_back(e);
      }
    }
  }
  return out;
}

std::optional<QuantityRow> FindQuantity(std::string_view name, const Vehicle& vehicle) {
  for (QuantityRow& r : QuantityRows(vehicle))
    if (r.name == name) return r;
  return std::nullopt;
}

const QuantityRow& QuantityAt(std::string_view file, std::string_view key) {
  for (const QuantityRow& r : QuantityTable())
    if (r.file == file && r.key == key) return r;
  for (const QuantityRow& r : ControlQuantityRows())
    if (r.file == file && r.key == key) return r;
  for (const QuantityRow& r : EmergencyQuantityRows())
    if (r.file == file && r.key == key) return r;
  for (const QuantityRow& r : SensorQuantityRows())
    if (r.file == file && r.key == key) return r;
  throw std::logic_error(
      "core/quantity_table: no row for " + std::string(file) + " " + std::string(key));
}

const std::vector<QuantityRow>& ControlQuantityRows() {
  static const std::vector<QuantityRow> table = MakeControlTable();
  return table;
}

std::optional<QuantityRow> FindControlQuantity(std::string_view name) {
  for (const QuantityRow& r : ControlQuantityRows())
    if (r.name == name) return r;
  return std::nullopt;
}

double& ControlRef(ControllerGains& g, const QuantityRow& row) {
  switch (row.field) {
    case F::kControlRate:
      return g.rate_hz;
    case F::kPitchCorrection:
      return g.pitch_correction_rad;
    case F::kVirtualLimit:
      return g.virtual_limit_rad;
    case F::kIntegratorLimit:
      return g.integrator_limit;
    case F::kSpeedKp:
      return g.speed_kp_rpm_per_mps;
    case F::kSpeedKi:
      return g.speed_ki_rpm_per_m;
    case F::kSpeedKd:
      return g.speed_kd_rpm_s_per_mps;
    case F::kSpeedIntegratorLimit:
      return g.speed_integrator_limit_m;
    case F::kDepthRateLimit:
      return g.depth_rate_limit_mps;
    case F::kHeadingRateLimit:
      return g.heading_rate_limit_radps;
    case F::kSpeedRateLimit:
      return g.speed_rate_limit_mps2;
    case F::kFeedbackGain:
      return g.feedback(row.index / kNumChannels, row.index % kNumChannels);
    case F::kIntegralGain:
      return g.integral(row.index / kNumChannels, row.index % kNumChannels);
    case F::kFeedforwardGain:
      return g.feedforward(row.index / kNumChannels, row.index % kNumChannels);
    default:
      break;
  }
  throw std::invalid_argument("'" + row.name + "' is not a control.yaml quantity");
}

const std::vector<QuantityRow>& EmergencyQuantityRows() {
  static const std::vector<QuantityRow> table = MakeEmergencyTable();
  return table;
}

double& EmergencyRef(EmergencyPlan& p, const QuantityRow& row) {
  if (row.field == F::kEmergency) {
    switch (row.index) {
      case kMaxDepth:
        return p.max_depth_m;
      case kMaxPitch:
        return p.max_pitch_rad;
      case kNoThrustTime:
        return p.no_thrust_s;
      case kNoThrustSpeed:
        return p.no_thrust_speed_mps;
      case kLeak:
        return p.leak_kg;
      case kBlowRate:
        return p.blow_rate_kgps;
      case kDropMass:
        return p.drop_weight_kg;
      case kDropX:
      case kDropX + 1:
      case kDropX + 2:
        return p.drop_weight_position_m(row.index - kDropX);
      default:
        break;
    }
  }
  throw std::invalid_argument("'" + row.name + "' is not a control.yaml emergency quantity");
}

const std::vector<QuantityRow>& SensorQuantityRows() {
  static const std::vector<QuantityRow> table = MakeSensorTable();
  return table;
}

double& SensorRef(SensorSpec& s, const QuantityRow& row) {
  if (row.field == F::kSensor) {
    double* fields[] = {&s.depth_noise_m, &s.depth_bias_m, &s.depth_rate_noise_mps,
        &s.attitude_noise_rad, &s.attitude_bias_rad, &s.rate_noise_radps, &s.heading_noise_rad,
        &s.heading_bias_rad, &s.heading_drift_radps, &s.heading_random_walk_rad_per_sqrt_s,
        &s.dvl_max_altitude_m, &s.dvl_scale_error, &s.dvl_misalignment_rad, &s.dvl_noise_mps,
        &s.dvl_water_track_noise_mps, &s.stw_noise_mps, &s.stw_scale_error, &s.beacon_fix_noise_m,
        &s.beacon_fix_interval_s, &s.gps_noise_m, &s.gps_max_depth_m, &s.gps_fix_interval_s};
    if (row.index >= 0 && row.index < static_cast<int>(std::size(fields))) return *fields[row.index];
  }
  throw std::invalid_argument("'" + row.name + "' is not a sensors.yaml quantity");
}

double ControlValue(const ControllerGains& gains, const QuantityRow& row) {
  ControllerGains g = gains;
  return ControlRef(g, row);
}

}  // namespace simauv
