// The simulation page: the paper's Figure 3 panels from timeseries.csv, the summary.
#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "report/sections.h"
#include "missions/input_error.h"
#include "report/text_table.h"

namespace simauv::report {

namespace {

struct Column {
  const char* name;
  int index = -1;
};

}  // namespace

void SimulationSection(const SectionContext& ctx) {
  const TextTable t = ReadTextTable(ctx.run_dir / "timeseries.csv");
  const nlohmann::json summary = ReadJson(ctx.run_dir / "summary.json");
  const std::string run = summary.value("mission", summary.value("mode", std::string("open loop")));
  const std::string vehicle = summary.value("vehicle", std::string("vehicle"));
  t.Require("t_s");
  if (t.rows.empty()) throw InputError(t.file, 0, "", "no rows", "a time history with at least one row");

  // The data file: the columns the panels use, NaN where the run has no such column.
  std::vector<Column> cols = {{"t_s"},     {"sog_mps"}, {"speed_sp_mps"}, {"north_m"},    {"east_m"},
                              {"rpm"},     {"rpm_cmd"}, {"pitch_deg"},    {"depth_m"},    {"depth_sp_m"},
                              {"roll_deg"}, {"pitch_sp_deg"}, {"stw_mps"}};
  for (Column& c : cols) c.index = t.Find(c.name);
  const std::size_t stride = std::max<std::size_t>(1, (t.rows.size() + ctx.options.max_points - 1) / ctx.options.max_points);
  std::ostringstream d;
  d << "# from " << t.file << (stride > 1 ? fmt::format(", every {}th row", stride) : std::string()) << "\n#";
  for (std::size_t k = 0; k < cols.size(); ++k) d << " " << k + 1 << ":" << cols[k].name;
  d << "\n";
  for (std::size_t r = 0; r < t.rows.size(); r += stride) {
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const double x = t.Number(r, cols[k].index);
      d << (k ? " " : "") << (std::isfinite(x) ? fmt::format("{:.6g}", x) : std::string("NaN"));
    }
    d << "\n";
  }
  ctx.WriteData("timeseries.dat", d.str());
  if (stride > 1)
    ctx.notes->push_back(fmt::format("The time history has {} rows; the figures show every {}th.", t.rows.size(), stride));
  auto has = [&](const char* name) {
    for (const Column& c : cols)
      if (std::string(c.name) == name) return c.index >= 0;
    return false;
  };

  ctx.page->Heading(1, fmt::format("{}: {}", vehicle, run));
  ctx.page->KeyValues(ScalarRows(summary, {"config", "integrator", "initial_trim"}));
  ctx.page->Heading(1, "Figure 3 panels");
  ctx.page->Paragraph("The panels of the paper's Figure 3 for this run: speed over ground, the track over ground, "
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
    const char* value;      // column shown
    const char* title;
    const char* set_point;  // its set point column, or nullptr
    const char* sp_title;
    const char* extra;      // extra settings
  };
  const Panel panels[] = {
      {"sim_speed", "Speed over ground against time", "speed over ground (m/s)", "sog_mps", "speed over ground",
       "speed_sp_mps", "set point (shaped)", ""},
      {"sim_rpm", "Propeller speed against time", "propeller speed (rpm)", "rpm", "propeller rpm", "rpm_cmd",
       "commanded rpm", ""},
      {"sim_pitch", "Pitch angle against time", "pitch (deg)", "pitch_deg", "pitch", "pitch_sp_deg",
       "pitch set point", ""},
      {"sim_depth", "Depth against time", "depth (m)", "depth_m", "depth", "depth_sp_m", "depth set point (shaped)",
       "set yrange [*:*] reverse\n"},
      {"sim_roll", "Roll angle against time", "roll (deg)", "roll_deg", "roll", nullptr, nullptr, ""},
  };
  for (const Panel& p : panels) {
    if (!has(p.value)) {
      ctx.notes->push_back(fmt::format("No {} column in timeseries.csv: the '{}' panel is left out.", p.value, p.what));
      continue;
    }
    const bool sp = p.set_point && has(p.set_point);
    FigureSpec s = spec(p.name, p.what, p.ylabel);
    std::string plot = fmt::format("plot 'timeseries.dat' using 1:{} with lines lw 2 lc rgb '#1f5fa8' title {}",
                                   col(p.value), GnuplotQuote(p.title));
    if (sp)
      plot += fmt::format(", '' using 1:{} with lines lw 1.5 dt 2 lc rgb '#c0392b' title {}", col(p.set_point),
                          GnuplotQuote(p.sp_title));
    s.commands = std::string(p.extra) + "set bmargin 6\nset key outside bottom center horizontal\n" + plot + "\n";
    s.caption = fmt::format("{} from timeseries.csv{}.", p.what, sp ? ", with the set point the loops track" : "");
    ctx.AddFigure(s);
  }
  const nlohmann::json cfg = summary.value("config", nlohmann::json::object());
  if (has("north_m") && has("east_m")) {
    FigureSpec s = spec("sim_track", "Track over ground, north against east", "north (m)");
    s.xlabel = "east (m)";
    // The mission's waypoints (summary.json config), drawn where the track should go.
    std::ostringstream wp;
    const nlohmann::json mission = cfg.value("mission", nlohmann::json::object());
    int n_wp = 0;
    if (mission.contains("waypoints") && mission["waypoints"].is_array())
      for (const auto& w : mission["waypoints"])
        if (w.contains("east_m") && w.contains("north_m")) {
          wp << w["east_m"].get<double>() << ' ' << w["north_m"].get<double>() << '\n';
          ++n_wp;
        }
    if (n_wp > 0) {
      ctx.WriteData("waypoints.dat", wp.str());
      s.data_files.push_back("waypoints.dat");
    }
    s.commands = fmt::format(
        "set size ratio -1\nset bmargin 6\nset key outside bottom center horizontal\n"
        "plot 'timeseries.dat' using {0}:{1} with lines lw 2 lc rgb '#1f5fa8' title 'track over ground', "
        "'' every ::0::0 using {0}:{1} with points pt 7 ps 1.5 lc rgb '#2e8b57' title 'start'{2}\n",
        col("east_m"), col("north_m"),
        n_wp > 0 ? ", 'waypoints.dat' using 1:2 with points pt 6 ps 2 lw 2 lc rgb '#c0392b' title 'waypoints'" : "");
    s.caption = std::string("Position over ground in the local north/east plane, equal scales; the dot is the start") +
                (n_wp > 0 ? ", the circles the mission's waypoints." : ".");
    ctx.AddFigure(s);
  }
  // What the integrator did, and the configuration as run (to repeat the run exactly).
  if (summary.contains("integrator") && summary["integrator"].is_object()) {
    ctx.page->Heading(2, "Integrator");
    std::vector<std::pair<std::string, std::string>> rows;
    for (const auto& [k, v] : summary["integrator"].items()) rows.emplace_back(k, ScalarText(v));
    ctx.page->KeyValues(rows);
  }
  if (!cfg.empty()) {
    ctx.page->Heading(2, "Configuration as run");
    ctx.page->Preformatted(cfg.dump(2));
  }
}

}  // namespace simauv::report
