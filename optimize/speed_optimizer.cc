// The entry point: feasibility analysis, the solve, the comparison and the infeasible answer.
#include "optimize/speed_optimizer.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/units.h"
#include "optimize/constant_speed.h"

namespace simauv::optimize {

namespace {

constexpr double kEnergyTolerance = 1e-9;   // relative: a need within this of the budget fits
constexpr double kInteriorFraction = 0.99;  // a guess this far inside an active bound

std::string LegLabel(const SpeedProblem& p, int leg) {
  const std::string& name = p.legs[leg].name;
  return fmt::format("leg {}{}", leg + 1, name.empty() ? "" : " (" + name + ")");
}

// Speed limits of one segment: [lower bound, min(upper bound, motor and power top speed)].
void SegmentSpeedRange(
    const PlanningProblem& plan, const SteadyModel& steady, const Segment& s, double* lo, double* hi) {
  *lo = plan.SegmentSpeedLowerBound(s);
  *hi = std::min(s.stw_max_mps,
      steady.TopSpeed(s.stw_min_mps, s.stw_max_mps, s.hotel_W, plan.battery.power_ceiling_W));
}

double MeanThroughWaterSpeed(const Schedule& s) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i + 1 < s.nodes.size(); ++i) {
    const double ds = s.nodes[i + 1].distance_m - s.nodes[i].distance_m;
    if (ds <= 0) continue;
    num += 0.5 * (s.nodes[i].stw_mps + s.nodes[i + 1].stw_mps) * ds;
    den += ds;
  }
  return den > 0 ? num / den : 0.0;
}

// A plan whose free end lies in segment `end` (of `plan`), bounded by that segment's length.
PlanningProblem EndIn(const PlanningProblem& plan, int end) {
  PlanningProblem p = plan;
  p.segments.assign(plan.segments.begin(), plan.segments.begin() + end + 1);
  for (Segment& s : p.segments) s.free = false;
  Segment& last = p.segments.back();
  last.free = true;
  last.ends_leg = false;
  last.arrive_after_s = -kInf;
  last.arrive_by_s = kInf;
  p.goal = Goal::kMaxRange;
  p.energy_capped = true;
  return p;
}

// The segment index where the cumulative least energy exceeds the budget, or -1 if the whole
// (fixed) plan fits; `need` receives the cumulative least energy of the whole plan.
int WhereBudgetRunsOut(const PlanningProblem& plan, const SteadyModel& steady, double* need) {
  double cum = 0;
  int where = -1;
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    const Segment& s = plan.segments[k];
    const SegmentOptimum o = LeastEnergySpeed(plan, steady, s);
    const double e = std::isfinite(s.length_m) ? o.energy_per_m_J * s.length_m : kInf;
    if (where < 0 && cum + e > plan.battery.budget_J) where = static_cast<int>(k);
    cum += e;
  }
  *need = cum;
  return where;
}

// The farthest along the plan (one way), windows and time limit dropped.
Schedule FarthestOneWay(
    const PlanningProblem& base, const SteadyModel& steady, const OptimizeOptions& options) {
  PlanningProblem plan = base;
  for (Segment& s : plan.segments) s.arrive_after_s = -kInf, s.arrive_by_s = kInf;
  plan.time_limit_s = kInf;
  double need = 0;
  int end = WhereBudgetRunsOut(plan, steady, &need);
  if (end < 0) end = static_cast<int>(plan.segments.size()) - 1;
  return SolvePlan(EndIn(plan, end), steady, options);
}

