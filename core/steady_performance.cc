// Steady flight performance: points from trim, the tabulated spline, the top-speed search.
#include "core/steady_performance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/units.h"

namespace simauv {

namespace {

constexpr double kSlopeStep_mps = 1e-4;  // central differences of trims for the end slopes
constexpr double kTorqueSlack = 1e-9;    // relative: as core/trim.cc's motor_limited

std::string Speed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f m/s", v);
  return buf;
}

// Motor speed, available torque and the limit flag of a point with n_rps and motor torque.
void CompleteMotor(const PropulsionT<double>& p, SteadyPerformancePoint* s) {
  s->motor_speed_radps = 2.0 * M_PI * s->n_rps * p.gear_ratio;
  s->torque_available_Nm = MotorTorqueAvailable(p, s->motor_speed_radps);
  s->within_motor_limits = s->motor_torque_Nm <= s->torque_available_Nm * (1 + kTorqueSlack) &&
                           RpmFromRadps(s->motor_speed_radps) <= p.motor_speed_max_rpm;
}

}  // namespace

bool SteadyPerformanceOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(stw_min_mps > 0.05)) return fail("stw_min_mps must be > 0.05 m/s (trim's lower limit)");
  if (!(stw_max_mps > stw_min_mps && stw_max_mps < 20))
    return fail("stw_max_mps must be in (stw_min_mps, 20) m/s");
  if (!(step_mps > 0)) return fail("step_mps must be > 0");
  if (!(depth_m >= 0)) return fail("depth_m must be >= 0");
  if (control_mode < 0 || control_mode >= kNumControlModes)
    return fail("control_mode must be 0, 1 or 2");
  return true;
}

TrimOptions SteadyTrimOptions(const SteadyPerformanceOptions& options, double stw_mps) {
  TrimOptions o;
  o.stw_mps = stw_mps;
  o.depth_m = options.depth_m;
  o.control_mode = options.control_mode;
  o.payload_kg = options.payload_kg;
  o.fore_fill_kg = options.fore_fill_kg;
  o.aft_fill_kg = options.aft_fill_kg;
  o.controller = options.controller;
  return o;
}

SteadyPerformancePoint TrimmedPerformance(const Vehicle& vehicle, const Environment& env,
    const SteadyPerformanceOptions& options, double stw_mps) {
  SteadyPerformancePoint p;
  p.stw_mps = stw_mps;
  if (!(stw_mps > 0.05)) {
    p.message = "speed " + Speed(stw_mps) + " is below the 0.05 m/s the models accept";
    return p;
  }
  const TrimResult t = SolveTrim(vehicle, env, SteadyTrimOptions(options, stw_mps));
  if (!t.converged) {
    p.message = std::string(options.controller ? "the closed-loop" : "the") +
                " trim did not converge at " + Speed(stw_mps) + ": " + t.message;
    return p;
  }
  p.ok = true;
  p.n_rps = RpsFromRpm(t.rpm);
  // Trim's battery power holds the vehicle's hotel load; BatteryPower is linear in it.
  p.propulsion_power_W =
      t.electrical_power_W - vehicle.power.hotel_W / vehicle.power.distribution_efficiency;
  p.motor_torque_Nm = t.motor_torque_Nm;
  p.pitch_rad = t.pitch_rad;
  CompleteMotor(vehicle.propulsion, &p);
  p.within_motor_limits = !t.motor_limited;
  return p;
}

SteadyPerformance::SteadyPerformance(
    const Vehicle& vehicle, const Environment& env, const SteadyPerformanceOptions& options)
    : vehicle_(vehicle) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("steady performance: " + why);
  const int n = std::max(4,
      static_cast<int>(std::ceil((options.stw_max_mps - options.stw_min_mps) / options.step_mps)) + 1);
  x0_ = options.stw_min_mps;
  h_ = (options.stw_max_mps - options.stw_min_mps) / (n - 1);
  auto trim = [&](double v) {
    ++trims_;
    return TrimmedPerformance(vehicle, env, options, v);
  };
  // Low speeds where the planes cannot hold level flight raise the table's lower end; after
  // the first converged trim, a failure ends the table.
  std::vector<SteadyPerformancePoint> pts;
  const double grid0 = x0_;
  for (int i = 0; i < n; ++i) {
    SteadyPerformancePoint p = trim(grid0 + h_ * i);
    if (!p.ok) {
      message_ = p.message;
      if (pts.empty()) continue;
      break;
    }
    if (pts.empty()) x0_ = p.stw_mps;
    pts.push_back(p);
  }
  if (pts.size() < 4) {
    message_ =
        "fewer than four trimmed speeds from " + Speed(x0_) + (message_.empty() ? "" : ": " + message_);
    return;
  }
  const int m = static_cast<int>(pts.size());
  const double v1 = x0_ + h_ * (m - 1);
  // End slopes by central differences of direct trims (a clamped spline keeps O(h^4) there).
  SteadyPerformancePoint lo_m = trim(x0_ - kSlopeStep_mps), lo_p = trim(x0_ + kSlopeStep_mps);
  SteadyPerformancePoint hi_m = trim(v1 - kSlopeStep_mps), hi_p = trim(v1 + kSlopeStep_mps);
  if (!(lo_m.ok && lo_p.ok && hi_m.ok && hi_p.ok)) {
    message_ = "the trims for the table's end slopes did not converge";
    return;
  }
  auto fill = [&](Spline* s, auto get) {
    s->y.resize(m);
    for (int i = 0; i < m; ++i) s->y[i] = get(pts[i]);
    Fit(s, h_, (get(lo_p) - get(lo_m)) / (2 * kSlopeStep_mps),
        (get(hi_p) - get(hi_m)) / (2 * kSlopeStep_mps));
  };
  fill(&power_, [](const SteadyPerformancePoint& p) { return p.propulsion_power_W; });
  fill(&n_, [](const SteadyPerformancePoint& p) { return p.n_rps; });
  fill(&torque_, [](const SteadyPerformancePoint& p) { return p.motor_torque_Nm; });
  fill(&pitch_, [](const SteadyPerformancePoint& p) { return p.pitch_rad; });
  ok_ = true;
}

