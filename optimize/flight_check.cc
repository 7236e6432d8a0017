// Flying a schedule through the 6-DOF model: open loop (pilot rpm) and closed loop (the control computer).
#include "optimize/flight_check.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/flight_check.h"
#include "core/trim.h"
#include "core/units.h"
#include "optimize/planning_problem.h"

namespace simauv::optimize {

namespace {

// Current at route distance s from the schedule's rows (linear within a segment).
void CurrentAtDistance(const std::vector<ScheduleNode>& rows, double s, double* along, double* cross) {
  auto it = std::upper_bound(
      rows.begin(), rows.end(), s, [](double d, const ScheduleNode& n) { return d < n.distance_m; });
  if (it == rows.begin()) {
    *along = rows.front().current_along_mps, *cross = rows.front().current_cross_mps;
    return;
  }
  if (it == rows.end()) {
    *along = rows.back().current_along_mps, *cross = rows.back().current_cross_mps;
    return;
  }
  const ScheduleNode& a = *(it - 1);
  const ScheduleNode& b = *it;
  if (a.segment != b.segment || !(b.distance_m > a.distance_m)) {
    *along = b.current_along_mps, *cross = b.current_cross_mps;
    return;
  }
  const double u = (s - a.distance_m) / (b.distance_m - a.distance_m);
  *along = a.current_along_mps + u * (b.current_along_mps - a.current_along_mps);
  *cross = a.current_cross_mps + u * (b.current_cross_mps - a.current_cross_mps);
}

// The schedule's current as the flier's TrackCurrent (ground distance from the schedule's start).
TrackCurrent ScheduleCurrent(const std::vector<ScheduleNode>& rows) {
  return [&rows](double s, double* along, double* cross) {
    CurrentAtDistance(rows, rows.front().distance_m + s, along, cross);
  };
}

// Tank fills that offset `payload_kg` (beyond the vehicle's own payload) in mass and in
// fore-aft moment about the body origin, clamped to the tanks' capacities.
void CompensatingFills(const Vehicle& v, double payload_kg, double* fore_kg, double* aft_kg) {
  const TankT& f = v.mass.fore;
  const TankT& a = v.mass.aft;
  const double dm = payload_kg - v.mass.payload_kg;
  const double xf = f.position_m.x(), xa = a.position_m.x(), xp = v.mass.payload_position_m.x();
  *fore_kg = f.initial_fill_kg;
  *aft_kg = a.initial_fill_kg;
  if (std::abs(xf - xa) < 1e-9) return;
  *fore_kg = std::clamp(f.initial_fill_kg - dm * (xp - xa) / (xf - xa), 0.0, f.capacity_kg);
  *aft_kg = std::clamp(a.initial_fill_kg - dm * (xf - xp) / (xf - xa), 0.0, a.capacity_kg);
}

// The flown samples against the schedule: effective energy along them to the point where the
// ground distance reaches the schedule's end; fills the simulated figures and the errors of fc.
void CompareAlongRoute(const std::vector<ScheduleNode>& rows, const DischargeModel& battery,
    const std::vector<FlightSample>& flown, const FlightCheckOptions& options, FlightCheck* fc) {
  const double route_m = rows.back().distance_m - rows.front().distance_m;
  double e_eff = 0;
  for (std::size_t i = 0; i < flown.size(); ++i) {
    fc->max_pitch_deg = std::max(fc->max_pitch_deg, std::abs(flown[i].pitch_rad) * kDegPerRad);
    fc->depth_error_m =
        std::max(fc->depth_error_m, std::abs(flown[i].depth_m - flown[i].planned_depth_m));
    if (i == 0) continue;
    const FlightSample& p = flown[i - 1];
    const FlightSample& q = flown[i];
    const double dt = q.t_s - p.t_s;
    const double ds = q.ground_m - p.ground_m;
    const double de = 0.5 * (battery.Drain(p.power_W) + battery.Drain(q.power_W)) * dt;
    if (q.ground_m >= route_m && ds > 0) {
      const double f = (route_m - p.ground_m) / ds;
      fc->simulated_duration_s = p.t_s + f * dt;
      fc->simulated_energy_J = e_eff + f * de;
      fc->simulated_electrical_J = p.electrical_J + f * (q.electrical_J - p.electrical_J);
      fc->ok = true;
      break;
    }
    e_eff += de;
  }
  if (!fc->ok) {
    const double covered_m = flown.empty() ? 0.0 : flown.back().ground_m;
    fc->message = "the simulated vehicle did not reach the end of the route within " +
                  std::to_string(options.time_margin) + " times the planned time (it covered " +
                  std::to_string(covered_m / 1000) + " km)";
    return;
  }
  fc->energy_error = fc->simulated_energy_J / fc->predicted_energy_J - 1;
  fc->duration_error = fc->simulated_duration_s / fc->predicted_duration_s - 1;
}

// The segments in order, each with its rows [begin, end].
struct Span {
  std::size_t begin, end;
};

std::vector<Span> Spans(const std::vector<ScheduleNode>& rows) {
  std::vector<Span> spans;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (spans.empty() || rows[i].segment != rows[spans.back().begin].segment) spans.push_back({i, i});
    spans.back().end = i;
  }
  return spans;
}

// The span's intervals between nodes, a Hermite-Simpson midpoint taken with its neighbours:
// each interval's start row, its start time from the span's start, and the mean of `field`
// over it (Simpson-weighted over a midpoint).
struct SpanInterval {
  std::size_t row;
  double t_s, mean;
};

std::vector<SpanInterval> IntervalMeans(
    const std::vector<ScheduleNode>& rows, const Span& span, double ScheduleNode::*field) {
  std::vector<SpanInterval> out;
  for (std::size_t i = span.begin; i < span.end;) {
    const bool mid = rows[i + 1].midpoint && i + 2 <= span.end;
    const std::size_t j = mid ? i + 2 : i + 1;
    const double mean = mid ? (rows[i].*field + 4 * (rows[i + 1].*field) + rows[j].*field) / 6
                            : 0.5 * (rows[i].*field + rows[j].*field);
    out.push_back({i, rows[i].time_s - rows[span.begin].time_s, mean});
    i = j;
  }
  return out;
}

// How long to fly span k: its planned time; the last span up to the margin on the whole plan,
// so that a slower vehicle still reaches the end.
double SpanDuration(const std::vector<ScheduleNode>& rows, const std::vector<Span>& spans, std::size_t k,
    const FlightCheck& fc, const FlightCheckOptions& options, double t_offset) {
  const double span_s = rows[spans[k].end].time_s - rows[spans[k].begin].time_s;
  if (k + 1 < spans.size()) return span_s;
  return std::max(span_s, fc.predicted_duration_s * options.time_margin - t_offset);
}

// The predicted figures over the whole schedule.
void Predicted(const std::vector<ScheduleNode>& rows, FlightCheck* fc) {
  const ScheduleNode& first = rows.front();
  const ScheduleNode& last = rows.back();
  fc->distance_m = last.distance_m - first.distance_m;
  fc->predicted_energy_J = last.energy_J - first.energy_J;
  fc->predicted_electrical_J = last.electrical_energy_J - first.electrical_energy_J;
  fc->predicted_duration_s = last.time_s - first.time_s;
}

}  // namespace

