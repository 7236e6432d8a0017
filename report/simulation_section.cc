// The simulation page: the paper's Figure 3 panels from timeseries.csv, the summary.
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "core/units.h"
#include "missions/mission_result_io.h"
#include "missions/time_series_log.h"
#include "report/sections.h"

namespace simauv::report {

namespace {

struct Column {
  const char* name;
  int index = -1;
};

using Rows = std::vector<std::pair<std::string, std::string>>;

std::string Number(double x, const char* unit) {
  if (!std::isfinite(x)) return "-";
  return fmt::format("{:.6g}{}{}", x, *unit ? " " : "", unit);
}

// The stored summary as label / value rows, units in the value.
Rows SummaryRows(const StoredSimulation& s) {
  const RunSummary& r = s.summary;
  const RunExtremes& e = r.extremes;
  Rows rows = {{"status", s.status}, {"stop reason", r.stop_reason}};
  if (!r.message.empty()) rows.emplace_back("message", r.message);
  if (!s.navigation_mode.empty()) rows.emplace_back("navigation mode", s.navigation_mode);
  rows.emplace_back("duration", Number(r.duration_s, "s"));
  if (r.has_samples) {
    rows.emplace_back("distance over ground", Number(r.distance_over_ground_m, "m"));
    rows.emplace_back("distance through water", Number(r.distance_through_water_m, "m"));
    rows.emplace_back("energy", Number(r.final_state.energy_J / kJPerWh, "Wh"));
    rows.emplace_back("final state of charge", Number(r.final_state.soc, ""));
    if (!s.open_loop)
      rows.emplace_back("final position (north, east, depth)",
          fmt::format("{}, {}, {}", Number(r.final_state.north_m, "m"),
              Number(r.final_state.east_m, "m"), Number(r.final_state.depth_m, "m")));
    if (s.final_position_geo)
      rows.emplace_back("final position (latitude, longitude)",
          fmt::format("{:.7f}, {:.7f} deg", s.final_position_geo->latitude_deg,
              s.final_position_geo->longitude_deg));
    if (r.waypoints_reached >= 0)
      rows.emplace_back("waypoints reached", std::to_string(r.waypoints_reached));
  }
  rows.emplace_back(
      "depth range", fmt::format("{} to {}", Number(e.min_depth_m, "m"), Number(e.max_depth_m, "m")));
  rows.emplace_back("pitch range", fmt::format("{} to {}", Number(e.min_pitch_rad * kDegPerRad, "deg"),
                                       Number(e.max_pitch_rad * kDegPerRad, "deg")));
  rows.emplace_back("max |roll|", Number(e.max_abs_roll_rad * kDegPerRad, "deg"));
  if (!s.open_loop) rows.emplace_back("max |cross-track|", Number(e.max_abs_cross_track_m, "m"));
  rows.emplace_back("max plane rate",
      fmt::format("{} ({})", Number(e.max_plane_rate_radps.value * kDegPerRad, "deg/s"),
          e.max_plane_rate_radps.plane));
  rows.emplace_back(
      "max plane angle", fmt::format("{} ({})", Number(e.max_plane_angle_rad.value * kDegPerRad, "deg"),
                             e.max_plane_angle_rad.plane));
  if (r.dive_climb) {
    const DiveClimbMetrics& d = r.dive_climb->metrics;
    if (!d.valid) {
      rows.emplace_back("dive and climb", d.message);
    } else {
      rows.emplace_back("dive / climb rate (Table 2)",
          fmt::format("{} / {}", Number(d.dive_rate_mps, "m/s"), Number(d.climb_rate_mps, "m/s")));
      rows.emplace_back("dive / climb trajectory",
          fmt::format("{} / {}", Number(d.dive_trajectory_rad * kDegPerRad, "deg"),
              Number(d.climb_trajectory_rad * kDegPerRad, "deg")));
      rows.emplace_back("max dive / climb pitch",
          fmt::format("{} / {}", Number(d.max_dive_pitch_rad * kDegPerRad, "deg"),
              Number(d.max_climb_pitch_rad * kDegPerRad, "deg")));
    }
  }
  if (r.steady && r.steady->samples > 0) {
    const SteadyMeans& m = *r.steady;
    rows.emplace_back(fmt::format("steady from {} s (Table 1)", m.from_s),
        fmt::format("SOG {}, STW {}, {} rpm, pitch {}, {}", Number(m.sog_mps, "m/s"),
            Number(m.stw_mps, "m/s"), Number(m.rpm, ""), Number(m.pitch_rad * kDegPerRad, "deg"),
            Number(m.electrical_power_W, "W")));
  }
  if (s.initial_trim)
    rows.emplace_back("initial trim",
        fmt::format("{}, {} rpm, pitch {}", Number(s.initial_trim->stw_mps, "m/s"),
            Number(s.initial_trim->rpm, ""), Number(s.initial_trim->pitch_rad * kDegPerRad, "deg")));
  rows.emplace_back("wall time", fmt::format("{} ({} x real time)", Number(r.wall_time_s, "s"),
                                     Number(std::round(r.RealTimeFactor()), "")));
  return rows;
}

Rows IntegratorRows(const StoredSimulation& s) {
  const IntegratorStats& i = s.summary.integrator;
  Rows rows = {{"method", s.integrator_method}, {"steps", std::to_string(i.steps)},
      {"right-hand side evaluations", std::to_string(i.rhs_evals)},
      {"Jacobian evaluations", std::to_string(i.jacobian_evals)},
      {"nonlinear iterations", std::to_string(i.nonlinear_iters)},
      {"error test failures", std::to_string(i.error_test_fails)},
      {"convergence failures", std::to_string(i.convergence_fails)},
      {"linear setups", std::to_string(i.linear_setups)}, {"last step", Number(i.last_step_s, "s")}};
  if (!s.open_loop) rows.emplace_back("controller ticks", std::to_string(s.summary.controller_ticks));
  return rows;
}

}  // namespace

void SimulationSection(const SectionContext& ctx) {
  const CsvTable t = ReadTimeSeries(ctx.run_dir / "timeseries.csv");
  const StoredSimulation summary = ReadSimulationSummary(ctx.run_dir / "summary.json");
  const std::string run = summary.open_loop ? std::string("open loop") : summary.name;
  const std::string& vehicle = summary.vehicle;

  // The data file: the columns the panels use, NaN where the run has no such column.
  std::vector<Column> cols = {{"t_s"}, {"sog_mps"}, {"sog_sp_mps"}, {"north_m"}, {"east_m"}, {"rpm"},
      {"rpm_cmd"}, {"pitch_deg"}, {"depth_m"}, {"depth_sp_m"}, {"roll_deg"}, {"pitch_sp_deg"},
      {"stw_mps"}};
  for (Column& c : cols) c.index = t.Find(c.name);
  const std::size_t stride =
      std::max<std::size_t>(1, (t.rows.size() + ctx.options.max_points - 1) / ctx.options.max_points);
  std::ostringstream d;
  d << "# from " << t.file << (stride > 1 ? fmt::format(", every {}th row", stride) : std::string())
    << "\n#";
  for (std::size_t k = 0; k < cols.size(); ++k) d << " " << k + 1 << ":" << cols[k].name;
  d << "\n";
  for (std::size_t r = 0; r < t.rows.size(); r += stride) {
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const double x =
          cols[k].index >= 0 ? t.rows[r][cols[k].index] : std::numeric_limits<double>::quiet_NaN();
      d << (k ? " " : "") << (std::isfinite(x) ? fmt::format("{:.6g}", x) : std::string("NaN"));
    }
    d << "\n";
  }
  ctx.WriteData("timeseries.dat", d.str());
  if (stride > 1)
    ctx.notes->push_back(fmt::format(
        "The time history has {} rows; the figures show every {}th.", t.rows.size(), stride));
  auto has = [&](const char* name) {
    for (const Column& c : cols)
      if (std::string(c.name) == name) return c.index >= 0;
    return false;
  };