// Clamped cubic spline on a uniform grid: second derivatives M from the tridiagonal system
// (Thomas algorithm), then each interval's polynomial coefficients.
void SteadyPerformance::Fit(Spline* s, double h, double slope0, double slope1) {
  const int n = static_cast<int>(s->y.size());
  const std::vector<double>& y = s->y;
  std::vector<double> a(n, h), b(n, 4 * h), c(n, h), r(n), M(n);
  b[0] = b[n - 1] = 2 * h;
  r[0] = 6 * ((y[1] - y[0]) / h - slope0);
  r[n - 1] = 6 * (slope1 - (y[n - 1] - y[n - 2]) / h);
  for (int i = 1; i + 1 < n; ++i) r[i] = 6 * (y[i + 1] - 2 * y[i] + y[i - 1]) / h;
  for (int i = 1; i < n; ++i) {
    const double w = a[i] / b[i - 1];
    b[i] -= w * c[i - 1];
    r[i] -= w * r[i - 1];
  }
  M[n - 1] = r[n - 1] / b[n - 1];
  for (int i = n - 2; i >= 0; --i) M[i] = (r[i] - c[i] * M[i + 1]) / b[i];
  s->b.assign(n - 1, 0);
  s->c.assign(n - 1, 0);
  s->d.assign(n - 1, 0);
  for (int k = 0; k + 1 < n; ++k) {
    s->b[k] = (y[k + 1] - y[k]) / h - h * (2 * M[k] + M[k + 1]) / 6;
    s->c[k] = M[k] / 2;
    s->d[k] = (M[k + 1] - M[k]) / (6 * h);
  }
}

int SteadyPerformance::Interval(double stw_mps) const {
  const int k = static_cast<int>(std::floor((stw_mps - x0_) / h_));
  return std::clamp(k, 0, nodes() - 2);
}

SteadyPerformancePoint SteadyPerformance::At(double stw_mps) const {
  SteadyPerformancePoint p;
  p.stw_mps = stw_mps;
  if (!ok_) {
    p.message = message_;
    return p;
  }
  if (!(stw_mps >= lower_mps() - 1e-12 && stw_mps <= upper_mps() + 1e-12)) {
    p.message = "speed " + Speed(stw_mps) + " is outside the trimmed table [" + Speed(lower_mps()) +
                ", " + Speed(upper_mps()) + "]";
    return p;
  }
  const int k = Interval(stw_mps);
  const double t = stw_mps - (x0_ + h_ * k);
  p.ok = true;
  p.n_rps = Cubic(n_, k, t);
  p.propulsion_power_W = Cubic(power_, k, t);
  p.dpower_dstw = power_.b[k] + t * (2 * power_.c[k] + 3 * t * power_.d[k]);
  p.motor_torque_Nm = Cubic(torque_, k, t);
  p.pitch_rad = Cubic(pitch_, k, t);
  CompleteMotor(vehicle_.propulsion, &p);
  return p;
}

bool WithinLimits(const Vehicle& vehicle, const SteadyPerformancePoint& point, double hotel_W,
    double power_ceiling_W) {
  return point.ok && point.within_motor_limits &&
         point.ElectricalPower(vehicle, hotel_W) <= power_ceiling_W;
}

double TopSpeed(const Vehicle& vehicle, const std::function<SteadyPerformancePoint(double)>& at,
    double lo, double hi, double hotel_W, double power_ceiling_W, double tolerance_mps) {
  auto fits = [&](double v) { return WithinLimits(vehicle, at(v), hotel_W, power_ceiling_W); };
  if (!fits(lo)) return lo - 1.0;
  if (fits(hi)) return hi;
  while (hi - lo > tolerance_mps) {
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace simauv
