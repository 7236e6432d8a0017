// One closed-loop flier of a flight plan (core/flight_check.h).
#include "core/flight_check.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/mission.h"
#include "core/state.h"
#include "core/units.h"

namespace simauv {

namespace {

void AddStats(const IntegratorStats& a, IntegratorStats* sum) {
  sum->steps += a.steps;
  sum->rhs_evals += a.rhs_evals;
  sum->jacobian_evals += a.jacobian_evals;
  sum->nonlinear_iters += a.nonlinear_iters;
  sum->error_test_fails += a.error_test_fails;
  sum->convergence_fails += a.convergence_fails;
  sum->linear_setups += a.linear_setups;
  sum->last_step_s = a.last_step_s;
}

// The leg as a still-water pilot mission.
MissionSpec LegMission(
    const FlightPlan& plan, const FlightLeg& leg, const Environment& env, std::size_t k) {
  MissionSpec m;
  m.name = plan.name + ", leg " + std::to_string(k);
  m.environment = env;
  m.environment.current_N_mps.setZero();
  m.mode = NavigationMode::kPilot;
  m.start_depth_m = leg.planned_depth_m;
  m.start_heading_rad = leg.heading_rad;
  m.start_stw_mps = std::clamp(leg.start_stw_mps, 0.06, 19.9);
  for (const FlightStep& step : leg.steps) {
    TimedSetPoints ts;
    ts.t_s = step.t_s;
    ts.set_points.depth_m = step.depth_m;
    ts.set_points.heading_rad = leg.heading_rad;
    ts.set_points.speed_control = true;
    // Still water: the through-water speed that makes `w` over ground when crabbing.
    const double c = leg.current_along_mps, x = leg.current_cross_mps;
    // (The set point is over ground, and equal to the speed through the water in still water.)
    ts.set_points.sog_mps =
        step.sog_mps > 0 ? std::sqrt((step.sog_mps - c) * (step.sog_mps - c) + x * x) : step.stw_mps;
    m.schedule.push_back(ts);
  }
  if (leg.fore_fill_kg >= 0 || leg.aft_fill_kg >= 0) {
    BallastCommand b;
    b.fore_kg = leg.fore_fill_kg;
    b.aft_kg = leg.aft_fill_kg;
    m.ballast.push_back(b);
  }
  m.payload.initial_kg = leg.payload_kg;
  m.payload.rate_kg_per_m = 0;
  m.payload.compensate = false;
  m.output_interval_s = std::min(plan.output_interval_s, leg.duration_s);
  m.stop.max_time_s = leg.duration_s;
  m.stop.at_last_waypoint = false;
  m.stop.soc_reserve = 0.0;
  return m;
}

// The window: the first sample at or after settle_s, to the first that has covered window_m.
FlightWindow Measure(const std::vector<FlightSample>& s, double settle_s, double window_m) {
  FlightWindow w;
  std::size_t k0 = 0;
  while (k0 < s.size() && s[k0].t_s < settle_s - 1e-9) ++k0;
  if (k0 >= s.size()) {
    w.message = "before the settling time";
    return w;
  }
  std::size_t k1 = k0 + 1;
  while (k1 < s.size() && s[k1].ground_m - s[k0].ground_m < window_m) ++k1;
  if (k1 >= s.size()) {
    w.message = "before the measured length was flown";
    return w;
  }
  w.first = k0;
  w.last = k1;
  w.start_s = s[k0].t_s;
  w.end_s = s[k1].t_s;
  w.distance_m = s[k1].ground_m - s[k0].ground_m;
  w.energy_J = s[k1].electrical_J - s[k0].electrical_J;
  for (std::size_t k = k0; k <= k1; ++k) {
    w.mean_rpm += s[k].rpm;
    w.mean_pitch_rad += s[k].pitch_rad;
  }
  const double count = static_cast<double>(k1 - k0 + 1);
  w.mean_rpm /= count;
  w.mean_pitch_rad /= count;
  w.ok = true;
  return w;
}

}  // namespace

FlightSample SampleOf(double t_s, const StateVector<double>& x, double power_W, double planned_depth_m,
    double energy_offset_J) {
  using I = StateIndex;
  FlightSample s;
  s.t_s = t_s;
  s.stw_mps = Measure(x, Environment{}).stw_mps;  // still water: the horizontal speed
  s.power_W = power_W;
  s.electrical_J = energy_offset_J + x(I::kEnergy);
  s.rpm = RpmFromRps(x(I::kPropN));
  s.pitch_rad = EulerFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz))(1);
  s.depth_m = x(I::kDown);
  s.planned_depth_m = planned_depth_m;
  return s;
}