bool FlightCheckOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* t) {
    if (why) *why = t;
    return false;
  };
  if (!(output_interval_s > 0)) return fail("flight check: output interval must be > 0");
  if (!(time_margin >= 1)) return fail("flight check: time margin must be >= 1");
  if (control_mode < 0 || control_mode >= kNumControlModes)
    return fail("flight check: control mode 0, 1 or 2");
  return integrator.IsValid(why);
}

FlightCheck FlyScheduleOpenLoop(const Vehicle& vehicle, const Environment& env_in,
    const DischargeModel& battery, const Schedule& schedule, const FlightCheckOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument(why);
  const std::vector<ScheduleNode>& rows = schedule.nodes;
  if (rows.size() < 2) throw std::invalid_argument("flight check: the schedule has no rows");
  const auto wall0 = std::chrono::steady_clock::now();
  FlightCheck fc;
  fc.method =
      std::string("open-loop pilot: rpm against time from SolveTrim, planes re-trimmed per segment") +
      (options.compensate_payload ? ", ballast offsetting the payload" : "");
  Predicted(rows, &fc);
  // A uniform current only carries the vehicle along (core/dynamics.h), so the through-water
  // motion is simulated in still water and the ground distance integrated afterwards.
  Environment env = env_in;
  env.current_N_mps.setZero();

  const std::vector<Span> spans = Spans(rows);
  std::vector<FlightSample> flown;
  StateVector<double> x;
  double t_offset = 0;
  for (std::size_t k = 0; k < spans.size(); ++k) {
    const Span& sp = spans[k];
    const ScheduleNode& a = rows[sp.begin];
    // The pilot's trim for this segment: its mean speed, payload and depth.
    double num = 0, den = 0;
    for (std::size_t i = sp.begin; i < sp.end; ++i) {
      const double ds = rows[i + 1].distance_m - rows[i].distance_m;
      num += 0.5 * (rows[i].stw_mps + rows[i + 1].stw_mps) * ds;
      den += ds;
    }
    const double v_mean = den > 0 ? num / den : a.stw_mps;
    Vehicle veh = vehicle;
    veh.power.hotel_W = a.hotel_W;
    TrimOptions to;
    to.stw_mps = std::clamp(v_mean, 0.06, 19.9);
    to.depth_m = a.depth_m;
    to.control_mode = options.control_mode;
    to.payload_kg = a.payload_kg;
    if (options.compensate_payload)
      CompensatingFills(vehicle, a.payload_kg, &to.fore_fill_kg, &to.aft_fill_kg);
    const TrimResult trim = SolveTrim(veh, env, to);
    if (!trim.converged) {
      fc.message = "trim at " + std::to_string(v_mean) + " m/s did not converge: " + trim.message;
      return fc;
    }
    if (k == 0) {
      x = trim.state;
      x(StateIndex::kEnergy) = 0.0;
    }
    // The pilot schedule: each interval between nodes at its mean rpm (Simpson-weighted
    // over a Hermite-Simpson midpoint).
    PilotSchedule pilot;
    for (const SpanInterval& iv : IntervalMeans(rows, sp, &ScheduleNode::rpm)) {
      if (!pilot.t_s.empty() && !(iv.t_s > pilot.t_s.back())) continue;
      ActuatorCommand cmd = trim.command;
      cmd.rpm = iv.mean;
      cmd.payload_kg = a.payload_kg;
      if (options.compensate_payload) {
        cmd.fore_fill_kg = to.fore_fill_kg;
        cmd.aft_fill_kg = to.aft_fill_kg;
      }
      pilot.t_s.push_back(iv.t_s);
      pilot.command.push_back(cmd);
    }
    if (pilot.t_s.empty()) continue;
    const double duration = SpanDuration(rows, spans, k, fc, options, t_offset);
    if (!(duration > 0)) continue;
    const SimulationResult sim = SimulatePilot(
        veh, env, x, pilot, duration, std::min(options.output_interval_s, duration), options.integrator);
    fc.integrator_steps += sim.stats.steps;
    if (!sim.ok) {
      fc.message = "the simulation failed in segment " + std::to_string(a.segment) + ": " + sim.message;
      return fc;
    }
    for (std::size_t i = 0; i < sim.samples.size(); ++i) {
      const Sample& smp = sim.samples[i];
      if (!flown.empty() && i == 0) continue;  // the previous span's last sample
      flown.push_back(SampleOf(t_offset + smp.t_s, smp.x, smp.out.electrical_power_W, a.depth_m));
    }
    x = sim.samples.back().x;
    if (options.progress && rows.back().time_s > rows.front().time_s)
      options.progress(
          std::min(1.0, (t_offset + duration) / (rows.back().time_s - rows.front().time_s)));
    t_offset += duration;
  }

  IntegrateGroundDistance(ScheduleCurrent(rows), 1, &flown);
  CompareAlongRoute(rows, battery, flown, options, &fc);
  fc.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return fc;
}

