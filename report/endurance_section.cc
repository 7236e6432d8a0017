// The endurance-study page: range, endurance and energy per km against speed per series with
// the design point, the endurance contour over usable energy and speed, and the tables.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

#include "report/risk_section.h"
#include "report/sections.h"
#include "missions/study_io.h"

namespace simauv::report {

namespace {

constexpr std::size_t kMaxCaseRows = 300;  // rows of the all-cases table on the page
constexpr int kGridX = 81, kGridY = 61;    // the contour's resampled grid
constexpr double kSameSpeed = 1e-6;        // m/s

struct Point {
  double speed = NAN, range = NAN, endurance = NAN, energy = NAN, usable = NAN, full_range = NAN;
};

struct Series {
  std::string name;
  std::vector<Point> points;  // by speed
  double optimal_speed = NAN, optimal_range = NAN, optimal_endurance = NAN, optimal_energy = NAN;
  double usable = NAN;
  std::tuple<double, double, double, double> conditions;  // hotel, current, payload, depth
};

// Linear interpolation in a sorted table, held at the ends.
double Interp(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  const double t = (at - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] * (1 - t) + y[k] * t;
}

std::string Num(double x, int decimals) {
  return std::isfinite(x) ? fmt::format("{:.{}f}", x, decimals) : "-";
}

// Line colours (matplotlib's tab10), distinguishable in print.
const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
    "#7f7f7f", "#bcbd22", "#17becf"};
const char* Colour(std::size_t i) { return kColours[i % 10]; }

// A case's figures as the page uses them: km, h, Wh/km, kWh; NaN where not applicable.
struct CaseRow {
  int index = 0;
  std::string label, series, choice, status, message;
  double speed = NAN, range = NAN, endurance = NAN, energy = NAN, usable = NAN, optimal_speed = NAN;
  double optimal_range = NAN, full = NAN, margin = NAN, margin_pct = NAN;
  std::tuple<double, double, double, double> conditions;  // hotel, current, payload, depth
};

// From cases.csv as read (the figures as the table has them, rounded as written).
std::vector<CaseRow> CaseRows(const StudyRecord& rec) {
  std::vector<CaseRow> rows;
  for (const StudyCaseRow& c : rec.case_rows) {
    CaseRow r;
    r.index = c.index, r.label = c.label, r.series = c.series, r.choice = c.speed_choice;
    r.status = c.status, r.message = c.message;
    r.speed = c.stw_mps, r.usable = c.usable_kWh;
    r.conditions = {c.hotel_W, c.current_mps, c.payload_kg, c.depth_m};
    r.range = c.range_km, r.endurance = c.endurance_h, r.energy = c.energy_Wh_per_km;
    r.margin = c.margin_kWh, r.margin_pct = c.margin_pct;
    r.optimal_speed = c.optimal_stw_mps, r.optimal_range = c.optimal_range_km, r.full = c.full_range_km;
    rows.push_back(r);
  }
  return rows;
}

// A figure as the summary's numbers are shown: six significant digits.
std::string Figure(double x) { return std::isfinite(x) ? fmt::format("{:.6g}", x) : "-"; }

std::string ConditionsText(const std::tuple<double, double, double, double>& c) {
  return fmt::format("hotel {:.0f} W, current {:+.2f} m/s", std::get<0>(c), std::get<1>(c));
}

}  // namespace

