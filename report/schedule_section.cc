// The speed-schedule page: speed and state of charge along the route from schedule.csv.
#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "missions/input_error.h"
#include "report/sections.h"
#include "report/text_table.h"

namespace simauv::report {

void ScheduleSection(const SectionContext& ctx) {
  const TextTable t = ReadTextTable(ctx.run_dir / "schedule.csv");
  const nlohmann::json summary = ReadJson(ctx.run_dir / "summary.json");
  const int id = t.Require("distance_m"), istw = t.Require("stw_mps"), isoc = t.Require("soc");
  const int isog = t.Find("sog_mps"), ipow = t.Find("power_W"), irpm = t.Find("rpm");
  if (t.rows.empty()) throw InputError(t.file, 0, "", "no rows", "a schedule with at least one row");
  const std::string name = summary.contains("configuration") && summary["configuration"].contains("name")
                               ? ScalarText(summary["configuration"]["name"])
                               : summary.value("name", std::string("speed schedule"));

  std::ostringstream d;
  d << "# from " << t.file << "\n# 1:distance_km 2:stw_mps 3:sog_mps 4:soc_pct 5:power_kW 6:rpm\n";
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double v[] = {t.Number(r, id) / 1e3, t.Number(r, istw), t.Number(r, isog), 100 * t.Number(r, isoc),
                        t.Number(r, ipow) / 1e3, t.Number(r, irpm)};
    for (int k = 0; k < 6; ++k) d << (k ? " " : "") << (std::isfinite(v[k]) ? fmt::format("{:.8g}", v[k]) : "NaN");
    d << "\n";
  }
  ctx.WriteData("schedule.dat", d.str());

  ctx.page->Heading(1, name);
  ctx.page->KeyValues(ScalarRows(summary, {"configuration", "problem"}));

  FigureSpec s;
  s.width_px = ctx.options.width_px;
  s.height_px = ctx.options.height_px;
  s.data_files = {"schedule.dat"};
  s.xlabel = "distance along the route (km)";

  s.name = "schedule_speed";
  s.title = "Speed schedule along the route: through the water and over the ground";
  s.ylabel = "speed (m/s)";
  s.alt = "Line plot of the optimised speed through the water and over the ground against distance";
  s.caption = "The optimiser's speed through the water (the set point) and the resulting speed over the ground.";
  s.commands = "set key bottom right\nplot 'schedule.dat' using 1:2 with lines lw 2 lc rgb '#1f5fa8' title 'through the water'" +
               std::string(isog >= 0 ? ", '' using 1:3 with lines lw 2 dt 2 lc rgb '#c0392b' title 'over the ground'" : "") +
               "\n";
  ctx.AddFigure(s);

  s.name = "schedule_soc";
  s.title = "State of charge along the route";
  s.ylabel = "state of charge (%)";
  s.alt = "Line plot of the battery state of charge against distance along the route";
  s.caption = "The battery's state of charge along the schedule (effective energy drawn against the capacity).";
  s.commands = "set key top right\nset yrange [0:*]\n"
               "plot 'schedule.dat' using 1:4 with lines lw 2 lc rgb '#2e8b57' title 'state of charge'\n";
  ctx.AddFigure(s);

  if (ipow >= 0) {
    s.name = "schedule_power";
    s.title = "Battery power along the route";
    s.ylabel = "battery power (kW)";
    s.alt = "Line plot of the battery power against distance along the route";
    s.caption = "Battery power, hotel load included, along the schedule.";
    s.commands = "set key top right\nset yrange [0:*]\n"
                 "plot 'schedule.dat' using 1:5 with lines lw 2 lc rgb '#8e44ad' title 'battery power'\n";
    ctx.AddFigure(s);
  }
}

}  // namespace simauv::report
