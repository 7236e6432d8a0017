// The quick model of a cruise: steady power, range equations, the optimal speed.
#include "endurance/cruise.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace simauv::endurance {

namespace {

constexpr int kGridSpeeds = 64;
constexpr double kSpeedTolerance = 1e-7;  // m/s: the golden-section bracket
constexpr double kTopSpeedTolerance = 1e-6;

std::string Speed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f m/s", v);
  return buf;
}

}  // namespace

SteadyPerformanceOptions QuickModelOptions(
    QuickModel model, const ControllerGains& gains, const CaseBallast& ballast, double depth_m) {
  SteadyPerformanceOptions o;
  if (model == QuickModel::kTrim) {
    o.depth_m = depth_m;
    o.controller = &gains;
    o.payload_kg = ballast.payload_kg;
    o.fore_fill_kg = ballast.fore_fill_kg;
    o.aft_fill_kg = ballast.aft_fill_kg;
  }
  return o;
}

CruiseModel::CruiseModel(const Vehicle& vehicle, const Environment& env, QuickModel model,
    const ControllerGains& gains, const CaseBallast& ballast, double depth_m,
    const SteadyPerformance* table)
    : vehicle_(vehicle),
      env_(env),
      model_(model),
      options_(QuickModelOptions(model, gains, ballast, depth_m)) {
  if (model_ != QuickModel::kSteady) return;
  if (!table) owned_table_ = std::make_unique<SteadyPerformance>(vehicle_, env_, options_);
  table_ = table ? table : owned_table_.get();
}

CruiseModel::~CruiseModel() = default;

SteadyPerformancePoint CruiseModel::Performance(double stw_mps) const {
  if (!(stw_mps > 0.05)) {
    SteadyPerformancePoint p;
    p.stw_mps = stw_mps;
    p.message = "speed " + Speed(stw_mps) + " is below the 0.05 m/s the models accept";
    return p;
  }
  // Outside the table's range the point is the trim itself (the table interpolates it).
  if (table_ && table_->ok() && stw_mps >= table_->lower_mps() && stw_mps <= table_->upper_mps())
    return table_->At(stw_mps);
  return TrimmedPerformance(vehicle_, env_, options_, stw_mps);
}

CruisePoint CruiseModel::At(double stw_mps) const {
  const SteadyPerformancePoint s = Performance(stw_mps);
  CruisePoint p;
  p.stw_mps = stw_mps;
  p.ok = s.ok;
  p.message = s.message;
  if (!s.ok) return p;
  p.rpm = s.rpm();
  p.power_W = s.ElectricalPower(vehicle_, vehicle_.power.hotel_W);
  p.motor_torque_Nm = s.motor_torque_Nm;
  p.torque_available_Nm = s.torque_available_Nm;
  p.within_motor_limits = s.within_motor_limits;
  p.pitch_rad = s.pitch_rad;
  return p;
}

double CruiseModel::TopSpeed(double lo, double hi) const {
  return simauv::TopSpeed(
      vehicle_, [this](double v) { return Performance(v); }, lo, hi, 0.0,
      std::numeric_limits<double>::infinity(), kTopSpeedTolerance);
}

CruiseFigures EvaluateCruise(
    const CruisePoint& point, double current_mps, double usable_J, double route_m, double min_sog_mps) {
  CruiseFigures f;
  f.stw_mps = point.stw_mps;
  f.sog_mps = point.stw_mps + current_mps;
  f.rpm = point.rpm;
  f.power_W = point.power_W;
  if (!point.ok) {
    f.reason = point.message;
    return f;
  }
  if (!point.within_motor_limits) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "beyond the motor at %.3f m/s: %.2f N m needed, %.2f N m available",
        point.stw_mps, point.motor_torque_Nm, point.torque_available_Nm);
    f.reason = buf;
    return f;
  }
  if (!(f.sog_mps >= min_sog_mps)) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
        "cannot stem the current: %.3f m/s through the water in %.3f m/s gives %.3f m/s over ground",
        point.stw_mps, current_mps, f.sog_mps);
    f.reason = buf;
    return f;
  }
  if (!(point.power_W > 0)) {
    f.reason = "no power drawn: endurance is unbounded";
    return f;
  }
  f.feasible = true;
  f.endurance_s = usable_J / point.power_W;
  f.range_m = f.sog_mps * f.endurance_s;
  f.energy_per_m_J = point.power_W / f.sog_mps;
  f.route_energy_J = f.energy_per_m_J * route_m;
  f.margin_J = usable_J - f.route_energy_J;
  f.margin_fraction = usable_J > 0 ? f.margin_J / usable_J : -std::numeric_limits<double>::infinity();
  f.reaches_route = f.margin_J >= 0;
  return f;
}

