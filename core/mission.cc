// The closed-loop mission loop: guidance and control at the controller's rate, the plant
// integrated by CVODE between ticks with the commands held.
#include "core/mission.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/fault_runner.h"
#include "core/stop_request.h"
#include "core/trim.h"

namespace simauv {

const char* NavigationModeName(NavigationMode mode) {
  switch (mode) {
    case NavigationMode::kPilot:
      return "pilot";
    case NavigationMode::kHeading:
      return "heading";
    case NavigationMode::kWaypoint:
      return "waypoint";
  }
  return "?";
}

bool MissionSpec::IsValid(std::string* why) const {
  auto fail = [&](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  if (!(start_depth_m >= 0)) return fail("start depth must be >= 0");
  if (!(start_stw_mps > 0.05)) return fail("start speed must be above 0.05 m/s");
  if (!(output_interval_s > 0)) return fail("output interval must be positive");
  if (!(stop.max_time_s > 0)) return fail("the time limit must be positive");
  if (!(stop.soc_reserve >= 0 && stop.soc_reserve < 1))
    return fail("the battery reserve must be in [0, 1)");
  if (mode == NavigationMode::kWaypoint && waypoints.empty())
    return fail("waypoint mode needs waypoints");
  if (mode != NavigationMode::kWaypoint) {
    if (schedule.empty()) return fail("pilot and heading modes need a set-point schedule");
    if (schedule.front().t_s > 0) return fail("the set-point schedule must start at t = 0");
    for (std::size_t i = 1; i < schedule.size(); ++i)
      if (!(schedule[i].t_s > schedule[i - 1].t_s)) return fail("set-point times must increase");
  }
  for (std::size_t i = 1; i < ballast.size(); ++i)
    if (!(ballast[i].t_s > ballast[i - 1].t_s)) return fail("ballast command times must increase");
  if (!(payload.initial_kg >= 0 && payload.rate_kg_per_m >= 0 && payload.until_m >= 0))
    return fail("payload mass, rate and distance must be >= 0");
  if (!navigation_solution.IsValid(why)) return false;
  for (const Fault& f : faults) {
    const std::string k = FaultKindName(f.kind);
    if (!(f.at_s >= 0 && f.at_s <= stop.max_time_s))
      return fail(k + ": at_s must be within the mission");
    if (f.kind == FaultKind::kPlaneJam &&
        (f.planes.empty() || f.planes.size() != f.plane_angle_rad.size()))
      return fail(k + ": needs the planes and one angle each");
    if (f.kind == FaultKind::kPropellerLoss && !(f.fraction >= 0 && f.fraction < 1))
      return fail(k + ": the fraction left must be in [0, 1)");
    if (f.kind == FaultKind::kDropWeight && !(f.mass_kg > 0))
      return fail(k + ": the mass must be positive");
    if (f.kind == FaultKind::kFlood && !(f.rate_kgps > 0 && f.until_kg > 0))
      return fail(k + ": rate and amount must be positive");
    if (f.kind == FaultKind::kPumpFailure && f.tank != 0 && f.tank != 1)
      return fail(k + ": tank 0 or 1");
  }
  return true;
}

MissionResult RunMission(const Vehicle& vehicle, const ControllerGains& gains, const MissionSpec& spec,
    const IntegratorOptions& options, const std::function<void(double)>& progress,
    const TickObserver& on_tick) {
  using I = StateIndex;
  const auto wall0 = std::chrono::steady_clock::now();
  std::string why;
  if (!spec.IsValid(&why)) throw std::invalid_argument("mission: " + why);
  // The water at the start (a tide's current referred to t = 0) for the trim and the
  // feed-forward; the integrator and the measurements take the current at each time.
  const Environment& water_env = spec.environment;
  const Environment env = water_env.AtTime(0.0);

  // Payload and its compensation split: a fore, 1 - a aft keeps the cg where it was.
  const MassT<double>& mass = vehicle.mass;
  const double xf = mass.fore.position_m.x(), xa = mass.aft.position_m.x(),
               xp = mass.payload_position_m.x();
  const double fore_share = std::abs(xf - xa) > 1e-9 ? (xp - xa) / (xf - xa) : 0.5;
  auto payload_at = [&](double ground_m) {
    const double paid = spec.payload.rate_kg_per_m * std::min(ground_m, spec.payload.until_m);
    return std::max(0.0, spec.payload.initial_kg - paid);
  };

  // The start: trimmed at the start speed and depth, with the payload aboard.
  TrimOptions to;
  to.stw_mps = spec.start_stw_mps;
  to.depth_m = spec.start_depth_m;
  to.control_mode = gains.mode;
  to.payload_kg = spec.payload.initial_kg;
  double base_fore = mass.fore.initial_fill_kg, base_aft = mass.aft.initial_fill_kg;
  if (!spec.ballast.empty() && spec.ballast.front().t_s <= 0) {
    if (spec.ballast.front().fore_kg >= 0) base_fore = spec.ballast.front().fore_kg;
    if (spec.ballast.front().aft_kg >= 0) base_aft = spec.ballast.front().aft_kg;
  }
  to.fore_fill_kg = base_fore;
  to.aft_fill_kg = base_aft;
  MissionResult result;
  const TrimResult trim = SolveTrim(vehicle, env, to);
  if (!trim.converged) {
    result.ok = false;
    result.stop_reason = "initial trim failed";
    result.message = "trim at the start speed did not converge: " + trim.message;
    return result;
  }
  StateVector<double> x = trim.state;
  x(I::kNorth) = spec.start_north_m;
  x(I::kEast) = spec.start_east_m;
  const Eigen::Vector3d e0 = EulerFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
  x.segment<4>(I::kQw) = QuaternionFromEuler(e0(0), e0(1), spec.start_heading_rad);

  std::vector<double> ff_v, ff_rpm;
  SpeedFeedForward(vehicle, env, &ff_v, &ff_rpm);
  Controller controller(vehicle, gains, ff_v, ff_rpm);
  std::unique_ptr<WaypointGuidance> guidance;
  if (spec.mode == NavigationMode::kWaypoint)
    guidance = std::make_unique<WaypointGuidance>(
        spec.start_north_m, spec.start_east_m, spec.waypoints, spec.guidance);

  const double dt = 1.0 / gains.rate_hz;
  const long ticks_per_sample = std::max(1L, std::lround(spec.output_interval_s * gains.rate_hz));
  const long max_ticks = static_cast<long>(std::ceil(spec.stop.max_time_s * gains.rate_hz - 1e-9));

  // The plant: the vehicle as the faults leave it (mass, tanks, propulsion); the controller
  // keeps the vehicle it was designed for.
  Vehicle plant = vehicle;
  Integrator integ(plant, water_env, options);
  integ.Reset(0.0, x);
  ActuatorCommand cmd = trim.command;
  cmd.payload_kg = spec.payload.initial_kg;
  std::size_t sched_k = 0, ballast_k = 0;
  double ground_m = 0, water_m = 0;
  GuidanceOutput g;
  FaultRunner faults(vehicle, gains.emergency, spec.faults, dt);
  // `estimated`: the instruments and the filter; `truth`: nothing runs (core/navigation.h).
  std::unique_ptr<Navigator> nav;
  if (spec.navigation_solution.source == NavigationSource::kEstimated)
    nav = std::make_unique<Navigator>(spec.navigation_solution, spec.start_north_m, spec.start_east_m);

  auto set_points_at = [&](double t, const StateVector<double>& xs, double step) {
    SetPoints sp;
    if (spec.mode == NavigationMode::kWaypoint) {
      g = nav ? guidance->Update(nav->north_m(), nav->east_m(), step)
              : guidance->Update(xs(I::kNorth), xs(I::kEast), step);
      sp.depth_m = g.depth_m;
      sp.heading_rad = g.heading_rad;
      sp.speed_control = true;
      sp.sog_mps = g.sog_mps;
    } else {
      while (sched_k + 1 < spec.schedule.size() && spec.schedule[sched_k + 1].t_s <= t + 1e-9) ++sched_k;
      sp = spec.schedule[sched_k].set_points;
    }
    return sp;
  };
  auto tank_targets = [&](double t) {
    while (ballast_k < spec.ballast.size() && spec.ballast[ballast_k].t_s <= t + 1e-9) {
      if (spec.ballast[ballast_k].fore_kg >= 0) base_fore = spec.ballast[ballast_k].fore_kg;
      if (spec.ballast[ballast_k].aft_kg >= 0) base_aft = spec.ballast[ballast_k].aft_kg;
      ++ballast_k;
    }
    const double payload = payload_at(ground_m);
    double fore = base_fore, aft = base_aft;
    if (spec.payload.compensate) {
      const double lost = spec.payload.initial_kg - payload;
      fore += fore_share * lost;
      aft += (1 - fore_share) * lost;
    }
    cmd.fore_fill_kg = fore;
    cmd.aft_fill_kg = aft;
    cmd.payload_kg = payload;
  };
  auto record = [&](double t) {
    MissionSample s;
    s.t_s = t;
    s.x = integ.state();
    s.command = cmd;
    s.set_points = controller.shaped();
    s.virtual_command = controller.virtual_command();
    s.payload_kg = cmd.payload_kg;
    s.cross_track_m = guidance ? g.cross_track_m : 0.0;
    s.leg = guidance ? g.leg : -1;
    s.distance_ground_m = ground_m;
    s.distance_water_m = water_m;
    s.nav_north_m = nav ? nav->north_m() : s.x(I::kNorth);
    s.nav_east_m = nav ? nav->east_m() : s.x(I::kEast);
    s.out = EvaluateOutputs(plant, water_env.AtTime(t), s.x, cmd);
    result.samples.push_back(std::move(s));
  };
  // One controller tick at time t: faults due, the measurements (stuck sensors), the
  // control law, the emergency reaction, the faults' overrides, the saturation counts.
  auto control_tick = [&](double t, const StateVector<double>& xs, double step, bool first) {
    faults.Count(plant, water_env.rho_kgpm3, xs, cmd, step);
    bool restart = faults.FireDue(t, &plant, &result.fault_events);
    if (on_tick) on_tick(t, xs, water_env.AtTime(t));
    const Measurements truth_or_nav =
        nav ? nav->Tick(t, step, xs, water_env.AtTime(t)) : Measure(xs, water_env.AtTime(t));
    SetPoints sp = set_points_at(t, xs, step);
    Measurements m = faults.Measured(truth_or_nav);
    restart = faults.Emergency(t, m, cmd.rpm, &plant, &result.fault_events, &sp) || restart;
    if (first) controller.Reset(m, sp);
    controller.Update(m, sp, dt, &cmd);
    tank_targets(t);
    faults.Override(controller.virtual_command(), gains, &cmd);
    const bool mass_changed = faults.UpdateMass(t + 0.5 * dt, &plant);
    if (restart || mass_changed) integ.VehicleChanged(restart);
    integ.SetCommand(cmd);
  };

  result.max_plane_rate_radps.assign(vehicle.planes.size(), 0.0);
  result.max_plane_angle_rad.assign(vehicle.planes.size(), 0.0);
  for (std::size_t i = 0; i < vehicle.planes.size(); ++i)
    result.max_plane_angle_rad[i] = std::abs(x(I::kDelta + static_cast<int>(i)));
  control_tick(0.0, x, 0.0, true);
  record(0.0);
  result.stop_reason = "time";
  for (long k = 1; k <= max_ticks; ++k) {
    const double t = k * dt;
    const StateVector<double> x_prev = integ.state();
    const AdvanceResult r = integ.AdvanceTo(t);
    if (!r.ok) {
      result.ok = false;
      result.stop_reason = "integrator failure";
      result.message = r.message;
      record(integ.time());
      break;
    }
    const StateVector<double>& xs = integ.state();
    ground_m += (xs.segment<2>(I::kNorth) - x_prev.segment<2>(I::kNorth)).norm();
    water_m += 0.5 * dt * (xs.segment<3>(I::kU).norm() + x_prev.segment<3>(I::kU).norm());
    ++result.controller_ticks;
    for (std::size_t i = 0; i < vehicle.planes.size(); ++i) {
      const int k = static_cast<int>(i);
      result.max_plane_rate_radps[i] =
          std::max(result.max_plane_rate_radps[i], std::abs(xs(I::kDeltaDot + k)));
      result.max_plane_angle_rad[i] =
          std::max(result.max_plane_angle_rad[i], std::abs(xs(I::kDelta + k)));
    }

    const StateVector<double> xt = xs;  // control_tick may restart the integrator
    control_tick(t, xt, dt, false);

    const double soc = StateOfCharge(vehicle.power, xt(I::kEnergy));
    std::string stop;
    if (guidance && g.finished && spec.stop.at_last_waypoint) stop = "last waypoint";
    if (soc <= spec.stop.soc_reserve) stop = "battery reserve";
    if (xt(I::kDown) > spec.stop.max_depth_m) stop = "max depth";
    if (!stop.empty() || k % ticks_per_sample == 0 || k == max_ticks) record(t);
    if (!stop.empty()) {
      result.stop_reason = stop;
      if (stop == "max depth") {
        result.ok = false;
        result.message = "the vehicle went below the mission's maximum depth";
      }
      break;
    }
    if (progress && k % 2000 == 0) progress(static_cast<double>(k) / max_ticks);
    // SIGINT / SIGTERM (core/stop_request.h): every mission, on any thread, stops here.
    if (k % 20 == 0) ThrowIfStopRequested();
  }
  result.saturations = faults.saturations();
  result.navigation_source = spec.navigation_solution.source;
  if (nav) {
    result.navigation_fixes = nav->fixes();
    result.first_fix_t_s = nav->first_fix_t_s();
    result.first_fix_error_before_m = nav->first_fix_error_before_m();
    result.first_fix_error_after_m = nav->first_fix_error_after_m();
  }
  if (progress) progress(1.0);
  result.stats = integ.Stats();
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

}  // namespace simauv
