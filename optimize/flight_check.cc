// Flying a schedule through the 6-DOF model: the open-loop pilot check and the closed-loop hook.
#include "optimize/flight_check.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/trim.h"
#include "optimize/planning_problem.h"

namespace simauv::optimize {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// Current at route distance s from the schedule's rows (linear within a segment).
void CurrentAtDistance(const std::vector<ScheduleNode>& rows, double s, double* along, double* cross) {
  auto it = std::upper_bound(rows.begin(), rows.end(), s,
                             [](double d, const ScheduleNode& n) { return d < n.distance_m; });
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

}  // namespace

bool FlightCheckOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* t) {
    if (why) *why = t;
    return false;
  };
  if (!(output_interval_s > 0)) return fail("flight check: output interval must be > 0");
  if (!(time_margin >= 1)) return fail("flight check: time margin must be >= 1");
  if (control_mode < 0 || control_mode >= kNumControlModes) return fail("flight check: control mode 0, 1 or 2");
  return integrator.IsValid(why);
}

SpeedSetpoints SetpointsFromSchedule(const Schedule& schedule) {
  SpeedSetpoints sp;
  for (const ScheduleNode& n : schedule.nodes) {
    sp.distance_m.push_back(n.distance_m);
    sp.stw_mps.push_back(n.stw_mps);
    sp.rpm.push_back(n.rpm);
    sp.depth_m.push_back(n.depth_m);
    sp.heading_rad.push_back(n.heading_rad);
    sp.current_along_mps.push_back(n.current_along_mps);
    sp.current_cross_mps.push_back(n.current_cross_mps);
    sp.hotel_W.push_back(n.hotel_W);
    sp.payload_kg.push_back(n.payload_kg);
    sp.time_s.push_back(n.time_s);
  }
  return sp;
}

