// A planned schedule with what the optimize command reports about it.
#include "optimize/plan.h"

#include <algorithm>
#include <stdexcept>

#include "optimize/planning_problem.h"

namespace simauv::optimize {

std::vector<SegmentSummary> SummarizeSegments(const Schedule& s) {
  std::vector<SegmentSummary> out;
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    const ScheduleNode& n = s.nodes[i];
    if (out.empty() || out.back().segment != n.segment) {
      SegmentSummary g;
      g.leg = n.leg, g.segment = n.segment, g.outbound = n.outbound, g.from_m = n.distance_m;
      g.duration_s = n.time_s, g.energy_J = n.energy_J;
      out.push_back(g);
    }
    SegmentSummary& g = out.back();
    g.stw_min_mps = std::min(g.stw_min_mps, n.stw_mps);
    g.stw_max_mps = std::max(g.stw_max_mps, n.stw_mps);
    if (i + 1 < s.nodes.size() && s.nodes[i + 1].segment == n.segment) {
      const ScheduleNode& m = s.nodes[i + 1];
      const double ds = m.distance_m - n.distance_m;
      g.stw_mps += 0.5 * (n.stw_mps + m.stw_mps) * ds;
      g.sog_mps += 0.5 * (n.sog_mps + m.sog_mps) * ds;
      g.rpm += 0.5 * (n.rpm + m.rpm) * ds;
      g.power_W += 0.5 * (n.power_W + m.power_W) * ds;
    } else {
      g.to_m = n.distance_m;
      g.duration_s = n.time_s - g.duration_s;
      g.energy_J = n.energy_J - g.energy_J;
      const double L = g.to_m - g.from_m;
      if (L > 0) g.stw_mps /= L, g.sog_mps /= L, g.rpm /= L, g.power_W /= L;
    }
  }
  return out;
}

PlanResult PlanSchedule(
    const Vehicle& vehicle, const SpeedProblem& problem, const PlanOptions& options) {
  if (options.fly == FlightCheckChoice::kController && !options.gains)
    throw std::invalid_argument(
        "PlanSchedule: the closed-loop flight check needs the vehicle's controller gains");
  PlanResult r;
  r.schedule = OptimizeSpeedSchedule(vehicle, problem, options.optimize);
  const Schedule& s = r.schedule;
  const PlanningProblem plan = BuildPlanningProblem(vehicle, problem);
  r.battery = plan.battery;
  r.segments = SummarizeSegments(s);
  if (s.HasAnswer() && s.constant.feasible) {
    r.gain.computed = true;
    r.gain.objective = problem.objective;
    switch (problem.objective) {
      case Objective::kMaxRange:
        r.gain.fraction = s.range_m / s.constant.range_m - 1;
        break;
      case Objective::kMinTime:
        r.gain.fraction = 1 - s.duration_s / s.constant.duration_s;
        break;
      default:
        r.gain.fraction = 1 - s.energy_J / s.constant.energy_J;
    }
  }
  FlightCheckOptions check;
  check.progress = options.flight_progress;
  if (s.HasAnswer() && options.fly == FlightCheckChoice::kOpenLoop)
    r.flight = FlyScheduleOpenLoop(vehicle, plan.env, plan.battery, s, check);
  else if (s.HasAnswer() && options.fly == FlightCheckChoice::kController)
    r.flight = FlyScheduleWithController(vehicle, *options.gains, plan.env, plan.battery, s, check);
  if (r.flight && r.flight->ok && s.budget_J > 0 && r.flight->simulated_energy_J > s.budget_J)
    r.flown_over_budget_J = r.flight->simulated_energy_J - s.budget_J;
  return r;
}

}  // namespace simauv::optimize
