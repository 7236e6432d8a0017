// The speed-schedule page: speed, state of charge and power along the route, from the schedule record.
#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "missions/input_error.h"
#include "report/panel_grid.h"
#include "report/sections.h"
#include "missions/schedule_io.h"

namespace simauv::report {

namespace {

// The run's facts for the page: status, figures, the constant-speed comparison, the flight check.
std::vector<std::pair<std::string, std::string>> Facts(const ScheduleRecord& r) {
  std::vector<std::pair<std::string, std::string>> f = {{"problem", r.problem_file},
      {"vehicle", r.vehicle}, {"objective", r.objective}, {"solver", r.solver}, {"status", r.status},
      {"message", r.message}, {"iterations", std::to_string(r.solver_report.iterations)},
      {"solve time", fmt::format("{:.3f} s", r.solver_report.solve_wall_s)},
      {"transcription", fmt::format("{} {}, {} nodes, {} variables, {} constraints",
                            r.solver_report.scheme, r.solver_report.hessian, r.solver_report.nodes,
                            r.solver_report.variables, r.solver_report.constraints)},
      {"max constraint violation", fmt::format("{:.6g}", r.solver_report.max_constraint_violation)}};
  if (r.defect.computed)
    f.push_back({"max defect (re-integration)", fmt::format("{:.6g}", r.defect.max_defect)});
  if (r.has_answer) {
    f.push_back({"range", fmt::format("{:.3f} km", r.range_m / 1e3)});
    f.push_back({"duration", fmt::format("{:.3f} h", r.duration_s / 3600)});
    f.push_back({"energy",
        fmt::format("{:.3f} kWh of the {:.3f} kWh budget", r.energy_J / 3.6e6, r.budget_J / 3.6e6)});
    f.push_back({"final state of charge", fmt::format("{:.1f} %", 100 * r.final_soc)});
  }
  if (r.constant.feasible)
    f.push_back(
        {"best constant speed", fmt::format("{:.3f} m/s: {:.3f} km, {:.3f} kWh", r.constant.stw_mps,
                                    r.constant.range_m / 1e3, r.constant.energy_J / 3.6e6)});
  if (!r.gain_measure.empty())
    f.push_back({"gain over the constant speed (" + r.gain_measure + ")",
        fmt::format("{:.4f} %", 100 * r.gain_fraction)});
  if (r.infeasibility) f.push_back({"infeasible", r.infeasibility->message});
  if (r.flight)
    f.push_back({"6-DOF flight check",
        r.flight->ok
            ? fmt::format("{}: energy {:.3f} kWh simulated ({:+.2f} %), time {:+.2f} %, max pitch "
                          "{:.2f} deg, largest depth error {:.1f} m",
                  r.flight->method, r.flight->simulated_energy_J / 3.6e6, 100 * r.flight->energy_error,
                  100 * r.flight->duration_error, r.flight->max_pitch_deg, r.flight->depth_error_m)
            : "failed: " + r.flight->message});
  for (const std::string& n : r.notes) f.push_back({"note", n});
  return f;
}

// What a trials engineer asks of a plan first: how far, how long, how much energy, how fast,
// and whether the 6-DOF flight of it agreed.
std::vector<std::pair<std::string, std::string>> Glance(const ScheduleRecord& r) {
  std::vector<std::pair<std::string, std::string>> g = {
      {"problem / vehicle", fmt::format("{} / {}", r.name.empty() ? r.problem_file : r.name, r.vehicle)},
      {"objective", r.objective},
      {"status", r.message.empty() ? r.status : r.status + " (" + r.message + ")"}};
  if (r.infeasibility) g.push_back({"infeasible", r.infeasibility->message});
  if (!r.has_answer) return g;
  g.push_back({"range (planned)", fmt::format("{:.2f} km", r.range_m / 1e3)});
  g.push_back({"time", fmt::format("{:.2f} h", r.duration_s / 3600)});
  g.push_back(
      {"energy used", fmt::format("{:.2f} kWh of the {:.2f} kWh budget ({:.1f} %)", r.energy_J / 3.6e6,
                          r.budget_J / 3.6e6, r.budget_J > 0 ? 100 * r.energy_J / r.budget_J : NAN)});
  g.push_back({"final state of charge", fmt::format("{:.1f} %", 100 * r.final_soc)});
  // Mean speeds: over the ground the route over the time; through the water the time integral
  // of the schedule's speed through the water (trapezoids between nodes) over the time.
  double water_m = 0;
  for (std::size_t k = 1; k < r.nodes.size(); ++k)
    water_m += 0.5 * (r.nodes[k].stw_mps + r.nodes[k - 1].stw_mps) *
               (r.nodes[k].time_s - r.nodes[k - 1].time_s);
  if (r.duration_s > 0) {
    const double planned_m =
        r.nodes.empty() ? r.range_m : r.nodes.back().distance_m - r.nodes.front().distance_m;
    g.push_back({"mean speed over ground", fmt::format("{:.3f} m/s", planned_m / r.duration_s)});
    g.push_back({"mean speed through the water", fmt::format("{:.3f} m/s", water_m / r.duration_s)});
  }
  if (r.constant.feasible)
    g.push_back({"best constant speed",
        fmt::format("{:.3f} m/s: {:.2f} km{}", r.constant.stw_mps, r.constant.range_m / 1e3,
            r.gain_measure.empty()
                ? std::string()
                : fmt::format("; the schedule gains {:.3f} % ({})",
                      // below the last printed digit: 0, not "-0.000"
                      std::abs(r.gain_fraction) < 5e-6 ? 0.0 : 100 * r.gain_fraction, r.gain_measure))});
  if (r.flight) {
    const optimize::FlightCheck& f = *r.flight;
    if (f.ok) {
      g.push_back({"flown (6-DOF check)",
          fmt::format(
              "{:.2f} km in {:.2f} h using {:.2f} kWh: energy {:+.2f} %, time {:+.2f} % against the "
              "plan",
              f.distance_m / 1e3, f.simulated_duration_s / 3600, f.simulated_energy_J / 3.6e6,
              100 * f.energy_error, 100 * f.duration_error)});
      if (r.budget_J > 0 && r.has_answer)
        g.push_back({"flown energy against the budget",
            f.simulated_energy_J > r.budget_J
                ? fmt::format("{:.2f} kWh over the budget: the plan eats into the reserve",
                      (f.simulated_energy_J - r.budget_J) / 3.6e6)
                : fmt::format("{:.2f} kWh to spare", (r.budget_J - f.simulated_energy_J) / 3.6e6)});
      g.push_back({"flown max pitch / depth error",
          fmt::format("{:.2f} deg / {:.1f} m", f.max_pitch_deg, f.depth_error_m)});
    } else {
      g.push_back({"flown (6-DOF check)", "failed: " + f.message});
    }
  } else {
    g.push_back({"flown (6-DOF check)", "not run (simauv optimize --fly)"});
  }
  return g;
}

}  // namespace

void ScheduleSection(const SectionContext& ctx) {
  const ScheduleRecord r = ReadScheduleRun(ctx.run_dir);
  if (r.nodes.empty())
    throw InputError(
        (ctx.run_dir / "schedule.csv").string(), 0, "", "no rows", "a schedule with at least one row");
  const std::string name = r.name.empty() ? "speed schedule" : r.name;

  std::ostringstream d;
  d << "# from " << (ctx.run_dir / "schedule.csv").string()
    << "\n# 1:distance_km 2:stw_mps 3:sog_mps 4:soc_pct 5:power_kW 6:rpm\n";
  for (const optimize::ScheduleNode& n : r.nodes) {
    const double v[] = {n.distance_m / 1e3, n.stw_mps, n.sog_mps, 100 * n.soc, n.power_W / 1e3, n.rpm};
    for (int k = 0; k < 6; ++k)
      d << (k ? " " : "") << (std::isfinite(v[k]) ? fmt::format("{:.8g}", v[k]) : "NaN");
    d << "\n";
  }
  ctx.WriteData("schedule.dat", d.str());

  ctx.page->Heading(1, name);
  ctx.page->Summary(Glance(r));
  ctx.page->BeginDetails("All figures of the run (summary.json)");
  ctx.page->KeyValues(Facts(r));
  ctx.page->EndDetails();

  // One grid: speed, state of charge, battery power and rpm against distance along the route.
  const std::string x = "distance along the route (km)";
  auto line = [](int c, const char* colour, const char* title, const char* style) {
    return fmt::format(
        "'schedule.dat' using 1:{} with lines lw 2 {} lc rgb '{}' title '{}'", c, style, colour, title);
  };
  std::vector<GridPanel> panels = {
      {"Speed through the water and over the ground", x, "speed (m/s)", "set key bottom right\n",
          "plot " + line(2, "#1f5fa8", "through the water (set point)", "") + ", " +
              line(3, "#c0392b", "over the ground", "dt 2")},
      {"State of charge", x, "state of charge (%)", "set yrange [0:105]\n",
          "plot " + line(4, "#2e8b57", "state of charge", "")},
      {"Battery power, hotel load included", x, "battery power (kW)", "set yrange [0:*]\n",
          "plot " + line(5, "#8e44ad", "battery power", "")},
      {"Propeller speed", x, "propeller speed (rpm)", "",
          "plot " + line(6, "#444444", "propeller rpm", "")}};
  FigureSpec s = GridFigure("schedule_grid", fmt::format("Speed schedule along the route: {}", name), x,
      panels, GridGeometry::For(ctx.options.width_px, true));
  s.data_files = {"schedule.dat"};
  s.alt =
      "Four plots against distance along the route: the optimised speed through the water and over the "
      "ground, the state of charge, the battery power and the propeller rpm";
  s.caption =
      "The optimiser's speed through the water (the set point) and the resulting speed over the ground, "
      "the "
      "battery's state of charge (effective energy drawn against the capacity), the battery power with "
      "the "
      "hotel load, and the propeller speed, along the schedule.";
  ctx.AddFigure(s);
}

}  // namespace simauv::report
