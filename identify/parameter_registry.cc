// The parameter registry: names -> what they change, their scales and units.
#include "identify/parameter_registry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/units.h"
#include "identify/trials_data.h"

namespace simauv::identify {
namespace {

// Typical sizes of the effect parameters: the solver variable s is one of these per unit.
// (Vehicle-file quantities take theirs from core/quantity_table.h.)
constexpr double kAngleScale = 1e-3;                          // rad, 0.057 deg
constexpr double kCurrentScale = 0.01;                        // m/s
constexpr double kCurrentRateScale = 0.01 / kSecondsPerHour;  // m/s per s: 0.01 m/s per hour
constexpr double kScaleFactorScale = 1e-3;                    // 0.1 % of a sensor scale factor

std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const bool same = std::tolower(a[i - 1]) == std::tolower(b[j - 1]);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// Planes selected by `sel`: an exact name, a name prefix, or "planes" for all.
std::vector<int> SelectPlanes(const std::string& sel, const Vehicle& v) {
  std::vector<int> out;
  for (std::size_t i = 0; i < v.planes.size(); ++i) {
    const std::string& n = v.planes[i].name;
    if (sel == "planes" || n == sel || n.rfind(sel, 0) == 0) out.push_back(static_cast<int>(i));
  }
  return out;
}

ParameterDef Make(const std::string& name, ParameterKind kind, double reference, double scale,
    double file_factor, std::string unit) {
  ParameterDef d;
  d.name = name;
  d.kind = kind;
  d.reference = reference;
  d.scale = scale;
  d.file_factor = file_factor;
  d.unit = std::move(unit);
  return d;
}

// A parameter of table row `row` (value, unit, scale and bounds from the row); `name` is
// the registry name (a plane group's name for a group of plane rows).
ParameterDef FromRow(
    const std::string& name, ParameterKind kind, const QuantityRow& row, const Vehicle& v) {
  const double value = QuantityRef(v, row);
  ParameterDef d = Make(name, kind, value, row.ScaleAt(value), row.file_factor, row.unit);
  d.quantity = row;
  d.lower = row.range.min / row.file_factor;
  d.upper = row.range.max / row.file_factor;
  d.quantities = {row.name};
  return d;
}

// A control.yaml parameter: value, unit, scale and bounds from the row, reference from the gains.
ParameterDef FromControlRow(const QuantityRow& row, const ControllerGains& gains) {
  const double value = ControlValue(gains, row);
  ParameterDef d =
      Make(row.name, ParameterKind::kControl, value, row.ScaleAt(value), row.file_factor, row.unit);
  d.quantity = row;
  d.lower = row.range.min / row.file_factor;
  d.upper = row.range.max / row.file_factor;
  d.quantities = {row.name};
  return d;
}

}  // namespace

double TowPointZ(const Vehicle& vehicle) {
  double dmax = 0;
  for (double d : vehicle.hull.station_diameter_m) dmax = std::max(dmax, d);
  return -0.5 * dmax;
}

std::vector<std::string> KnownParameterNames(const Vehicle& v) {
  std::vector<std::string> names;
  for (const QuantityRow& r : QuantityRows(v))
    if (r.file != "planes.yaml") names.push_back(r.name);
  for (const char* n : {"current_north_mps", "current_east_mps", "pitch_offset_deg", "roll_offset_deg",
           "heading_offset_deg", "net_weight_kg", "towed_drag_m2", "tide_north_mps", "tide_east_mps",
           "current_rate_north_mps_per_h", "current_rate_east_mps_per_h", "speed_log_scale",
           "depth_scale", "rpm_scale", "sternplane.offset_deg", "bowplane.offset_deg",
           "rudder.offset_deg"})
    names.emplace_back(n);
  std::vector<std::string> groups = {"planes"};
  for (const auto& p : v.planes) {
    groups.push_back(p.name);
    const std::string prefix = p.name.substr(0, p.name.find('_'));
    if (std::find(groups.begin(), groups.end(), prefix) == groups.end()) groups.push_back(prefix);
  }
  for (const auto& g : groups)
    for (const char* a : {".lift_slope", ".offset_deg", ".effectiveness"}) names.push_back(g + a);
  for (const QuantityRow& r : ControlQuantityRows()) names.push_back(r.name);
  return names;
}

ParameterDef ResolveParameter(const std::string& name, const Vehicle& v, const ControllerGains& gains) {
  if (const std::optional<QuantityRow> row = FindControlQuantity(name))
    return FromControlRow(*row, gains);
  return ResolveParameter(name, v);
}

ParameterDef ResolveParameter(const std::string& name, const Vehicle& v) {
  if (FindControlQuantity(name))
    throw std::invalid_argument("parameter '" + name +
                                "' is a control.yaml quantity: it is resolved against the controller "
                                "gains (ResolveParameter(name, vehicle, gains))");
  // Vehicle-file quantities (plane rows are addressed by group below).
  if (const std::optional<QuantityRow> row = FindQuantity(name, v); row && row->file != "planes.yaml")
    return FromRow(name, ParameterKind::kQuantity, *row, v);
  if (name == "net_weight_kg") {
    ParameterDef d = Make(name, ParameterKind::kNetWeight, 0, 1.0, 1, "kg");
    d.quantities = {"mass_kg"};
    return d;
  }
  if (name == "towed_drag_m2") {
    ParameterDef d = Make(name, ParameterKind::kTowedDrag, 0, 0.01, 1, "m^2");
    d.lower = 0.0;
    d.upper = 1e3;
    d.quantities = {"Xuu", "Mstar"};
    return d;
  }
  if (name == "pitch_offset_deg")
    return Make(name, ParameterKind::kPitchSensorOffset, 0, kAngleScale, kDegPerRad, "deg");
  if (name == "roll_offset_deg")
    return Make(name, ParameterKind::kRollSensorOffset, 0, kAngleScale, kDegPerRad, "deg");
  if (name == "heading_offset_deg")
    return Make(name, ParameterKind::kHeadingSensorOffset, 0, kAngleScale, kDegPerRad, "deg");
  if (name == "tide_north_mps" || name == "tide_east_mps") {
    // The tide's current at the logs' mid-time, one for every run (the per-run
    // current_*_mps are the "ocean current" candidate).
    return Make(name,
        name == "tide_north_mps" ? ParameterKind::kCurrentNorth : ParameterKind::kCurrentEast, 0,
        kCurrentScale, 1, "m/s");
  }
  if (name == "current_rate_north_mps_per_h" || name == "current_rate_east_mps_per_h") {
    ParameterDef d = Make(name,
        name == "current_rate_north_mps_per_h" ? ParameterKind::kCurrentRateNorth
                                               : ParameterKind::kCurrentRateEast,
        0, kCurrentRateScale, kSecondsPerHour, "m/s/h");
    return d;
  }
  if (name == "speed_log_scale" || name == "depth_scale" || name == "rpm_scale") {
    ParameterDef d = Make(name,
        name == "speed_log_scale" ? ParameterKind::kSpeedLogScale
        : name == "depth_scale"   ? ParameterKind::kDepthScale
                                  : ParameterKind::kRpmScale,
        1.0, kScaleFactorScale, 1, "");
    d.lower = 0.5;  // a sensor reading half or twice the truth is broken, not miscalibrated
    d.upper = 2.0;
    return d;
  }
  if (name == "current_north_mps" || name == "current_east_mps") {
    ParameterDef d = Make(name,
        name == "current_north_mps" ? ParameterKind::kCurrentNorth : ParameterKind::kCurrentEast, 0,
        kCurrentScale, 1, "m/s");
    d.per_run = true;
    return d;
  }
  // Virtual-command offsets: along the trials mode's mixing column (the first mode).
  for (int c = 0; c < kNumVirtualCommands; ++c) {
    static const char* kVirtual[kNumVirtualCommands] = {"rudder", "sternplane", "bowplane", "roll"};
    if (name == std::string(kVirtual[c]) + ".offset_deg") {
      ParameterDef d = Make(name, ParameterKind::kPlaneOffset, 0, kAngleScale, kDegPerRad, "deg");
      for (std::size_t i = 0; i < v.planes.size(); ++i) {
        const double w = v.mixing[0](static_cast<int>(i), c);
        if (w != 0) {
          d.planes.push_back(static_cast<int>(i));
          d.plane_weight.push_back(w);
          d.quantities.push_back(fmt::format("planes[{}].offset_deg", i));
        }
      }
      if (d.planes.empty())
        throw std::invalid_argument("parameter '" + name + "': no plane is mixed to that command");
      return d;
    }
  }
  const auto dot = name.rfind('.');
  if (dot != std::string::npos) {
    const std::string sel = name.substr(0, dot), attr = name.substr(dot + 1);
    const std::vector<int> planes = SelectPlanes(sel, v);
    if (!planes.empty() && (attr == "lift_slope" || attr == "offset_deg" || attr == "effectiveness")) {
      const PlaneT<double>& first = v.planes[planes[0]];
      const std::string key = attr == "lift_slope" ? "lift_slope_per_rad" : attr;
      const ParameterKind kind = attr == "lift_slope"   ? ParameterKind::kPlaneLiftSlope
                                 : attr == "offset_deg" ? ParameterKind::kPlaneOffset
                                                        : ParameterKind::kPlaneEffectiveness;
      ParameterDef d =
          FromRow(name, kind, *FindQuantity(fmt::format("planes[{}].{}", planes[0], key), v), v);
      d.quantities.clear();
      for (int i : planes) {
        d.quantities.push_back(fmt::format("planes[{}].{}", i, key));
        d.plane_weight.push_back(kind == ParameterKind::kPlaneOffset ? 1.0
                                 : kind == ParameterKind::kPlaneLiftSlope
                                     ? v.planes[i].lift_slope_per_rad / first.lift_slope_per_rad
                                     : v.planes[i].effectiveness / first.effectiveness);
      }
      d.planes = planes;
      return d;
    }
  }
  const std::vector<std::string> known = KnownParameterNames(v);
  std::string best;
  std::size_t best_d = 1000;
  for (const auto& k : known) {
    const std::size_t dd = EditDistance(name, k);
    if (dd < best_d) best_d = dd, best = k;
  }
  std::string msg = "unknown parameter '" + name + "'";
  if (best_d <= 3) msg += " (did you mean '" + best + "'?)";
  msg +=
      "; known: hull derivatives (Xuu, Zw, Mq, ...), crossflow_scale, pitch_ratio, wake_fraction, "
      "thrust_deduction, propeller_diameter_m, mass_kg, volume_m3, cg_x, cg_y, cg_z, cb_x, cb_y, cb_z, "
      "<planes>.lift_slope|offset_deg|effectiveness, sternplane.offset_deg, current_north_mps, "
      "current_east_mps, tide_north_mps, tide_east_mps, current_rate_north_mps_per_h, "
      "current_rate_east_mps_per_h, speed_log_scale, depth_scale, rpm_scale, pitch_offset_deg, "
      "roll_offset_deg, heading_offset_deg, net_weight_kg, "
      "towed_drag_m2, control.<control.yaml quantity> (control.pitch_correction_deg, "
      "control.speed.kp_rpm_per_mps, control.feedback.sternplane.pitch, ...)";
  throw std::invalid_argument(msg);
}

void ApplyControlParameters(
    const std::vector<ParameterDef>& defs, const double* s, int run, ControllerGains* gains) {
  for (std::size_t k = 0; k < defs.size(); ++k) {
    const ParameterDef& d = defs[k];
    if (d.kind != ParameterKind::kControl || (d.per_run && d.run != run)) continue;
    ControlRef(*gains, d.quantity) = d.reference + d.scale * s[k];
  }
}

ControllerGains GainsWithValues(
    const ControllerGains& gains, const std::vector<ParameterDef>& defs, const std::vector<double>& s) {
  ControllerGains out = gains;
  if (!defs.empty()) ApplyControlParameters(defs, s.data(), -1, &out);
  return out;
}

Vehicle VehicleWithValues(
    const Vehicle& vehicle, const std::vector<ParameterDef>& defs, const std::vector<double>& s) {
  std::vector<ParameterDef> own;
  std::vector<double> vals;
  for (std::size_t k = 0; k < defs.size(); ++k) {
    const ParameterKind kd = defs[k].kind;
    if (defs[k].per_run || kd == ParameterKind::kPitchSensorOffset ||
        kd == ParameterKind::kRollSensorOffset || kd == ParameterKind::kHeadingSensorOffset ||
        kd == ParameterKind::kCurrentNorth || kd == ParameterKind::kCurrentEast ||
        kd == ParameterKind::kCurrentRateNorth || kd == ParameterKind::kCurrentRateEast ||
        kd == ParameterKind::kSpeedLogScale || kd == ParameterKind::kDepthScale ||
        kd == ParameterKind::kRpmScale)
      continue;
    own.push_back(defs[k]);
    vals.push_back(s[k]);
  }
  Vehicle out = vehicle;
  Environment env;
  SensorOffsets<double> sensors;
  ApplyParameters<double>(own, vals.data(), -1, TowPointZ(vehicle), &out, &env, &sensors);
  return out;
}

}  // namespace simauv::identify