void IntegrateGroundDistance(
    const TrackCurrent& current, std::size_t from, std::vector<FlightSample>* samples) {
  std::vector<FlightSample>& s = *samples;
  for (std::size_t i = std::max<std::size_t>(from, 1); i < s.size(); ++i) {
    double along = 0, cross = 0;
    current(s[i - 1].ground_m, &along, &cross);
    auto w = [&](double u) {
      const double v = std::max(u, std::abs(cross));
      return along + std::sqrt(v * v - cross * cross);
    };
    s[i].ground_m =
        s[i - 1].ground_m + 0.5 * (w(s[i - 1].stw_mps) + w(s[i].stw_mps)) * (s[i].t_s - s[i - 1].t_s);
  }
}

bool FlightPlan::IsValid(std::string* why) const {
  auto fail = [&](const std::string& t) {
    if (why) *why = t;
    return false;
  };
  if (legs.empty()) return fail("the plan has no legs");
  if (!(output_interval_s > 0)) return fail("output interval must be > 0");
  if (!(settle_s >= 0)) return fail("settle time must be >= 0");
  for (std::size_t k = 0; k < legs.size(); ++k) {
    const FlightLeg& leg = legs[k];
    if (!(leg.duration_s > 0)) return fail("leg " + std::to_string(k) + ": duration must be > 0");
    if (leg.steps.empty() || leg.steps.front().t_s != 0)
      return fail("leg " + std::to_string(k) + ": the first speed step must be at t = 0");
  }
  return true;
}

Flight FlyPlan(const Vehicle& vehicle, const ControllerGains& gains, const Environment& env,
    const FlightPlan& plan, const IntegratorOptions& integrator,
    const std::function<void(double)>& progress) {
  std::string why;
  if (!plan.IsValid(&why)) throw std::invalid_argument("flight plan: " + why);
  if (!gains.IsValid(&why)) throw std::invalid_argument("flight plan: controller gains: " + why);
  Flight f;
  double t_offset = 0, e_offset = 0;
  double total_s = 0, done_s = 0;  // leg time, for `progress`
  for (const FlightLeg& leg : plan.legs) total_s += leg.duration_s;
  for (std::size_t k = 0; k < plan.legs.size(); ++k) {
    const FlightLeg& leg = plan.legs[k];
    std::function<void(double)> leg_progress;
    if (progress && total_s > 0)
      leg_progress = [&](double fraction) { progress((done_s + fraction * leg.duration_s) / total_s); };
    Vehicle veh = vehicle;
    if (leg.hotel_W >= 0) veh.power.hotel_W = leg.hotel_W;
    if (plan.battery_capacity_J > 0) veh.power.battery_capacity_J = plan.battery_capacity_J;
    const MissionResult run =
        RunMission(veh, gains, LegMission(plan, leg, env, k), integrator, leg_progress);
    done_s += leg.duration_s;
    AddStats(run.stats, &f.stats);
    f.wall_time_s += run.wall_time_s;
    f.stop_reason = run.stop_reason;
    if (!run.ok) {
      f.failed_leg = static_cast<int>(k);
      f.message = run.message;
      return f;
    }
    const std::size_t from = std::max<std::size_t>(f.samples.size(), 1);
    for (std::size_t i = 0; i < run.samples.size(); ++i) {
      if (!f.samples.empty() && i == 0) continue;  // the previous leg's last sample
      const MissionSample& m = run.samples[i];
      f.samples.push_back(
          SampleOf(t_offset + m.t_s, m.x, m.out.electrical_power_W, leg.planned_depth_m, e_offset));
    }
    const TrackCurrent uniform = [&leg](double, double* along, double* cross) {
      *along = leg.current_along_mps;
      *cross = leg.current_cross_mps;
    };
    IntegrateGroundDistance(plan.current ? plan.current : uniform, from, &f.samples);
    if (!f.samples.empty()) e_offset = f.samples.back().electrical_J;
    t_offset += leg.duration_s;
  }
  f.ok = true;
  if (plan.window_m > 0) f.window = Measure(f.samples, plan.settle_s, plan.window_m);
  return f;
}

}  // namespace simauv