// The farthest turn-around point of a round trip that starts outbound: out to the point and
// home again on the budget; out and back through the turn leg share one free length.
Schedule FarthestTurnAround(const PlanningProblem& base, const SteadyModel& steady,
    const OptimizeOptions& options, int* turn_leg) {
  PlanningProblem plan = base;
  for (Segment& s : plan.segments) s.arrive_after_s = -kInf, s.arrive_by_s = kInf, s.free = false;
  plan.time_limit_s = kInf;
  std::vector<int> out_idx, back_idx;
  for (std::size_t k = 0; k < plan.segments.size(); ++k)
    (plan.segments[k].outbound ? out_idx : back_idx).push_back(static_cast<int>(k));
  // The return leg of each outbound segment (same leg index).
  auto back_of = [&](int k) {
    for (int b : back_idx)
      if (plan.segments[b].leg == plan.segments[k].leg) return b;
    return -1;
  };
  double cum = 0;
  int turn = static_cast<int>(out_idx.size()) - 1;
  for (std::size_t i = 0; i < out_idx.size(); ++i) {
    const int k = out_idx[i];
    const int b = back_of(k);
    const double e_out =
        LeastEnergySpeed(plan, steady, plan.segments[k]).energy_per_m_J * plan.segments[k].length_m;
    const double e_back =
        LeastEnergySpeed(plan, steady, plan.segments[b]).energy_per_m_J * plan.segments[b].length_m;
    if (cum + e_out + e_back > plan.battery.budget_J) {
      turn = static_cast<int>(i);
      break;
    }
    cum += e_out + e_back;
  }
  const int k_turn = out_idx[turn];
  const int b_turn = back_of(k_turn);
  *turn_leg = plan.segments[k_turn].leg;
  PlanningProblem p = plan;
  p.segments.clear();
  for (int i = 0; i <= turn; ++i) p.segments.push_back(plan.segments[out_idx[i]]);
  // The way home from the turn point: the turn leg's remaining part, then the earlier legs.
  Segment home = plan.segments[b_turn];
  const double full = home.length_m;
  Segment& out_turn = p.segments.back();
  out_turn.free = true;
  out_turn.ends_leg = false;
  // The return over the turn leg starts at the turn point: its local x = 0 is there; a
  // profile is not supported on a free segment, so the turn leg's current is taken constant
  // (PlanningProblem validation guarantees a constant current on a free segment).
  home.free = true;
  home.length_m = std::min(full, out_turn.length_m);
  if (!home.ConstantCurrent()) {
    double a = 0, c = 0;
    home.CurrentAt(0.5 * full, &a, &c);
    home.current_x_m = {0.0};
    home.current_along_mps = {a};
    home.current_cross_mps = {c};
    double a2 = 0, c2 = 0;
    out_turn.CurrentAt(0.5 * full, &a2, &c2);
    out_turn.current_x_m = {0.0};
    out_turn.current_along_mps = {a2};
    out_turn.current_cross_mps = {c2};
  }
  p.segments.push_back(home);
  for (int b : back_idx)
    if (plan.segments[b].leg < plan.segments[k_turn].leg) p.segments.push_back(plan.segments[b]);
  p.goal = Goal::kMaxRange;
  p.energy_capped = true;
  return SolvePlan(p, steady, options);
}

// The infeasible answer carries the schedule to the farthest point (its rows, solver report
// and defect), so that it can be flown instead; its totals stay in `infeasibility`.
void KeepFarthest(const Schedule& far, Schedule* out) {
  out->nodes = far.nodes;
  out->interpolation = far.interpolation;
  out->solver = far.solver;
  out->defect = far.defect;
  out->notes.push_back("the schedule rows are the plan to the farthest point");
}

// Fills the infeasible answer of `out` with the farthest the battery allows.
void AnswerFarthest(const SpeedProblem& problem, const PlanningProblem& plan, const SteadyModel& steady,
    const OptimizeOptions& options, Schedule* out) {
  Infeasibility& inf = out->infeasibility;
  inf.available_J = plan.battery.budget_J;
  if (plan.battery.budget_J <= 0) {
    inf.farthest_m = plan.start_distance_m;
    return;
  }
  const bool round_trip = problem.objective == Objective::kRoundTrip && plan.segments.front().outbound &&
                          std::any_of(plan.segments.begin(), plan.segments.end(),
                              [](const Segment& s) { return !s.outbound; });
  if (round_trip) {
    int turn_leg = 0;
    const Schedule far = FarthestTurnAround(plan, steady, options, &turn_leg);
    if (!far.HasAnswer()) {
      inf.message += "; the farthest turn-around point could not be computed (" + far.message + ")";
      return;
    }
    // Turn-around distance: where the outbound part of the schedule ends.
    double turn = plan.start_distance_m;
    for (const ScheduleNode& n : far.nodes)
      if (n.outbound) turn = std::max(turn, n.distance_m);
    inf.farthest_m = turn;
    inf.farthest_stw_mps = MeanThroughWaterSpeed(far);
    inf.farthest_duration_s = far.duration_s;
    inf.message += fmt::format(
        "; the farthest turn-around point is {:.1f} km out, in {}: {:.1f} km there and back at a mean "
        "{:.2f} m/s through the water",
        turn / 1000, LegLabel(problem, turn_leg), far.range_m / 1000, inf.farthest_stw_mps);
    KeepFarthest(far, out);
  } else {
    const Schedule far = FarthestOneWay(plan, steady, options);
    if (!far.HasAnswer()) {
      inf.message += "; the farthest point could not be computed (" + far.message + ")";
      return;
    }
    inf.farthest_m = far.end_distance_m;
    inf.farthest_stw_mps = MeanThroughWaterSpeed(far);
    inf.farthest_duration_s = far.duration_s;
    inf.message +=
        fmt::format("; the farthest it can go is {:.1f} km, at a mean {:.2f} m/s through the water",
            far.end_distance_m / 1000, inf.farthest_stw_mps);
    KeepFarthest(far, out);
  }
  bool windows = std::isfinite(plan.time_limit_s);
  for (const Segment& s : plan.segments)
    windows = windows || std::isfinite(s.arrive_by_s) || std::isfinite(s.arrive_after_s);
  if (windows) inf.message += " (arrival windows and time limit set aside)";
}

