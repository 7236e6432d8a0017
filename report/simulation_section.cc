// The simulation page: the paper's Figure 3 panels from timeseries.csv, the summary.
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "core/units.h"
#include "missions/mission_result_io.h"
#include "missions/time_series_log.h"
#include "report/panel_grid.h"
#include "report/sections.h"

namespace simauv::report {

namespace {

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

// A duration as a trials engineer reads it: "48.59 h (174910 s)", "12.5 min (750 s)".
std::string Duration(double s) {
  if (!std::isfinite(s)) return "-";
  if (s >= 3 * 3600) return fmt::format("{:.2f} h ({:.0f} s)", s / 3600, s);
  if (s >= 600) return fmt::format("{:.1f} min ({:.0f} s)", s / 60, s);
  return fmt::format("{:.1f} s", s);
}

// A distance in km above 5 km, in m below.
std::string Distance(double m) {
  if (!std::isfinite(m)) return "-";
  return std::abs(m) >= 5000 ? fmt::format("{:.2f} km", m / 1e3) : fmt::format("{:.0f} m", m);
}

// The first finite value of column `c` of the time history, NaN if none.
double FirstValue(const CsvTable& t, int c) {
  if (c < 0) return std::numeric_limits<double>::quiet_NaN();
  for (const auto& row : t.rows)
    if (std::isfinite(row[c])) return row[c];
  return std::numeric_limits<double>::quiet_NaN();
}

// What a trials engineer asks first, from the stored summary (and the time history's first
// state of charge): how far, how long, how much energy, how fast, how deep, why it stopped.
Rows GlanceRows(const StoredSimulation& s, const CsvTable& t) {
  const RunSummary& r = s.summary;
  const RunExtremes& e = r.extremes;
  Rows rows = {{"vehicle / run", fmt::format("{} / {}", s.vehicle, s.open_loop ? "open loop" : s.name)},
      {"status", r.message.empty() ? s.status : s.status + ": " + r.message},
      {"stop reason", r.stop_reason.empty() ? "-" : r.stop_reason}, {"time", Duration(r.duration_s)}};
  if (!r.has_samples) return rows;
  rows.emplace_back("distance over ground", Distance(r.distance_over_ground_m));
  rows.emplace_back("distance through the water", Distance(r.distance_through_water_m));
  const double T = r.duration_s;
  if (T > 0) {
    rows.emplace_back(
        "mean speed over ground", fmt::format("{:.3f} m/s ({:.2f} kn)", r.distance_over_ground_m / T,
                                      r.distance_over_ground_m / T / kMpsPerKnot));
    rows.emplace_back("mean speed through the water",
        fmt::format("{:.3f} m/s ({:.2f} kn)", r.distance_through_water_m / T,
            r.distance_through_water_m / T / kMpsPerKnot));
  }
  const double kwh = r.final_state.energy_J / 3.6e6;
  rows.emplace_back("energy used", fmt::format("{:.3f} kWh", kwh));
  if (T > 0)
    rows.emplace_back("mean battery power", fmt::format("{:.0f} W", r.final_state.energy_J / T));
  if (r.distance_over_ground_m > 0)
    rows.emplace_back(
        "energy per km over ground", fmt::format("{:.1f} Wh/km", kwh * 1e6 / r.distance_over_ground_m));
  const double soc0 = FirstValue(t, t.Find("soc"));
  rows.emplace_back("state of charge",
      std::isfinite(soc0) ? fmt::format("{:.1f} % at the start, {:.1f} % at the end", 100 * soc0,
                                100 * r.final_state.soc)
                          : fmt::format("{:.1f} % at the end", 100 * r.final_state.soc));
  rows.emplace_back("max depth", fmt::format("{:.1f} m", e.max_depth_m));
  rows.emplace_back("min depth", fmt::format("{:.1f} m", e.min_depth_m));
  std::string surf = e.surfacings.empty() ? std::string("none") : std::to_string(e.surfacings.size());
  if (!e.surfacings.empty()) {
    double total = 0;
    for (const SurfacingEvent& ev : e.surfacings) total += ev.duration_s;
    surf += fmt::format(" (first at {}, {} at the surface in all{})", Duration(e.surfacings[0].start_s),
        Duration(total), e.surfacings.back().ended ? "" : "; still there at the end");
  }
  rows.emplace_back("surfacings", surf);
  if (r.waypoints_reached >= 0)
    rows.emplace_back(
        "waypoints reached", fmt::format("{} of {}", r.waypoints_reached, s.waypoints_ne_m.size()));
  rows.emplace_back("max |pitch| / max |roll|",
      fmt::format(
          "{:.2f} deg / {:.2f} deg", e.max_abs_pitch_rad * kDegPerRad, e.max_abs_roll_rad * kDegPerRad));
  if (!s.open_loop)
    rows.emplace_back("max |cross-track|", fmt::format("{:.1f} m", e.max_abs_cross_track_m));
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

// The time unit of a run's axes: hours above 3 h, minutes above 10 min, seconds otherwise.
struct TimeUnit {
  const char* name;
  double seconds;
};
TimeUnit TimeUnitFor(double duration_s) {
  if (duration_s > 3 * 3600) return {"h", 3600};
  if (duration_s > 600) return {"min", 60};
  return {"s", 1};
}

void SimulationSection(const SectionContext& ctx) {
  const CsvTable t = ReadTimeSeries(ctx.run_dir / "timeseries.csv");
  const StoredSimulation summary = ReadSimulationSummary(ctx.run_dir / "summary.json");
  const std::string run = summary.open_loop ? std::string("open loop") : summary.name;
  const std::string& vehicle = summary.vehicle;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  // Column extents, for the display units and the depth axis.
  auto column = [&](const char* name) { return t.Find(name); };
  auto extent = [&](int c, double* lo, double* hi) {
    *lo = kNaN, *hi = kNaN;
    if (c < 0) return;
    for (const auto& row : t.rows)
      if (std::isfinite(row[c])) {
        *lo = std::isfinite(*lo) ? std::min(*lo, row[c]) : row[c];
        *hi = std::isfinite(*hi) ? std::max(*hi, row[c]) : row[c];
      }
  };
  double t_lo, t_hi, n_lo, n_hi, e_lo, e_hi, w_lo, w_hi;
  extent(column("t_s"), &t_lo, &t_hi);
  extent(column("north_m"), &n_lo, &n_hi);
  extent(column("east_m"), &e_lo, &e_hi);
  extent(column("energy_Wh"), &w_lo, &w_hi);
  for (const auto& [north_m, east_m] : summary.waypoints_ne_m) {
    n_lo = std::isfinite(n_lo) ? std::min(n_lo, north_m) : north_m;
    n_hi = std::isfinite(n_hi) ? std::max(n_hi, north_m) : north_m;
    e_lo = std::isfinite(e_lo) ? std::min(e_lo, east_m) : east_m;
    e_hi = std::isfinite(e_hi) ? std::max(e_hi, east_m) : east_m;
  }
  const TimeUnit tu = TimeUnitFor(std::isfinite(t_hi) ? t_hi - std::min(t_lo, 0.0) : 0);
  const double track_extent = std::max(n_hi - n_lo, e_hi - e_lo);
  const bool km = std::isfinite(track_extent) && track_extent > 5000;
  const double track_scale = km ? 1e3 : 1;
  const char* track_unit = km ? "km" : "m";
  const bool kwh = std::isfinite(w_hi) && w_hi >= 1000;
  const double energy_scale = kwh ? 1e3 : 1;
  const char* energy_unit = kwh ? "kWh" : "Wh";

  // The data file: the columns the panels use in display units, NaN where the run has none.
  struct Out {
    const char* name;  // as in figures/timeseries.dat
    const char* from;  // timeseries.csv column
    double scale;      // divided by
    int index = -1;
  };
  std::vector<Out> cols = {{"t", "t_s", tu.seconds}, {"sog_mps", "sog_mps", 1},
      {"sog_sp_mps", "sog_sp_mps", 1}, {"north", "north_m", track_scale},
      {"east", "east_m", track_scale}, {"rpm", "rpm", 1}, {"rpm_cmd", "rpm_cmd", 1},
      {"pitch_deg", "pitch_deg", 1}, {"depth_m", "depth_m", 1}, {"depth_sp_m", "depth_sp_m", 1},
      {"roll_deg", "roll_deg", 1}, {"pitch_sp_deg", "pitch_sp_deg", 1}, {"stw_mps", "stw_mps", 1},
      {"energy", "energy_Wh", energy_scale}, {"soc_pct", "soc", 0.01}, {"t_s", "t_s", 1}};
  for (Out& c : cols) c.index = t.Find(c.from);
  const std::size_t stride =
      std::max<std::size_t>(1, (t.rows.size() + ctx.options.max_points - 1) / ctx.options.max_points);
  std::ostringstream d;
  d << "# from " << t.file << (stride > 1 ? fmt::format(", every {}th row", stride) : std::string())
    << fmt::format("; time in {}, track in {}, energy in {}", tu.name, track_unit, energy_unit) << "\n#";
  for (std::size_t k = 0; k < cols.size(); ++k) d << " " << k + 1 << ":" << cols[k].name;
  d << "\n";
  for (std::size_t r = 0; r < t.rows.size(); r += stride) {
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const double x = cols[k].index >= 0 ? t.rows[r][cols[k].index] / cols[k].scale : kNaN;
      d << (k ? " " : "") << (std::isfinite(x) ? fmt::format("{:.7g}", x) : std::string("NaN"));
    }
    d << "\n";
  }
  ctx.WriteData("timeseries.dat", d.str());
  if (stride > 1)
    ctx.notes->push_back(fmt::format(
        "The time history has {} rows; the figures show every {}th.", t.rows.size(), stride));
  auto has = [&](const char* name) {
    for (const Out& c : cols)
      if (std::string(c.name) == name) return c.index >= 0;
    return false;
  };
  // 1-based column of `name` in timeseries.dat.
  auto col = [&](const char* name) {
    for (std::size_t k = 0; k < cols.size(); ++k)
      if (std::string(cols[k].name) == name) return static_cast<int>(k) + 1;
    return 0;
  };

  ctx.page->Heading(1, fmt::format("{}: {}", vehicle, run));
  ctx.page->Summary(GlanceRows(summary, t));
  ctx.page->BeginDetails("All summary figures (summary.json)");
  ctx.page->KeyValues(SummaryRows(summary));
  ctx.page->EndDetails();

  // --- The paper's Figure 3 as one grid, with energy and state of charge -----------------
  const GridGeometry grid = GridGeometry::For(ctx.options.width_px);
  const std::string time_label = fmt::format("time ({})", tu.name);
  const char* kBlue = "#1f5fa8";
  const char* kRed = "#c0392b";
  std::vector<GridPanel> panels;
  auto line = [&](const char* value, const char* title, const char* colour, const char* style) {
    return fmt::format("'timeseries.dat' using 1:{} with lines {} lc rgb '{}' title {}", col(value),
        style, colour, GnuplotQuote(title));
  };
  auto time_panel = [&](const std::string& title, const std::string& ylabel, const char* value,
                        const char* what, const char* set_point, const char* sp_what,
                        const std::string& settings = "") {
    if (!has(value)) {
      ctx.notes->push_back(
          fmt::format("No {} column in timeseries.csv: the '{}' panel is left out.", value, title));
      return;
    }
    std::string plot = "plot " + line(value, what, kBlue, "lw 2");
    if (set_point && has(set_point)) plot += ", " + line(set_point, sp_what, kRed, "lw 1.5 dt 2");
    panels.push_back({title, time_label, ylabel, settings, plot});
  };
  time_panel(
      "Speed over ground", "speed (m/s)", "sog_mps", "over ground", "sog_sp_mps", "set point (shaped)");
  if (!panels.empty() && has("stw_mps"))
    panels.back().plot += ", " + line("stw_mps", "through the water", "#7f7f7f", "lw 1");
  if (has("north") && has("east")) {
    // Equal scales filling the panel: the range of the longer extent (with room for the key
    // above the track), the other widened to the panel's aspect about its centre.
    const double aspect = grid.row_px / grid.CellWidthPx();  // height over width of the plot area
    double ex = (e_hi - e_lo) / track_scale, ny = (n_hi - n_lo) / track_scale;
    const double ec = 0.5 * (e_hi + e_lo) / track_scale;
    double nc = 0.5 * (n_hi + n_lo) / track_scale;
    ex = std::max(ex, 1e-3), ny = std::max(ny, 1e-3);
    ex *= 1.12, ny *= 1.3, nc += 0.1 * ny / 1.3;  // margins; the key's room on top
    if (ny / ex > aspect) ex = ny / aspect;
    else ny = ex * aspect;
    const std::string track_ranges =
        fmt::format("set xrange [{:.6g}:{:.6g}]\nset yrange [{:.6g}:{:.6g}]\n", ec - ex / 2, ec + ex / 2,
            nc - ny / 2, nc + ny / 2);
    std::ostringstream wp;
    for (const auto& [north_m, east_m] : summary.waypoints_ne_m)
      wp << east_m / track_scale << ' ' << north_m / track_scale << '\n';
    const bool have_wp = !summary.waypoints_ne_m.empty();
    if (have_wp) ctx.WriteData("waypoints.dat", wp.str());
    panels.push_back({"Track over ground", fmt::format("east ({})", track_unit),
        fmt::format("north ({})", track_unit), "set size ratio -1\n" + track_ranges,
        fmt::format("plot 'timeseries.dat' using {0}:{1} with lines lw 2 lc rgb '{3}' title 'track', "
                    "'' every ::0::0 using {0}:{1} with points pt 7 ps 1.5 lc rgb '#2e8b57' title "
                    "'start'{2}",
            col("east"), col("north"),
            have_wp ? fmt::format(", 'waypoints.dat' using 1:2 with points pt 6 ps 1.8 lw 2 lc rgb '{}' "
                                  "title 'waypoints'",
                          kRed)
                    : "",
            kBlue)});
  } else {
    ctx.notes->push_back("No north_m/east_m columns in timeseries.csv: the track panel is left out.");
  }
  time_panel("Propeller speed", "propeller speed (rpm)", "rpm", "rpm", "rpm_cmd", "commanded");
  time_panel("Pitch", "pitch (deg)", "pitch_deg", "pitch", "pitch_sp_deg", "set point");
  {
    // Depth down, the sea surface (depth 0) always on the axis and drawn.
    double lo = kNaN, hi = kNaN, a, b;
    for (const char* c : {"depth_m", "depth_sp_m"}) {
      extent(column(c), &a, &b);
      if (std::isfinite(a)) lo = std::isfinite(lo) ? std::min(lo, a) : a;
      if (std::isfinite(b)) hi = std::isfinite(hi) ? std::max(hi, b) : b;
    }
    const double top = std::isfinite(lo) ? std::min(lo, 0.0) : 0.0;
    const double span = std::max((std::isfinite(hi) ? hi : 1.0) - top, 1.0);
    time_panel("Depth", "depth (m)", "depth_m", "depth", "depth_sp_m", "set point (shaped)",
        fmt::format(
            "set yrange [{:.6g}:{:.6g}]\nset key bottom right\n", hi + 0.3 * span, top - 0.12 * span));
    if (has("depth_m"))
      panels.back().plot += ", 0 with lines lw 1.5 lc rgb '#2a9df4' title 'sea surface'";
  }
  time_panel("Roll", "roll (deg)", "roll_deg", "roll", nullptr, nullptr);
  time_panel("Energy used", fmt::format("energy drawn ({})", energy_unit), "energy", "from the battery",
      nullptr, nullptr, "set key top left\n");
  time_panel("State of charge", "state of charge (%)", "soc_pct", "state of charge", nullptr, nullptr,
      "set offsets 0,0,graph 0.03,graph 0.15\nset key bottom left\n");

  if (!panels.empty()) {
    FigureSpec s = GridFigure(
        "sim_figure3", fmt::format("Figure 3 panels: {}, {}", vehicle, run), time_label, panels, grid);
    s.data_files = {"timeseries.dat"};
    if (!summary.waypoints_ne_m.empty() && has("north")) s.data_files.push_back("waypoints.dat");
    s.alt = fmt::format(
        "A grid of {} plots of the {} run against time in {}: ", panels.size(), run, tu.name);
    for (std::size_t k = 0; k < panels.size(); ++k) s.alt += (k ? ", " : "") + panels[k].title;
    s.caption = fmt::format(
        "The panels of the paper's Figure 3 for this run (speed over ground, track, propeller speed, "
        "pitch, depth, roll), with the energy drawn from the battery and its state of charge; time in "
        "{}, set points dashed{}{}.",
        tu.name, summary.waypoints_ne_m.empty() ? "" : ", the circles the mission's waypoints",
        has("depth_m") ? ", the sea surface (depth 0) drawn on the depth panel" : "");
    ctx.page->Heading(1, "Figure 3 panels");
    ctx.AddFigure(s);
  }

  // What the integrator did, and the configuration as run (to repeat the run exactly).
  ctx.page->BeginDetails("Integrator statistics");
  ctx.page->KeyValues(IntegratorRows(summary));
  ctx.page->EndDetails();
  ctx.page->BeginDetails("Configuration as run (to repeat the run exactly)");
  ctx.page->Preformatted(summary.configuration_text);
  ctx.page->EndDetails();
}

}  // namespace simauv::report
