// The best single speed through the water for a whole plan.
#include "optimize/constant_speed.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace simauv::optimize {

namespace {

// 8-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kGaussX[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
    -0.1834346424956498, 0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
constexpr double kGaussW[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
    0.3626837833783620, 0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

double InverseGroundSpeed(const Segment& s, double V, double x) {
  double along = 0, cross = 0;
  s.CurrentAt(x, &along, &cross);
  const double w = GroundSpeed<double>(V, along, cross);
  return w > 0 ? 1.0 / w : kInf;
}

// Length x of segment s that takes time `dt` at V (the time is increasing in x).
double LengthForTime(const Segment& s, double V, double dt, double length_max) {
  if (s.ConstantCurrent()) return std::min(length_max, dt / InverseGroundSpeed(s, V, 0.0));
  double a = 0, b = length_max;
  for (int i = 0; i < 100 && b - a > 1e-9 * std::max(1.0, b); ++i) {
    const double m = 0.5 * (a + b);
    (SegmentTime(s, V, m) < dt ? a : b) = m;
  }
  return a;
}

}  // namespace

double SegmentTime(const Segment& s, double V, double length) {
  if (s.ConstantCurrent()) return length * InverseGroundSpeed(s, V, 0.0);
  // Piecewise linear current: integrate each piece of [0, length] separately.
  std::vector<double> cuts = {0.0};
  for (double x : s.current_x_m)
    if (x > 0 && x < length) cuts.push_back(x);
  cuts.push_back(length);
  double sum = 0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double a = cuts[k], b = cuts[k + 1], half = 0.5 * (b - a), mid = 0.5 * (a + b);
    for (int i = 0; i < 8; ++i)
      sum += half * kGaussW[i] * InverseGroundSpeed(s, V, mid + half * kGaussX[i]);
  }
  return sum;
}

void ConstantSpeedInterval(
    const PlanningProblem& plan, const SteadyModel& steady, double* lo, double* hi) {
  *lo = 0;
  *hi = kInf;
  for (const Segment& s : plan.segments) {
    *lo = std::max(*lo, plan.SegmentSpeedLowerBound(s));
    const double top =
        steady.TopSpeed(s.stw_min_mps, s.stw_max_mps, s.hotel_W, plan.battery.power_ceiling_W);
    *hi = std::min({*hi, s.stw_max_mps, top});
  }
}

ConstantSpeedRun RunAtConstantSpeed(const PlanningProblem& plan, const SteadyModel& steady, double V) {
  ConstantSpeedRun run;
  const SteadyPoint sp = steady.At(V);
  if (!sp.ok) {
    run.reason = "the steady balance failed";
    return run;
  }
  const Vehicle& v = steady.vehicle();
  double t = plan.start_time_s, e = 0, range = 0;
  bool spent = false;
  for (const Segment& s : plan.segments) {
    if (spent) break;
    const double drain = plan.battery.Drain(sp.ElectricalPower(v, s.hotel_W));
    double length = s.length_m;
    double dt = std::isfinite(length) ? SegmentTime(s, V, length) : kInf;
    if (plan.goal == Goal::kMaxRange && e + drain * dt > plan.battery.budget_J) {
      // The budget runs out here: fly as far as it lasts.
      dt = std::max(0.0, plan.battery.budget_J - e) / drain;
      length = LengthForTime(s, V, dt, std::isfinite(length) ? length : 1e12);
      dt = SegmentTime(s, V, length);
      spent = true;
    }
    t += dt;
    e += drain * dt;
    range += length;
    if (s.free) run.free_length_m = length;
    run.segment_end_time_s.push_back(t);
    const bool reached_end = !spent || !std::isfinite(s.length_m) || length >= s.length_m;
    if (s.ends_leg && reached_end && (t > s.arrive_by_s + 1e-9 || t < s.arrive_after_s - 1e-9)) {
      run.reason = "misses the arrival window of leg " + std::to_string(s.leg + 1);
      return run;
    }
  }
  run.range_m = range;
  run.energy_J = e;
  run.duration_s = t - plan.start_time_s;
  if (t > plan.time_limit_s + 1e-9) {
    run.reason = "exceeds the time limit";
    return run;
  }
  if (plan.energy_capped && plan.goal != Goal::kMaxRange && e > plan.battery.budget_J * (1 + 1e-12)) {
    run.reason = "needs more energy than the battery gives";
    return run;
  }
  run.feasible = true;
  return run;
}

ConstantSpeedPlan BestConstantSpeed(const PlanningProblem& plan, const SteadyModel& steady) {
  ConstantSpeedPlan best;
  double lo = 0, hi = 0;
  ConstantSpeedInterval(plan, steady, &lo, &hi);
  if (!(hi >= lo)) {
    best.message =
        "no single speed suits every segment (the bounds, currents and motor limits do not overlap)";
    return best;
  }
  // Smaller is better.
  auto cost = [&](double V, ConstantSpeedRun* out) {
    const ConstantSpeedRun r = RunAtConstantSpeed(plan, steady, V);
    if (out) *out = r;
    if (!r.feasible) return kInf;
    switch (plan.goal) {
      case Goal::kMaxRange:
        return -r.range_m;
      case Goal::kMinTime:
        return r.duration_s;
      case Goal::kMinEnergy:
        return r.energy_J;
    }
    return kInf;
  };
  constexpr int kGrid = 200;
  int best_i = -1;
  double best_f = kInf;
  std::string last_reason;
  for (int i = 0; i <= kGrid; ++i) {
    const double V = lo + (hi - lo) * i / kGrid;
    ConstantSpeedRun r;
    const double f = cost(V, &r);
    if (!r.feasible) last_reason = r.reason;
    if (f < best_f) best_f = f, best_i = i;
  }
  if (best_i < 0) {
    best.message = "no single speed in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                   "] m/s is feasible: it " + last_reason;
    return best;
  }
  // Golden section in the grid cell either side of the best point.
  const double step = (hi - lo) / kGrid;
  double a = std::max(lo, lo + (best_i - 1) * step), b = std::min(hi, lo + (best_i + 1) * step);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = cost(c, nullptr), fd = cost(d, nullptr);
  for (int it = 0; it < 200 && b - a > 1e-9; ++it) {
    if (fc <= fd) {
      b = d, d = c, fd = fc;
      c = b - g * (b - a);
      fc = cost(c, nullptr);
    } else {
      a = c, c = d, fc = fd;
      d = a + g * (b - a);
      fd = cost(d, nullptr);
    }
  }
  double V = fc <= fd ? c : d;
  if (std::min(fc, fd) > best_f) V = lo + best_i * step;
  ConstantSpeedRun r;
  cost(V, &r);
  best.feasible = r.feasible;
  best.stw_mps = V;
  best.range_m = r.range_m;
  best.energy_J = r.energy_J;
  best.duration_s = r.duration_s;
  best.rpm_first = steady.At(V).rpm();
  best.message = r.feasible ? "" : r.reason;
  return best;
}

}  // namespace simauv::optimize