Schedule Infeasible(const std::string& reason, const std::string& message) {
  Schedule s;
  s.status = PlanStatus::kInfeasible;
  s.infeasibility.reason = reason;
  s.infeasibility.message = message;
  return s;
}

}  // namespace

const char* SolverName(SolverKind solver) { return solver == SolverKind::kIpopt ? "ipopt" : "nlopt"; }

const char* PlanStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOptimal:
      return "optimal";
    case PlanStatus::kAcceptable:
      return "acceptable";
    case PlanStatus::kInfeasible:
      return "infeasible";
    case PlanStatus::kSolverFailure:
      return "solver_failure";
  }
  return "?";
}

bool OptimizeOptions::IsValid(std::string* why) const {
  return collocation.IsValid(why) && ipopt.IsValid(why) && nlopt.IsValid(why) &&
         reintegration.IsValid(why);
}

SegmentOptimum LeastEnergySpeed(
    const PlanningProblem& plan, const SteadyModel& steady, const Segment& s) {
  SegmentOptimum o;
  double lo = 0, hi = 0;
  SegmentSpeedRange(plan, steady, s, &lo, &hi);
  if (!(hi >= lo)) return o;
  const double L = std::isfinite(s.length_m) ? s.length_m : 1.0;
  const Vehicle& v = steady.vehicle();
  auto per_m = [&](double V) {
    const SteadyPoint sp = steady.At(V);
    if (!sp.ok) return kInf;
    const double T = s.ConstantCurrent()
                         ? L / GroundSpeed<double>(V, s.current_along_mps[0], s.current_cross_mps[0])
                         : SegmentTime(s, V, L);
    return plan.battery.Drain(sp.ElectricalPower(v, s.hotel_W)) * T / L;
  };
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = lo, b = hi, c = b - g * (b - a), d = a + g * (b - a);
  double fc = per_m(c), fd = per_m(d);
  for (int it = 0; it < 200 && b - a > 1e-11; ++it) {
    if (fc <= fd) {
      b = d, d = c, fd = fc;
      c = b - g * (b - a);
      fc = per_m(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + g * (b - a);
      fd = per_m(d);
    }
  }
  o.stw_mps = 0.5 * (a + b);
  o.energy_per_m_J = per_m(o.stw_mps);
  o.feasible = std::isfinite(o.energy_per_m_J);
  return o;
}

Schedule SolvePlan(
    const PlanningProblem& plan, const SteadyModel& steady, const OptimizeOptions& options) {
  Schedule out;
  out.constant = BestConstantSpeed(plan, steady);
  // The guess: the best constant speed where there is one, else each segment's own best.
  CollocationGuess guess;
  for (const Segment& s : plan.segments) {
    const SegmentOptimum o = LeastEnergySpeed(plan, steady, s);
    double v = out.constant.feasible ? out.constant.stw_mps : (o.feasible ? o.stw_mps : s.stw_min_mps);
    // The fastest constant speed spends the whole budget: start a little slower, inside it.
    if (plan.goal == Goal::kMinTime && out.constant.feasible)
      v = std::max(o.stw_mps, v * kInteriorFraction);
    guess.stw_mps.push_back(v);
  }
  if (plan.HasFree()) {
    if (out.constant.feasible) {
      double fixed = 0;
      for (const Segment& s : plan.segments)
        if (!s.free) fixed += s.length_m;
      guess.free_length_m = std::max(1.0, out.constant.range_m - fixed);
      // With two free segments (a round trip's turn leg) the constant run spends the budget
      // in the first: half the free distance each way.
      int nfree = 0;
      for (const Segment& s : plan.segments) nfree += s.free ? 1 : 0;
      if (nfree > 1) guess.free_length_m /= nfree;
      // Start strictly inside the budget bound, which is active at the optimum: an interior
      // point method pushes a start on the bound inwards, and that breaks the defects.
      guess.free_length_m *= kInteriorFraction;
    } else {
      guess.free_length_m = 1000.0;
    }
  }
  if (options.solver == SolverKind::kIpopt) {
    const CollocationProblem nlp(plan, options.collocation, guess);
    const IpoptOutcome r = SolveIpopt(nlp, options.ipopt);
    out.status = r.status;
    out.message = r.message;
    out.solver = r.report;
    if (!r.x.empty()) nlp.Extract(r.x.data(), &out);
  } else {
    NloptOutcome r = SolveReducedNlopt(plan, steady, options.nlopt, guess);
    ConstantSpeedPlan constant = out.constant;
    out = std::move(r.schedule);
    out.constant = constant;
    out.status = r.status;
    out.message = r.message;
    out.solver = r.report;
  }
  if (options.reintegrate && out.nodes.size() >= 2)
    out.defect = Reintegrate(plan, steady, out, options.reintegration);
  return out;
}

Schedule OptimizeSpeedSchedule(
    const Vehicle& vehicle, const SpeedProblem& problem, const OptimizeOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument(why);
  const PlanningProblem plan = BuildPlanningProblem(vehicle, problem);
  const SteadyModel steady(plan.performance);
  auto finish = [&](Schedule s) {
    s.objective = problem.objective;
    s.budget_J = plan.battery.budget_J;
    s.start_distance_m = plan.start_distance_m;
    if (s.status == PlanStatus::kInfeasible) {
      s.solver.solver = SolverName(options.solver);
      s.message = s.infeasibility.message;
      if (s.constant.message.empty() && !s.constant.feasible)
        s.constant = BestConstantSpeed(plan, steady);
    }
    return s;
  };

  // A battery already at its reserve.
  if (plan.battery.budget_J <= 0) {
    Schedule s = Infeasible(
        "energy", fmt::format("the battery starts at {:.0f} % charge, at or below its {:.0f} % reserve: "
                              "it has no energy to give",
                      100 * plan.battery.initial_soc, 100 * plan.battery.reserve_fraction));
    s.infeasibility.available_J = plan.battery.budget_J;
    s.infeasibility.farthest_m = plan.start_distance_m;
    return finish(s);
  }

  // A current the vehicle cannot make way against, or a limit that leaves no speed.
  double earliest = plan.start_time_s, latest = plan.start_time_s;
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    const Segment& s = plan.segments[k];
    double lo = 0, hi = 0;
    SegmentSpeedRange(plan, steady, s, &lo, &hi);
    if (!(hi >= lo)) {
      Schedule out = Infeasible("current",
          fmt::format("{}{}: no admissible speed: it needs at least {:.2f} m/s through the water "
                      "(current {:+.2f} m/s along, {:.2f} m/s across, bound {:.2f}) but the vehicle "
                      "gives at most {:.2f} m/s (bound {:.2f} m/s, motor and power limits)",
              LegLabel(problem, s.leg), s.outbound ? "" : " on the way home", lo,
              s.current_along_mps.front(), std::abs(s.current_cross_mps.front()), s.stw_min_mps, hi,
              s.stw_max_mps));
      out.infeasibility.available_J = plan.battery.budget_J;
      if (k > 0) {
        PlanningProblem before = plan;
        before.segments.resize(k);
        for (Segment& seg : before.segments) seg.free = false;
        before.goal = Goal::kMaxRange;
        const Schedule far = FarthestOneWay(before, steady, options);
        if (far.HasAnswer()) {
          KeepFarthest(far, &out);
          out.infeasibility.farthest_m = far.end_distance_m;
          out.infeasibility.farthest_stw_mps = MeanThroughWaterSpeed(far);
          out.infeasibility.farthest_duration_s = far.duration_s;
          out.infeasibility.message +=
              fmt::format("; the farthest it can go is {:.1f} km at {:.2f} m/s, before that leg",
                  far.end_distance_m / 1000, out.infeasibility.farthest_stw_mps);
        }
      } else {
        out.infeasibility.farthest_m = plan.start_distance_m;
      }
      return finish(out);
    }
    // Earliest and latest arrivals (all at the top speed, all at the lowest).
    if (!s.free) {
      earliest += SegmentTime(s, hi, s.length_m);
      latest += SegmentTime(s, lo, s.length_m);
    }
    if (s.ends_leg && !s.free) {
      if (s.arrive_by_s < earliest - 1e-6) {
        return finish(Infeasible(
            "window", fmt::format("{} cannot be reached by {:.2f} h: at the highest admissible speeds "
                                  "it arrives at {:.2f} h at the earliest",
                          LegLabel(problem, s.leg), s.arrive_by_s / 3600, earliest / 3600)));
      }
      if (s.arrive_after_s > latest + 1e-6) {
        return finish(Infeasible(
            "window", fmt::format("{} cannot be reached as late as {:.2f} h: at the lowest admissible "
                                  "speeds it arrives at {:.2f} h (the model has no loitering)",
                          LegLabel(problem, s.leg), s.arrive_after_s / 3600, latest / 3600)));
      }
    }
  }
  if (!plan.HasFree() && plan.time_limit_s < earliest - 1e-6) {
    return finish(Infeasible(
        "time_limit", fmt::format("the route cannot be finished within {:.2f} h: at the highest "
                                  "admissible speeds it takes until {:.2f} h",
                          plan.time_limit_s / 3600, earliest / 3600)));
  }

  auto energy_answer = [&](double need_J) {
    Schedule s = Infeasible("energy",
        fmt::format("the route needs {:.3g} kWh, the battery gives {:.3g} kWh above its reserve",
            need_J / kJPerKWh, plan.battery.budget_J / kJPerKWh));
    s.infeasibility.needed_J = need_J;
    AnswerFarthest(problem, plan, steady, options, &s);
    return s;
  };

  switch (plan.goal) {
    case Goal::kMaxRange: {
      double need = 0;
      const int end = WhereBudgetRunsOut(plan, steady, &need);
      if (end < 0) {
        // The whole route fits (its last leg has a length): least energy over it instead.
        PlanningProblem whole = plan;
        whole.segments.back().free = false;
        whole.segments.back().ends_leg = true;
        const Leg& last = problem.legs[whole.segments.back().leg];
        whole.segments.back().arrive_after_s = last.arrive_after_s;
        whole.segments.back().arrive_by_s = last.arrive_by_s;
        whole.goal = Goal::kMinEnergy;
        whole.energy_capped = false;
        Schedule s = SolvePlan(whole, steady, options);
        s.notes.push_back(fmt::format(
            "the battery covers the whole route ({:.1f} km); the schedule is the least-energy "
            "one, leaving {:.3g} kWh of the budget",
            whole.FixedLength() / 1000, (plan.battery.budget_J - s.energy_J) / kJPerKWh));
        return finish(s);
      }
      const PlanningProblem ranged = EndIn(plan, end);
      Schedule s = SolvePlan(ranged, steady, options);
      if (end + 1 < static_cast<int>(plan.segments.size()))
        s.notes.push_back(fmt::format("the battery runs out in {}: the route beyond it is not reached",
            LegLabel(problem, plan.segments[end].leg)));
      return finish(s);
    }
    case Goal::kMinEnergy: {
      Schedule s = SolvePlan(plan, steady, options);
      if (s.HasAnswer() && s.energy_J > plan.battery.budget_J * (1 + kEnergyTolerance)) {
        Schedule inf = energy_answer(s.energy_J);
        inf.constant = s.constant;
        return finish(inf);
      }
      return finish(s);
    }
    case Goal::kMinTime: {
      double need = 0;
      if (WhereBudgetRunsOut(plan, steady, &need) >= 0) {
        // Even each segment at its own least-energy speed does not fit: the exact need
        // (with the windows) from the least-energy schedule.
        PlanningProblem least = plan;
        least.goal = Goal::kMinEnergy;
        least.energy_capped = false;
        const Schedule e = SolvePlan(least, steady, options);
        return finish(energy_answer(e.HasAnswer() ? e.energy_J : need));
      }
      Schedule s = SolvePlan(plan, steady, options);
      if (!s.HasAnswer()) {
        // The windows may make the least energy exceed the budget after all.
        PlanningProblem least = plan;
        least.goal = Goal::kMinEnergy;
        least.energy_capped = false;
        const Schedule e = SolvePlan(least, steady, options);
        if (e.HasAnswer() && e.energy_J > plan.battery.budget_J * (1 + kEnergyTolerance))
          return finish(energy_answer(e.energy_J));
      }
      return finish(s);
    }
  }
  return finish(Schedule{});
}

}  // namespace simauv::optimize