OptimalSpeed OptimalCruiseSpeed(const CruiseModel& model, double current_mps, double stw_min_mps,
    double stw_max_mps, double min_sog_mps) {
  OptimalSpeed o;
  const double lo = std::max({stw_min_mps, -current_mps + min_sog_mps, 0.06});
  const double hi = model.TopSpeed(lo, stw_max_mps);
  o.lower_mps = lo;
  o.upper_mps = hi;
  if (!(hi >= lo)) {
    o.message = "no speed in [" + Speed(lo) + ", " + Speed(stw_max_mps) +
                "] is within the motor's torque and makes way over ground";
    return o;
  }
  // Energy per metre; +inf where the point fails (kept out of the minimum).
  auto e = [&](double v) {
    ++o.evaluations;
    const CruisePoint p = model.At(v);
    if (!p.ok || !(p.power_W > 0)) return std::numeric_limits<double>::infinity();
    return p.power_W / (v + current_mps);
  };
  std::vector<double> v(kGridSpeeds), f(kGridSpeeds);
  int best = 0;
  for (int i = 0; i < kGridSpeeds; ++i) {
    v[i] = lo + (hi - lo) * i / (kGridSpeeds - 1);
    f[i] = e(v[i]);
    if (f[i] < f[best]) best = i;
  }
  if (!std::isfinite(f[best])) {
    o.message = "the steady model failed at every speed in [" + Speed(lo) + ", " + Speed(hi) + "]";
    return o;
  }
  double a = v[std::max(0, best - 1)], b = v[std::min(kGridSpeeds - 1, best + 1)];
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a), fc = e(c), fd = e(d);
  while (b - a > kSpeedTolerance) {
    if (fc < fd) {
      b = d, d = c, fd = fc, c = b - g * (b - a), fc = e(c);
    } else {
      a = c, c = d, fc = fd, d = a + g * (b - a), fd = e(d);
    }
  }
  double vs = 0.5 * (a + b), fs = e(vs);
  // The bracket's ends can beat its midpoint only at an interval bound.
  if (f[0] < fs) vs = v[0], fs = f[0];
  if (f[kGridSpeeds - 1] < fs) vs = v[kGridSpeeds - 1], fs = f[kGridSpeeds - 1];
  o.ok = std::isfinite(fs);
  o.stw_mps = vs;
  o.energy_per_m_J = fs;
  o.at_bound = vs - lo < 10 * kSpeedTolerance || hi - vs < 10 * kSpeedTolerance;
  if (!o.ok) o.message = "the steady model failed near the optimum";
  return o;
}

double CubicLawOptimalSpeed(double hotel_at_battery_W, double k, double current_mps) {
  if (!(hotel_at_battery_W > 0) || !(k > 0))
    throw std::invalid_argument("CubicLawOptimalSpeed: the hotel power and k must be > 0");
  const double c = current_mps;
  auto g = [&](double v) { return 2 * k * v * v * v + 3 * k * c * v * v - hotel_at_battery_W; };
  double lo = std::max(0.0, -c), hi = std::max(lo, 0.0) + 1.0;
  while (g(hi) < 0) hi = lo + 2 * (hi - lo);
  // g(lo) < 0 at V = max(0, -c): 2k V^3 + 3k c V^2 = k V^2 (2V + 3c) <= 0 there for c < 0, 0 for c >= 0.
  while (hi - lo > 1e-12) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) < 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace simauv::endurance
