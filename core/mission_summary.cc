// Run summaries: extremes over the samples, the final state, the manoeuvre metrics.
#include "core/mission_summary.h"

#include <algorithm>
#include <cmath>

#include "core/battery.h"

namespace simauv {

namespace {

using I = StateIndex;

// Depth, attitude and cross-track extremes, one sample at a time.
class ExtremesAccumulator {
 public:
  void Add(double t_s, const StateVector<double>& x, double cross_track_m, double hull_immersion) {
    AddSurface(t_s, hull_immersion);
    const Eigen::Vector3d e = EulerFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
    const double depth = x(I::kDown);
    if (first_) {
      r_.min_depth_m = depth;
      r_.min_pitch_rad = r_.max_pitch_rad = e(1);
      first_ = false;
    }
    r_.max_depth_m = std::max(r_.max_depth_m, depth);
    r_.min_depth_m = std::min(r_.min_depth_m, depth);
    r_.min_pitch_rad = std::min(r_.min_pitch_rad, e(1));
    r_.max_pitch_rad = std::max(r_.max_pitch_rad, e(1));
    r_.max_abs_pitch_rad = std::max(r_.max_abs_pitch_rad, std::abs(e(1)));
    r_.max_abs_roll_rad = std::max(r_.max_abs_roll_rad, std::abs(e(0)));
    r_.max_abs_cross_track_m = std::max(r_.max_abs_cross_track_m, std::abs(cross_track_m));
  }
  RunExtremes* result() { return &r_; }