void EnduranceSection(const SectionContext& ctx) {
  const StudyRecord rec = ReadStudyRun(ctx.run_dir);
  const std::vector<CaseRow> t = CaseRows(rec);
  const std::string study = rec.study.empty() ? std::string("endurance study") : rec.study;
  const std::string vehicle = rec.vehicle.empty() ? std::string("vehicle") : rec.vehicle;
  const double route_km = rec.case_rows.empty() ? NAN : rec.case_rows.front().route_km;
  std::optional<std::pair<double, double>> design;
  if (rec.design_point)
    design = std::make_pair(rec.design_point->stw_mps, rec.design_point->range_m / 1e3);

  // Series of fixed-speed feasible cases, in order of first appearance.
  std::vector<Series> all;
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (t[r].choice != "fixed" || !std::isfinite(t[r].range)) continue;
    const std::string& name = t[r].series;
    auto it = std::find_if(all.begin(), all.end(), [&](const Series& s) { return s.name == name; });
    if (it == all.end()) {
      Series s;
      s.name = name;
      s.usable = t[r].usable;
      s.conditions = t[r].conditions;
      s.optimal_speed = t[r].optimal_speed;
      s.optimal_range = t[r].optimal_range;
      all.push_back(s);
      it = all.end() - 1;
    }
    Point p;
    p.speed = t[r].speed;
    p.range = t[r].range;
    p.endurance = t[r].endurance;
    p.energy = t[r].energy;
    p.usable = t[r].usable;
    p.full_range = t[r].full;
    it->points.push_back(p);
  }
  std::vector<Series> series;
  for (Series& s : all) {
    if (s.points.size() < 2) continue;
    std::sort(s.points.begin(), s.points.end(),
        [](const Point& a, const Point& b) { return a.speed < b.speed; });
    // The optimum's endurance and energy per km from the range and usable energy.
    if (std::isfinite(s.optimal_range) && std::isfinite(s.optimal_speed) && s.usable > 0) {
      s.optimal_endurance = s.optimal_range / (3.6 * (s.optimal_speed + std::get<1>(s.conditions)));
      s.optimal_energy = 1e3 * s.usable / s.optimal_range;
    }
    series.push_back(s);
  }

  // --- The page's facts ---------------------------------------------------------------
  ctx.page->Heading(1, fmt::format("{} ({})", study, vehicle));
  if (!rec.description.empty()) ctx.page->Paragraph(rec.description);
  // At a glance: the route, the design point and whether it is met, the longest range, the
  // best optimal speed, how the cases ended and how far the quick model is from the full one.
  std::vector<std::pair<std::string, std::string>> facts;
  facts.push_back({"study / vehicle", fmt::format("{} / {}", study, vehicle)});
  if (std::isfinite(route_km)) facts.push_back({"route", Num(route_km, 1) + " km"});
  if (design) {
    int meets = 0, at = 0;
    for (const endurance::DesignPointCase& c : rec.design_point->at_design_speed) {
      ++at;
      if (c.feasible && c.meets_design_range) ++meets;
    }
    facts.push_back(
        {"design point", fmt::format("{:.2f} m/s for {:.0f} km: met by {} of {} series at that speed",
                             design->first, design->second, meets, at)});
  }
  if (rec.longest_range)
    facts.push_back({"longest range",
        fmt::format("{} km ({})", Num(rec.longest_range->range_m / 1e3, 1), rec.longest_range->label)});
  {
    // The optimal speed across the series: one figure when they agree, the spread otherwise.
    double lo = NAN, hi = NAN;
    int n = 0;
    for (const Series& s : series)
      if (std::isfinite(s.optimal_speed)) {
        lo = n ? std::min(lo, s.optimal_speed) : s.optimal_speed;
        hi = n ? std::max(hi, s.optimal_speed) : s.optimal_speed;
        ++n;
      }
    if (n > 0)
      facts.push_back({"optimal speed (least energy per km)",
          hi - lo < 5e-4 ? fmt::format("{} m/s in all {} series", Num(lo, 3), n)
                         : fmt::format("{} to {} m/s over {} series", Num(lo, 3), Num(hi, 3), n)});
  }
  facts.push_back({"cases", fmt::format("{}: {} ok, {} infeasible, {} failed", rec.cases, rec.ok,
                                rec.infeasible, rec.failed)});
  facts.push_back({"quick model against the full simulation",
      rec.confirmed > 0
          ? fmt::format("{} cases confirmed; largest range difference {} % (requirement {} %)",
                rec.confirmed, Figure(100 * rec.max_abs_range_difference), Figure(100 * rec.requirement))
          : std::string("no case confirmed by the full simulation")});
  facts.push_back({"quick model", rec.quick_model});
  // A study with an `uncertainty:` section: its risk figures (risk.json, risk_samples.csv).
  const RiskRun risk = ReadRisk(ctx.run_dir);
  const std::optional<double> design_speed =
      design ? std::optional<double>(design->first) : std::optional<double>();
  if (risk.present())
    for (auto& row : RiskFacts(risk, route_km, design_speed)) facts.push_back(row);
  ctx.page->Summary(facts);

  if (design) {
    std::vector<std::vector<std::string>> rows;
    for (const endurance::DesignPointCase& c : rec.design_point->at_design_speed)
      rows.push_back({c.series, c.feasible ? Figure(c.range_m / 1e3) : "-",
          c.feasible ? Figure(100 * c.range_over_design) : "-",
          c.feasible && c.meets_design_range ? "yes" : "no"});
    if (!rows.empty()) {
      ctx.page->Heading(2, fmt::format("At the design speed, {:.2f} m/s", design->first));
      ctx.page->Table({"series", "range (km)", "over the design range (%)", "meets it"}, rows);
    }
  }
  if (!series.empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const Series& s : series)
      rows.push_back({s.name, Num(s.usable, 1), ConditionsText(s.conditions), Num(s.optimal_speed, 3),
          Num(s.optimal_range, 1), Num(s.optimal_endurance, 1), Num(s.optimal_energy, 1)});
    ctx.page->Heading(2, "Optimal speed per series (least energy per km over the ground)");
    ctx.page->Table({"series", "usable (kWh)", "conditions", "v* (m/s)", "range at v* (km)",
                        "endurance at v* (h)", "energy at v* (Wh/km)"},
        rows);
  }

  // A risk study: what a planner asks first (how likely, what drives it), then the nominal plans.
  if (risk.present()) {
    RiskSection(ctx, risk, route_km, design_speed, vehicle);
    ctx.page->Heading(2, "Nominal plans: every input at its planned value");
  }

  // --- Data files ----------------------------------------------------------------------
  const std::string kSeriesData = "endurance_series.dat";
  {
    std::ostringstream d;
    d << "# one block per series (gnuplot index i): 1:stw_mps 2:range_km 3:endurance_h "
         "4:energy_Wh_per_km "
         "5:usable_kWh\n";
    for (std::size_t i = 0; i < series.size(); ++i) {
      d << "# index " << i << ": " << series[i].name << "\n";
      for (const Point& p : series[i].points)
        d << fmt::format(
            "{:.6g} {:.6g} {:.6g} {:.6g} {:.6g}\n", p.speed, p.range, p.endurance, p.energy, p.usable);
      d << "\n\n";
    }
    ctx.WriteData(kSeriesData, d.str());
  }
  const std::string kOptimalData = "endurance_optimal.dat";
  {
    std::ostringstream d;
    d << "# optimal speed per series: 1:stw_mps 2:range_km 3:endurance_h 4:energy_Wh_per_km\n";
    for (const Series& s : series)
      if (std::isfinite(s.optimal_range))
        d << fmt::format("{:.6g} {:.6g} {:.6g} {:.6g}\n", s.optimal_speed, s.optimal_range,
            s.optimal_endurance, s.optimal_energy);
    ctx.WriteData(kOptimalData, d.str());
  }
  const std::string kFullData = "endurance_full.dat";
  std::vector<std::vector<std::string>> confirmed_rows;
  int full_points = 0;
  {
    std::ostringstream d;
    d << "# confirmed cases: 1:stw_mps 2:quick_range_km 3:full_range_km 4:case\n";
    for (std::size_t r = 0; r < t.size(); ++r) {
      const double full = t[r].full;
      if (!std::isfinite(full)) continue;
      const bool on_a_line = std::any_of(series.begin(), series.end(), [&](const Series& x) {
        return x.conditions == t[r].conditions && std::abs(x.usable - t[r].usable) < 1e-9;
      });
      if (on_a_line) {
        d << fmt::format("{:.6g} {:.6g} {:.6g} {}\n", t[r].speed, t[r].range, full, t[r].index);
        ++full_points;
      }
      confirmed_rows.push_back({std::to_string(t[r].index), t[r].label, Num(t[r].speed, 3),
          Num(t[r].range, 1), Num(full, 1), Num(100 * (full / t[r].range - 1), 2)});
    }
    ctx.WriteData(kFullData, d.str());
  }
  const std::string kDesignData = "endurance_design.dat";
  if (design)
    ctx.WriteData(kDesignData, fmt::format("# design point: 1:stw_mps 2:range_km\n{:.6g} {:.6g}\n",
                                   design->first, design->second));

  FigureSpec s;
  s.width_px = ctx.options.width_px;
  s.height_px = ctx.options.height_px;
  s.xlabel = "speed through the water (m/s)";
  const std::string title_suffix = fmt::format(" ({})", vehicle);
  auto series_plot = [&](int column) {
    std::string p;
    for (std::size_t i = 0; i < series.size(); ++i)
      p += fmt::format(
          "{}'{}' index {} using 1:{} with linespoints lw 2 pt 7 ps 0.6 lc rgb '{}' title {}",
          i ? ", " : "", kSeriesData, i, column, Colour(i), GnuplotQuote(series[i].name));
    return p;
  };
  const bool any_full = full_points > 0;
  const bool any_optimal = std::any_of(
      series.begin(), series.end(), [](const Series& x) { return std::isfinite(x.optimal_range); });

  if (!series.empty()) {
    // Range against speed.
    s.name = "endurance_range";
    s.title = "Range against transit speed per battery, design point marked" + title_suffix;
    s.ylabel = "range (km)";
    s.alt =
        "Line plot of range against speed for each battery series, with the design point and the route "
        "length";
    s.caption =
        "Range by the quick steady model, one line per series; crosses mark each series' optimal speed"
        "; the triangle is the design point" +
        std::string(any_full ? "; diamonds are the full closed-loop simulation of the confirmed cases "
                               "flown in a series' conditions"
                             : "") +
        "; the dashed line is the route length.";
    s.data_files = {kSeriesData, kOptimalData, kFullData};
    std::string cmd = "set key inside bottom right\nset yrange [0:*]\n";
    if (std::isfinite(route_km))
      cmd += fmt::format(
          "set arrow from graph 0, first {0} to graph 1, first {0} nohead dt 2 lw 1.5 lc rgb '#555555'\n"
          "set label 'route {0:.0f} km' at graph 0.02, first {0} offset 0,0.7 tc rgb '#555555'\n",
          route_km);
    cmd += "plot " + series_plot(2);
    if (any_optimal)
      cmd +=
          fmt::format(", '{}' using 1:2 with points pt 2 ps 2 lw 2 lc rgb 'black' title 'optimal speed'",
              kOptimalData);
    if (any_full)
      cmd += fmt::format(
          ", '{}' using 1:3 with points pt 12 ps 2 lw 2 lc rgb '#c0392b' title 'full simulation'",
          kFullData);
    if (design) {
      s.data_files.push_back(kDesignData);
      cmd += fmt::format(", '{}' using 1:2 with points pt 9 ps 2.5 lc rgb 'black' title {}", kDesignData,
          GnuplotQuote(
              fmt::format("design point {:.1f} m/s, {:.0f} km", design->first, design->second)));
    }
    s.commands = cmd + "\n";
    ctx.AddFigure(s);

    // Endurance against speed.
    s.name = "endurance_endurance";
    s.title = "Endurance against transit speed per battery" + title_suffix;
    s.ylabel = "endurance (h)";
    s.alt = "Line plot of endurance against speed for each battery series";
    s.data_files = {kSeriesData, kOptimalData};
    cmd = "set bmargin 8\nset key outside bottom center horizontal\nset yrange [0:*]\n";
    if (design)
      cmd += fmt::format(
          "set arrow from {0}, graph 0 to {0}, graph 1 nohead dt 2 lw 1.5 lc rgb '#555555'\n"
          "set label 'design speed' at {0}, graph 0.95 offset 0.5,0 tc rgb '#555555'\n",
          design->first);
    cmd += "plot " + series_plot(3);
    if (any_optimal)
      cmd +=
          fmt::format(", '{}' using 1:3 with points pt 2 ps 2 lw 2 lc rgb 'black' title 'optimal speed'",
              kOptimalData);
    // The time the route takes, when every series flies in the same current.
    bool same_current = true;
    for (const Series& x : series)
      same_current = same_current && std::get<1>(x.conditions) == std::get<1>(series[0].conditions);
    if (same_current && std::isfinite(route_km))
      cmd += fmt::format(
          ", {0} / (3.6 * (x + ({1}))) with lines dt 3 lw 2 lc rgb '#555555' title 'time the {0:.0f} km "
          "route takes'",
          route_km, std::get<1>(series[0].conditions));
    s.commands = cmd + "\n";
    s.caption =
        "Endurance (usable energy over battery power) by the quick model; a series above the dotted "
        "curve "
        "can fly the whole route at that speed.";
    ctx.AddFigure(s);

    // Energy per km, one line per distinct set of conditions (capacity does not change it).
    std::vector<std::size_t> distinct;
    for (std::size_t i = 0; i < series.size(); ++i) {
      bool seen = false;
      for (std::size_t k : distinct) seen = seen || series[k].conditions == series[i].conditions;
      if (!seen) distinct.push_back(i);
    }
    s.name = "endurance_energy";
    s.title = "Energy per kilometre over the ground against transit speed" + title_suffix;
    s.ylabel = "energy per distance (Wh/km)";
    s.alt = "Line plot of energy per kilometre against speed, with the optimal speed marked";
    s.data_files = {kSeriesData, kOptimalData};
    cmd = "set key inside top center\n";
    cmd += "plot ";
    for (std::size_t j = 0; j < distinct.size(); ++j)
      cmd +=
          fmt::format("{}'{}' index {} using 1:4 with linespoints lw 2 pt 7 ps 0.6 lc rgb '{}' title {}",
              j ? ", " : "", kSeriesData, distinct[j], Colour(j),
              GnuplotQuote(ConditionsText(series[distinct[j]].conditions)));
    if (any_optimal)
      cmd += fmt::format(
          ", '{}' using 1:4 with points pt 2 ps 2 lw 2 lc rgb 'black' title 'optimal speed (least "
          "Wh/km)'",
          kOptimalData);
    s.commands = cmd + "\n";
    s.caption =
        "Battery energy per kilometre over the ground, hotel load included; it does not depend on the "
        "battery, so series that differ only in capacity share one line.";
    ctx.AddFigure(s);
  } else {
    ctx.notes->push_back(
        "No series of fixed-speed cases with two or more speeds: the range, endurance and energy "
        "figures are left out.");
  }

  // --- The endurance contour: the condition group with the most series ------------------
  std::map<std::tuple<double, double, double, double>, std::vector<const Series*>> groups;
  for (const Series& x : series) groups[x.conditions].push_back(&x);
  const std::vector<const Series*>* group = nullptr;
  for (const auto& [k, v] : groups)
    if (!group || v.size() > group->size()) group = &v;
  std::vector<double> speeds, usable;
  std::vector<std::vector<double>> endurance;  // [row: usable][column: speed]
  if (group && group->size() >= 2) {
    for (const Point& p : group->front()->points) {
      bool everywhere = true;
      for (const Series* x : *group)
        everywhere = everywhere && std::any_of(x->points.begin(), x->points.end(), [&](const Point& q) {
          return std::abs(q.speed - p.speed) < kSameSpeed;
        });
      if (everywhere) speeds.push_back(p.speed);
    }
    std::vector<const Series*> rows(group->begin(), group->end());
    std::sort(rows.begin(), rows.end(),
        [](const Series* a, const Series* b) { return a->usable < b->usable; });
    for (const Series* x : rows) {
      if (!usable.empty() && std::abs(x->usable - usable.back()) < 1e-9) continue;
      usable.push_back(x->usable);
      std::vector<double> row;
      for (double sp : speeds)
        for (const Point& q : x->points)
          if (std::abs(q.speed - sp) < kSameSpeed) row.push_back(q.endurance);
      endurance.push_back(row);
    }
  }
  if (usable.size() >= 2 && speeds.size() >= 2) {
    // Resampled on a regular grid (gnuplot's image needs one): exact in usable energy (the
    // figures are linear in it), linear between the study's speeds.
    std::ostringstream d;
    d << "# endurance on a regular grid: 1:stw_mps 2:usable_kWh 3:endurance_h (rows by usable "
         "energy)\n";
    for (int j = 0; j < kGridY; ++j) {
      const double u = usable.front() + (usable.back() - usable.front()) * j / (kGridY - 1);
      std::vector<double> column;
      for (std::size_t c = 0; c < speeds.size(); ++c) {
        std::vector<double> e;
        for (const auto& row : endurance) e.push_back(row[c]);
        column.push_back(Interp(usable, e, u));
      }
      for (int i = 0; i < kGridX; ++i) {
        const double v = speeds.front() + (speeds.back() - speeds.front()) * i / (kGridX - 1);
        d << fmt::format("{:.6g} {:.6g} {:.6g}\n", v, u, Interp(speeds, column, v));
      }
      d << "\n";
    }
    ctx.WriteData("endurance_grid.dat", d.str());
    // The usable energy the route needs at each speed: route x energy per km of the group.
    std::ostringstream need;
    need << "# usable energy the route needs: 1:stw_mps 2:usable_kWh\n";
    const Series& first = *group->front();
    std::vector<double> sv, ev;
    for (const Point& p : first.points) sv.push_back(p.speed), ev.push_back(p.energy);
    for (double sp : speeds)
      need << fmt::format("{:.6g} {:.6g}\n", sp, route_km * Interp(sv, ev, sp) / 1e3);
    ctx.WriteData("endurance_need.dat", need.str());
    if (design)
      ctx.WriteData("endurance_design_need.dat",
          fmt::format("# design point: 1:stw_mps 2:usable_kWh for the design range\n{:.6g} {:.6g}\n",
              design->first, design->second * Interp(sv, ev, design->first) / 1e3));
    const double emin = [&] {
      double m = INFINITY;
      for (const auto& r : endurance)
        for (double x : r) m = std::min(m, x);
      return m;
    }();
    const double emax = [&] {
      double m = 0;
      for (const auto& r : endurance)
        for (double x : r) m = std::max(m, x);
      return m;
    }();
    const double step = emax - emin > 150 ? 20 : (emax - emin > 60 ? 10 : 5);
    FigureSpec c;
    c.name = "endurance_contour";
    c.title = "Endurance contour over usable battery energy and transit speed" + title_suffix;
    c.xlabel = "speed through the water (m/s)";
    c.ylabel = "usable battery energy (kWh)";
    c.cblabel = "endurance (h)";
    c.width_px = ctx.options.width_px;
    c.height_px = ctx.options.height_px + 40;
    c.alt = "Colour map with labelled contour lines of endurance over usable energy and speed";
    c.data_files = {"endurance_grid.dat", "endurance_need.dat", "contours.dat"};
    std::string cmd = fmt::format(
        "# contour lines to a table first, then everything in 2-D\n"
        "set contour base\nunset surface\nset cntrparam levels incremental {0},{1},{2}\n"
        "set table 'contours.dat'\nsplot 'endurance_grid.dat' using 1:2:3 with lines\nunset table\n"
        "unset contour\nset surface\n"
        "set palette rgbformulae 33,13,10\nset xrange [{3}:{4}]\nset yrange [{5}:{6}]\n"
        "set bmargin 7\nset key outside bottom center horizontal\n"
        "plot 'endurance_grid.dat' using 1:2:3 with image notitle, "
        "'contours.dat' using 1:2 with lines lc rgb 'black' lw 1 title 'endurance, every {1:.0f} h', "
        "'contours.dat' using 1:2:(sprintf('%.0f h', $3)) every 40::15 with labels font ',10' notitle",
        std::floor(emin / step) * step + step, step, emax, speeds.front(), speeds.back(), usable.front(),
        usable.back());
    if (std::isfinite(route_km))
      cmd += fmt::format(
          ", 'endurance_need.dat' using 1:2 with lines lw 3 dt 2 lc rgb 'black' title 'needed for the "
          "{:.0f} km route'",
          route_km);
    if (design) {
      c.data_files.push_back("endurance_design_need.dat");
      cmd += fmt::format(
          ", 'endurance_design_need.dat' using 1:2 with points pt 9 ps 2.5 lc rgb 'black' title {}",
          GnuplotQuote(
              fmt::format("design point {:.1f} m/s, {:.0f} km", design->first, design->second)));
    }
    c.commands = cmd + "\n";
    c.caption = fmt::format(
        "Endurance by the quick model for {} over usable energy (capacity x health x cold "
        "derating x (initial SOC - reserve)) and speed; the dashed curve is the usable energy "
        "the route needs; rows at the study's {} usable energies, resampled.",
        ConditionsText(group->front()->conditions), usable.size());
    ctx.AddFigure(c);
  } else {
    ctx.notes->push_back(
        "The endurance contour needs two or more series of different usable energy at the same "
        "speeds and conditions; this study has none, so it is left out.");
  }

  if (!confirmed_rows.empty()) {
    ctx.page->Heading(2, "Quick model against the full simulation");
    ctx.page->Table(
        {"case", "label", "speed (m/s)", "quick range (km)", "full range (km)", "difference (%)"},
        confirmed_rows);
  }
  std::vector<std::vector<std::string>> rows;
  for (std::size_t r = 0; r < t.size() && r < kMaxCaseRows; ++r)
    rows.push_back({std::to_string(t[r].index), t[r].label, Num(t[r].speed, 3), Num(t[r].range, 1),
        Num(t[r].endurance, 1), Num(t[r].energy, 1), Num(t[r].margin, 1), Num(t[r].margin_pct, 1),
        t[r].status + (t[r].message.empty() ? "" : ": " + t[r].message)});
  ctx.page->BeginDetails(fmt::format("All {} cases (cases.csv)", t.size()));
  if (t.size() > kMaxCaseRows)
    ctx.page->Paragraph(
        fmt::format("The first {} of {} cases; all are in cases.csv.", kMaxCaseRows, t.size()));
  ctx.page->Table({"case", "label", "speed (m/s)", "range (km)", "endurance (h)", "energy (Wh/km)",
                      "margin (kWh)", "margin (%)", "status"},
      rows);
  ctx.page->EndDetails();
  ctx.page->BeginDetails("Configuration as run");
  ctx.page->Preformatted(ConfigurationShown(rec));
  ctx.page->EndDetails();
}

}  // namespace simauv::report
