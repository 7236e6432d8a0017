// The optimize command's readable summary of a plan.
#include "cli/optimize_print.h"
#include "core/units.h"

#include <fmt/core.h>

#include <cctype>
#include <cmath>
#include <vector>

namespace simauv::cli {

namespace {

using namespace simauv::optimize;
// Below the solver's tolerance a difference is no gain (and no loss).
constexpr double kNoGain = 1e-6;

std::string Lower(std::string t) {
  for (char& ch : t) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return t;
}

void PrintSegments(const std::vector<SegmentSummary>& segments) {
  fmt::print("{:>4} {:>5} {:>9} {:>9} {:>7} {:>7} {:>7} {:>7} {:>8} {:>8}\n", "leg", "way", "from km",
      "to km", "stw m/s", "sog m/s", "rpm", "kW", "h", "kWh");
  for (const SegmentSummary& g : segments)
    fmt::print("{:>4} {:>5} {:9.2f} {:9.2f} {:7.3f} {:7.3f} {:7.1f} {:7.3f} {:8.2f} {:8.3f}\n",
        g.leg + 1, g.outbound ? "out" : "home", g.from_m / 1000, g.to_m / 1000, g.stw_mps, g.sog_mps,
        g.rpm, g.power_W / 1000, g.duration_s / 3600, g.energy_J / kJPerKWh);
}

void PrintComparison(const PlanResult& r) {
  const Schedule& s = r.schedule;
  const ConstantSpeedPlan& c = s.constant;
  if (!c.feasible) {
    fmt::print("no single constant speed is feasible: {}\n", c.message);
    return;
  }
  fmt::print("best constant speed {:.3f} m/s: {:.1f} km in {:.2f} h, {:.2f} kWh", c.stw_mps,
      c.range_m / 1000, c.duration_s / 3600, c.energy_J / kJPerKWh);
  const double pct = std::abs(r.gain.fraction) < kNoGain ? 0.0 : 100 * r.gain.fraction;
  if (r.gain.objective == Objective::kMaxRange)
    fmt::print(" (the schedule goes {:.3f} % farther)\n", pct);
  else if (r.gain.objective == Objective::kMinTime)
    fmt::print(" (the schedule is {:.3f} % quicker)\n", pct);
  else fmt::print(" (the schedule uses {:.3f} % less energy)\n", pct);
}

void PrintFlight(const PlanResult& r) {
  if (!r.flight) return;
  const FlightCheck& f = *r.flight;
  if (!f.ok) {
    fmt::print("6-DOF check failed: {}\n", f.message);
    return;
  }
  fmt::print(
      "6-DOF {}: energy {:.3f} kWh simulated vs {:.3f} predicted ({:+.2f} %), time {:.2f} h vs {:.2f} h "
      "({:+.2f} %); max pitch {:.2f} deg, largest depth error {:.1f} m\n",
      f.method, f.simulated_energy_J / kJPerKWh, f.predicted_energy_J / kJPerKWh, 100 * f.energy_error,
      f.simulated_duration_s / 3600, f.predicted_duration_s / 3600, 100 * f.duration_error,
      f.max_pitch_deg, f.depth_error_m);
  if (r.flown_over_budget_J > 0)
    fmt::print(
        "note: flown, the schedule needs {:.2f} kWh more than the {:.2f} kWh budget: it would eat into "
        "the "
        "reserve; plan with a reserve of at least that much more, or a smaller budget\n",
        r.flown_over_budget_J / kJPerKWh, r.schedule.budget_J / kJPerKWh);
}

}  // namespace

void PrintPlan(const PlanResult& r, const std::string& problem_name, const std::string& vehicle,
    Objective objective, SolverKind solver) {
  const Schedule& s = r.schedule;
  const std::string how =
      s.solver.nodes == 0 ? ""
                          : fmt::format(" ({}, {} {}{})", s.solver.scheme, s.solver.nodes,
                                solver == SolverKind::kIpopt ? "nodes" : "pieces",
                                s.solver.hessian.empty() ? "" : ", " + s.solver.hessian + " Hessian");
  fmt::print("{}: {} on {}, {}{}\n", problem_name.empty() ? "speed schedule" : problem_name,
      ObjectiveName(objective), vehicle, SolverName(solver), how);
  // The solver's own words only when they add to the status ("optimal: Ipopt: optimal" does not).
  const std::string status = PlanStatusName(s.status);
  const bool says_the_same = Lower(s.message).rfind(Lower(SolverName(solver)) + ": " + status, 0) == 0;
  fmt::print("status: {}{}\n", status,
      s.message.empty() ? ""
      : says_the_same   ? s.message.substr(s.message.find(status) + status.size())
                        : ": " + s.message);
  if (s.HasAnswer()) {
    fmt::print(
        "{} iterations, {:.3f} s; {:.1f} km in {:.2f} h, {:.2f} kWh of the {:.2f} kWh budget, final SOC "
        "{:.1f} %\n",
        s.solver.iterations, s.solver.solve_wall_s, s.range_m / 1000, s.duration_s / 3600,
        s.energy_J / kJPerKWh, s.budget_J / kJPerKWh, 100 * s.final_soc);
    PrintSegments(r.segments);
    PrintComparison(r);
    if (s.defect.computed)
      fmt::print(
          "re-integration between nodes: max defect {:.2e} (energy {:.3g} Wh, time {:.3g} s); motor "
          "torque limit "
          "exceeded by {:.3g} N m, power ceiling by {:.3g} W\n",
          s.defect.max_defect, s.defect.max_energy_defect_J / kJPerWh, s.defect.max_time_defect_s,
          s.defect.max_torque_violation_Nm, s.defect.max_power_violation_W);
    for (const std::string& n : s.notes) fmt::print("note: {}\n", n);
    PrintFlight(r);
  } else {
    if (!s.nodes.empty()) {
      fmt::print("the plan to the farthest point:\n");
      PrintSegments(r.segments);
    }
    for (const std::string& n : s.notes) fmt::print("note: {}\n", n);
  }
}

}  // namespace simauv::cli