 private:
  // Opens an event at the first sample with the hull breaking the surface, closes it at the
  // first sample wholly under water again; an open event lasts to the last sample.
  void AddSurface(double t_s, double immersion) {
    std::vector<SurfacingEvent>& ev = r_.surfacings;
    const bool at_surface = immersion < 1.0;
    if (at_surface && !open_) {
      ev.push_back({t_s, 0.0, false, immersion});
      open_ = true;
    } else if (open_) {
      ev.back().duration_s = t_s - ev.back().start_s;
      ev.back().min_immersion = std::min(ev.back().min_immersion, immersion);
      if (!at_surface) {
        ev.back().ended = true;
        open_ = false;
      }
    }
  }
  bool open_ = false;
  RunExtremes r_;
  bool first_ = true;
};

// The plane with the largest of `per_plane` (the first on ties; none when all are 0).
PlaneExtreme LargestPlane(const Vehicle& v, const std::vector<double>& per_plane) {
  PlaneExtreme m;
  for (std::size_t i = 0; i < v.planes.size() && i < per_plane.size(); ++i)
    if (per_plane[i] > m.value) m.value = per_plane[i], m.plane = v.planes[i].name;
  return m;
}

RunFinalState FinalState(const Vehicle& v, const StateVector<double>& x, double payload_kg) {
  RunFinalState f;
  f.north_m = x(I::kNorth);
  f.east_m = x(I::kEast);
  f.depth_m = x(I::kDown);
  f.energy_J = x(I::kEnergy);
  f.soc = StateOfCharge(v.power, x(I::kEnergy));
  f.payload_kg = payload_kg;
  f.fore_kg = x(I::kFore);
  f.aft_kg = x(I::kAft);
  return f;
}

}  // namespace

RunExtremes MissionExtremes(const Vehicle& vehicle, const MissionResult& result) {
  ExtremesAccumulator acc;
  for (const MissionSample& s : result.samples)
    acc.Add(s.t_s, s.x, s.cross_track_m, s.out.hull_immersion);
  RunExtremes r = *acc.result();
  r.max_plane_rate_radps = LargestPlane(vehicle, result.max_plane_rate_radps);
  r.max_plane_angle_rad = LargestPlane(vehicle, result.max_plane_angle_rad);
  return r;
}

RunExtremes PilotExtremes(const Vehicle& vehicle, const std::vector<Sample>& samples) {
  ExtremesAccumulator acc;
  const std::size_t n = vehicle.planes.size();
  std::vector<double> rate(n, 0.0), angle(n, 0.0);
  for (const Sample& s : samples) {
    acc.Add(s.t_s, s.x, 0.0, s.out.hull_immersion);
    for (std::size_t i = 0; i < n; ++i) {
      const int k = static_cast<int>(i);
      rate[i] = std::max(rate[i], std::abs(s.x(I::kDeltaDot + k)));
      angle[i] = std::max(angle[i], std::abs(s.x(I::kDelta + k)));
    }
  }
  RunExtremes r = *acc.result();
  r.max_plane_rate_radps = LargestPlane(vehicle, rate);
  r.max_plane_angle_rad = LargestPlane(vehicle, angle);
  return r;
}

RunSummary SummarizeMission(const Vehicle& vehicle, const MissionSpec& spec, const MissionResult& result,
    const ManoeuvreRequests& requests) {
  RunSummary s;
  s.ok = result.ok;
  s.message = result.message;
  s.stop_reason = result.stop_reason;
  s.has_samples = !result.samples.empty();
  s.extremes = MissionExtremes(vehicle, result);
  s.integrator = result.stats;
  s.controller_ticks = result.controller_ticks;
  s.wall_time_s = result.wall_time_s;
  s.fault_events = result.fault_events;
  s.saturations = result.saturations;
  if (!s.has_samples) return s;
  const MissionSample& last = result.samples.back();
  s.duration_s = last.t_s;
  s.distance_over_ground_m = last.distance_ground_m;
  s.distance_through_water_m = last.distance_water_m;
  s.final_state = FinalState(vehicle, last.x, last.payload_kg);
  if (spec.mode == NavigationMode::kWaypoint)
    s.waypoints_reached =
        result.stop_reason == "last waypoint" ? static_cast<int>(spec.waypoints.size()) : last.leg;
  if (requests.dive_climb) s.dive_climb = AnalyseDiveClimb(result.samples, *requests.dive_climb);
  if (requests.steady) s.steady = AnalyseSteady(result.samples, spec.environment, *requests.steady);
  s.navigation = MissionNavigation(spec, result);
  return s;
}

std::optional<NavigationOutcome> MissionNavigation(
    const MissionSpec& spec, const MissionResult& result) {
  const NavigationSolutionSpec& ns = spec.navigation_solution;
  if (result.samples.empty() || (ns.source == NavigationSource::kTruth && !ns.recovery))
    return std::nullopt;
  NavigationOutcome n;
  n.source = ns.source;
  n.fixes = result.navigation_fixes;
  n.has_first_fix = result.first_fix_t_s >= 0;
  if (n.has_first_fix) {
    n.first_fix_t_s = result.first_fix_t_s;
    n.first_fix_error_before_m = result.first_fix_error_before_m;
    n.first_fix_error_after_m = result.first_fix_error_after_m;
  }
  for (const MissionSample& s : result.samples)
    n.max_error_m = std::max(
        n.max_error_m, std::hypot(s.nav_north_m - s.x(I::kNorth), s.nav_east_m - s.x(I::kEast)));
  const MissionSample& last = result.samples.back();
  n.final_error_north_m = last.nav_north_m - last.x(I::kNorth);
  n.final_error_east_m = last.nav_east_m - last.x(I::kEast);
  n.final_error_m = std::hypot(n.final_error_north_m, n.final_error_east_m);
  if (last.distance_ground_m > 0) n.final_error_fraction = n.final_error_m / last.distance_ground_m;
  if (ns.recovery) {
    n.has_recovery = true;
    n.recovery_miss_m =
        std::hypot(last.x(I::kNorth) - ns.recovery->north_m, last.x(I::kEast) - ns.recovery->east_m);
    n.capture_radius_m = ns.recovery->capture_radius_m;
    n.captured = n.recovery_miss_m <= n.capture_radius_m;
  }
  return n;
}

RunSummary SummarizePilot(const Vehicle& vehicle, const SimulationResult& result) {
  RunSummary s;
  s.ok = result.ok;
  s.message = result.message;
  s.stop_reason = result.ok ? "time" : "integrator failure";
  s.has_samples = !result.samples.empty();
  s.extremes = PilotExtremes(vehicle, result.samples);
  s.integrator = result.stats;
  s.wall_time_s = result.wall_time_s;
  if (!s.has_samples) return s;
  for (std::size_t k = 1; k < result.samples.size(); ++k) {
    const StateVector<double>& x = result.samples[k].x;
    const StateVector<double>& xp = result.samples[k - 1].x;
    const double dt = result.samples[k].t_s - result.samples[k - 1].t_s;
    s.distance_over_ground_m += (x.segment<2>(I::kNorth) - xp.segment<2>(I::kNorth)).norm();
    s.distance_through_water_m += 0.5 * dt * (x.segment<3>(I::kU).norm() + xp.segment<3>(I::kU).norm());
  }
  s.duration_s = result.samples.back().t_s;
  s.final_state = FinalState(vehicle, result.samples.back().x, result.samples.back().command.payload_kg);
  return s;
}

}  // namespace simauv