  ctx.page->Heading(1, fmt::format("{}: {}", vehicle, run));
  ctx.page->KeyValues(SummaryRows(summary));
  ctx.page->Heading(1, "Figure 3 panels");
  ctx.page->Paragraph(
      "The panels of the paper's Figure 3 for this run: speed over ground, the track over ground, "
      "propeller rpm, pitch, depth and roll against time.");

  auto spec = [&](const std::string& name, const std::string& what, const std::string& y) {
    FigureSpec s;
    s.name = name;
    s.title = fmt::format("{} ({}, {})", what, vehicle, run);
    s.xlabel = "time (s)";
    s.ylabel = y;
    s.width_px = ctx.options.width_px;
    s.height_px = ctx.options.height_px;
    s.data_files = {"timeseries.dat"};
    s.alt = fmt::format("Line plot of {} for the {} run", what, run);
    return s;
  };
  // 1-based column of `name` in timeseries.dat.
  auto col = [&](const char* name) {
    for (std::size_t k = 0; k < cols.size(); ++k)
      if (std::string(cols[k].name) == name) return static_cast<int>(k) + 1;
    return 0;
  };
  struct Panel {
    const char* name;
    const char* what;
    const char* ylabel;
    const char* value;  // column shown
    const char* title;
    const char* set_point;  // its set point column, or nullptr
    const char* sp_title;
    const char* extra;  // extra settings
  };
  const Panel panels[] = {
      {"sim_speed", "Speed over ground against time", "speed over ground (m/s)", "sog_mps",
          "speed over ground", "sog_sp_mps", "set point (shaped)", ""},
      {"sim_rpm", "Propeller speed against time", "propeller speed (rpm)", "rpm", "propeller rpm",
          "rpm_cmd", "commanded rpm", ""},
      {"sim_pitch", "Pitch angle against time", "pitch (deg)", "pitch_deg", "pitch", "pitch_sp_deg",
          "pitch set point", ""},
      {"sim_depth", "Depth against time", "depth (m)", "depth_m", "depth", "depth_sp_m",
          "depth set point (shaped)", "set yrange [*:*] reverse\n"},
      {"sim_roll", "Roll angle against time", "roll (deg)", "roll_deg", "roll", nullptr, nullptr, ""},
  };
  for (const Panel& p : panels) {
    if (!has(p.value)) {
      ctx.notes->push_back(
          fmt::format("No {} column in timeseries.csv: the '{}' panel is left out.", p.value, p.what));
      continue;
    }
    const bool sp = p.set_point && has(p.set_point);
    FigureSpec s = spec(p.name, p.what, p.ylabel);
    std::string plot =
        fmt::format("plot 'timeseries.dat' using 1:{} with lines lw 2 lc rgb '#1f5fa8' title {}",
            col(p.value), GnuplotQuote(p.title));
    if (sp)
      plot += fmt::format(", '' using 1:{} with lines lw 1.5 dt 2 lc rgb '#c0392b' title {}",
          col(p.set_point), GnuplotQuote(p.sp_title));
    s.commands =
        std::string(p.extra) + "set bmargin 6\nset key outside bottom center horizontal\n" + plot + "\n";
    s.caption = fmt::format(
        "{} from timeseries.csv{}.", p.what, sp ? ", with the set point the loops track" : "");
    ctx.AddFigure(s);
  }
  if (has("north_m") && has("east_m")) {
    FigureSpec s = spec("sim_track", "Track over ground, north against east", "north (m)");
    s.xlabel = "east (m)";
    // The mission's waypoints (from the stored configuration), drawn where the track should go.
    std::ostringstream wp;
    for (const auto& [north_m, east_m] : summary.waypoints_ne_m) wp << east_m << ' ' << north_m << '\n';
    const bool have_wp = !summary.waypoints_ne_m.empty();
    if (have_wp) {
      ctx.WriteData("waypoints.dat", wp.str());
      s.data_files.push_back("waypoints.dat");
    }
    s.commands = fmt::format(
        "set size ratio -1\nset bmargin 6\nset key outside bottom center horizontal\n"
        "plot 'timeseries.dat' using {0}:{1} with lines lw 2 lc rgb '#1f5fa8' title 'track over "
        "ground', "
        "'' every ::0::0 using {0}:{1} with points pt 7 ps 1.5 lc rgb '#2e8b57' title 'start'{2}\n",
        col("east_m"), col("north_m"),
        have_wp
            ? ", 'waypoints.dat' using 1:2 with points pt 6 ps 2 lw 2 lc rgb '#c0392b' title 'waypoints'"
            : "");
    s.caption =
        std::string(
            "Position over ground in the local north/east plane, equal scales; the dot is the start") +
        (have_wp ? ", the circles the mission's waypoints." : ".");
    ctx.AddFigure(s);
  }
  // What the integrator did, and the configuration as run (to repeat the run exactly).
  ctx.page->Heading(2, "Integrator");
  ctx.page->KeyValues(IntegratorRows(summary));
  ctx.page->Heading(2, "Configuration as run");
  ctx.page->Preformatted(summary.configuration_text);
}

}  // namespace simauv::report