FlightCheck FlyScheduleWithController(const Vehicle& vehicle, const ControllerGains& gains,
    const Environment& env_in, const DischargeModel& battery, const Schedule& schedule,
    const FlightCheckOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument(why);
  if (!gains.IsValid(&why)) throw std::invalid_argument("flight check: controller gains: " + why);
  const std::vector<ScheduleNode>& rows = schedule.nodes;
  if (rows.size() < 2) throw std::invalid_argument("flight check: the schedule has no rows");
  const auto wall0 = std::chrono::steady_clock::now();
  FlightCheck fc;
  fc.method = fmt::format(
      "closed loop: the vehicle's control computer at {:g} Hz holding the schedule's speed, "
      "depth and heading (pilot mode){}",
      gains.rate_hz, options.compensate_payload ? ", ballast offsetting the payload" : "");
  Predicted(rows, &fc);
  // Each segment a leg of core/flight_check.h's plan (flown in still water, the schedule's
  // currents added to the ground distance, as in the open-loop check).
  FlightPlan plan;
  plan.name = "schedule";
  plan.output_interval_s = options.output_interval_s;
  plan.current = ScheduleCurrent(rows);
  // The battery is the plan's (DischargeModel); the vehicle's own must not stop the flight.
  plan.battery_capacity_J = std::max(vehicle.power.battery_capacity_J, 1e3 * battery.capacity_J + 1e12);
  std::vector<int> leg_segment;
  double t_offset = 0;
  const std::vector<Span> spans = Spans(rows);
  for (std::size_t k = 0; k < spans.size(); ++k) {
    const ScheduleNode& a = rows[spans[k].begin];
    FlightLeg leg;
    leg.start_stw_mps = a.stw_mps;
    leg.heading_rad = a.heading_rad;
    leg.hotel_W = a.hotel_W;
    leg.payload_kg = a.payload_kg;
    leg.planned_depth_m = a.depth_m;
    if (options.compensate_payload)
      CompensatingFills(vehicle, a.payload_kg, &leg.fore_fill_kg, &leg.aft_fill_kg);
    // One speed set point per interval: its mean.
    for (const SpanInterval& iv : IntervalMeans(rows, spans[k], &ScheduleNode::stw_mps)) {
      if (!leg.steps.empty() && !(iv.t_s > leg.steps.back().t_s)) continue;
      leg.steps.push_back({leg.steps.empty() ? 0.0 : iv.t_s, iv.mean, rows[iv.row].depth_m});
    }
    if (leg.steps.empty()) continue;
    leg.duration_s = SpanDuration(rows, spans, k, fc, options, t_offset);
    if (!(leg.duration_s > 0)) continue;
    t_offset += leg.duration_s;
    plan.legs.push_back(leg);
    leg_segment.push_back(a.segment);
  }
  if (plan.legs.empty()) {
    fc.message = "the schedule has nothing to fly";
    return fc;
  }
  const Flight flight = FlyPlan(vehicle, gains, env_in, plan, options.integrator, options.progress);
  fc.integrator_steps = flight.stats.steps;
  if (!flight.ok) {
    fc.message = "the closed-loop flight failed in segment " +
                 std::to_string(leg_segment[flight.failed_leg]) + " (" + flight.stop_reason +
                 "): " + flight.message;
    return fc;
  }
  CompareAlongRoute(rows, battery, flight.samples, options, &fc);
  fc.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return fc;
}

}  // namespace simauv::optimize