FlightCheck FlyScheduleOpenLoop(const Vehicle& vehicle, const Environment& env_in, const DischargeModel& battery,
                                const Schedule& schedule, const FlightCheckOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument(why);
  const std::vector<ScheduleNode>& rows = schedule.nodes;
  if (rows.size() < 2) throw std::invalid_argument("flight check: the schedule has no rows");
  const auto wall0 = std::chrono::steady_clock::now();
  FlightCheck fc;
  fc.method = std::string("open-loop pilot: rpm against time from SolveTrim, planes re-trimmed per segment") +
              (options.compensate_payload ? ", ballast offsetting the payload" : "");
  const ScheduleNode& first = rows.front();
  const ScheduleNode& last = rows.back();
  fc.distance_m = last.distance_m - first.distance_m;
  fc.predicted_energy_J = last.energy_J - first.energy_J;
  fc.predicted_electrical_J = last.electrical_energy_J - first.electrical_energy_J;
  fc.predicted_duration_s = last.time_s - first.time_s;
  // A uniform current only carries the vehicle along (core/dynamics.h), so the through-water
  // motion is simulated in still water and the ground distance integrated afterwards.
  Environment env = env_in;
  env.current_N_mps.setZero();

  // The segments in order, each with its rows.
  struct Span {
    std::size_t begin, end;  // rows [begin, end]
  };
  std::vector<Span> spans;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (spans.empty() || rows[i].segment != rows[spans.back().begin].segment) spans.push_back({i, i});
    spans.back().end = i;
  }

  // Samples over the whole flight: time from the start, surge speed, energies, power.
  std::vector<double> t_s, u_mps, e_elec, p_W, pitch, depth;
  StateVector<double> x;
  double t_offset = 0;
  for (std::size_t k = 0; k < spans.size(); ++k) {
    const Span& sp = spans[k];
    const ScheduleNode& a = rows[sp.begin];
    const ScheduleNode& b = rows[sp.end];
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
    to.speed_mps = std::clamp(v_mean, 0.06, 19.9);
    to.depth_m = a.depth_m;
    to.control_mode = options.control_mode;
    to.payload_kg = a.payload_kg;
    if (options.compensate_payload) CompensatingFills(vehicle, a.payload_kg, &to.fore_fill_kg, &to.aft_fill_kg);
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
    for (std::size_t i = sp.begin; i < sp.end;) {
      const bool mid = rows[i + 1].midpoint && i + 2 <= sp.end;
      const std::size_t j = mid ? i + 2 : i + 1;
      const double rpm = mid ? (rows[i].rpm + 4 * rows[i + 1].rpm + rows[j].rpm) / 6 : 0.5 * (rows[i].rpm + rows[j].rpm);
      const double t = rows[i].time_s - a.time_s;
      if (pilot.t_s.empty() || t > pilot.t_s.back()) {
        ActuatorCommand cmd = trim.command;
        cmd.rpm = rpm;
        cmd.payload_kg = a.payload_kg;
        if (options.compensate_payload) {
          cmd.fore_fill_kg = to.fore_fill_kg;
          cmd.aft_fill_kg = to.aft_fill_kg;
        }
        pilot.t_s.push_back(t);
        pilot.command.push_back(cmd);
      }
      i = j;
    }
    if (pilot.t_s.empty()) continue;
    const bool final_span = k + 1 == spans.size();
    const double span_s = b.time_s - a.time_s;
    const double duration = final_span ? std::max(span_s, fc.predicted_duration_s * options.time_margin - t_offset) : span_s;
    if (!(duration > 0)) continue;
    const SimulationResult sim =
        SimulatePilot(veh, env, x, pilot, duration, std::min(options.output_interval_s, duration), options.integrator);
    fc.integrator_steps += sim.stats.steps;
    if (!sim.ok) {
      fc.message = "the simulation failed in segment " + std::to_string(a.segment) + ": " + sim.message;
      return fc;
    }
    for (std::size_t i = 0; i < sim.samples.size(); ++i) {
      const Sample& smp = sim.samples[i];
      if (!t_s.empty() && i == 0) continue;  // the previous span's last sample
      t_s.push_back(t_offset + smp.t_s);
      u_mps.push_back(smp.x(StateIndex::kU));
      e_elec.push_back(smp.x(StateIndex::kEnergy));
      p_W.push_back(smp.out.electrical_power_W);
      const Eigen::Vector3d eul = EulerFromQuaternion(smp.x(StateIndex::kQw), smp.x(StateIndex::kQx),
                                                      smp.x(StateIndex::kQy), smp.x(StateIndex::kQz));
      pitch.push_back(eul(1));
      depth.push_back(smp.x(StateIndex::kDown));
    }
    x = sim.samples.back().x;
    t_offset += duration;
  }

  // Ground distance and effective energy along the samples, to the schedule's end.
  double s = first.distance_m, e_eff = 0;
  const double s_end = last.distance_m;
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    fc.max_pitch_deg = std::max(fc.max_pitch_deg, std::abs(pitch[i]) * kRadToDeg);
    fc.depth_change_m = std::max(fc.depth_change_m, std::abs(depth[i] - depth.front()));
    if (i == 0) continue;
    const double dt = t_s[i] - t_s[i - 1];
    double along = 0, cross = 0;
    CurrentAtDistance(rows, s, &along, &cross);
    const double w0 = GroundSpeed<double>(std::max(u_mps[i - 1], std::abs(cross)), along, cross);
    const double w1 = GroundSpeed<double>(std::max(u_mps[i], std::abs(cross)), along, cross);
    const double ds = 0.5 * (w0 + w1) * dt;
    const double de = 0.5 * (battery.Drain(p_W[i - 1]) + battery.Drain(p_W[i])) * dt;
    if (s + ds >= s_end && ds > 0) {
      const double f = (s_end - s) / ds;
      fc.simulated_duration_s = t_s[i - 1] + f * dt;
      fc.simulated_energy_J = e_eff + f * de;
      fc.simulated_electrical_J = e_elec[i - 1] + f * (e_elec[i] - e_elec[i - 1]);
      fc.ok = true;
      break;
    }
    s += ds;
    e_eff += de;
  }
  fc.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!fc.ok) {
    fc.message = "the simulated vehicle did not reach the end of the route within " +
                 std::to_string(options.time_margin) + " times the planned time (it covered " +
                 std::to_string((s - first.distance_m) / 1000) + " km)";
    return fc;
  }
  fc.energy_error = fc.simulated_energy_J / fc.predicted_energy_J - 1;
  fc.duration_error = fc.simulated_duration_s / fc.predicted_duration_s - 1;
  return fc;
}

FlightCheck FlyScheduleClosedLoop(const Vehicle& vehicle, const Schedule& schedule, const ClosedLoopFlier& flier) {
  if (schedule.nodes.size() < 2) throw std::invalid_argument("flight check: the schedule has no rows");
  FlightCheck fc = flier(vehicle, SetpointsFromSchedule(schedule));
  const ScheduleNode& first = schedule.nodes.front();
  const ScheduleNode& last = schedule.nodes.back();
  fc.distance_m = last.distance_m - first.distance_m;
  fc.predicted_energy_J = last.energy_J - first.energy_J;
  fc.predicted_electrical_J = last.electrical_energy_J - first.electrical_energy_J;
  fc.predicted_duration_s = last.time_s - first.time_s;
  if (fc.ok) {
    fc.energy_error = fc.simulated_energy_J / fc.predicted_energy_J - 1;
    fc.duration_error = fc.simulated_duration_s / fc.predicted_duration_s - 1;
  }
  return fc;
}

}  // namespace simauv::optimize
