// The risk part of the endurance page: range quantiles and histograms per speed, P(reserve
// kept) against speed with its sampling error, and the sensitivity ranking (issue 16, part 4).
#include "report/risk_section.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace simauv::report {

namespace {

constexpr double kSameSpeed = 1e-6;  // m/s

const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
    "#7f7f7f", "#bcbd22", "#17becf"};
const char* Colour(std::size_t i) { return kColours[i % 10]; }

std::string Num(double x, int decimals) {
  return std::isfinite(x) ? fmt::format("{:.{}f}", x, decimals) : "-";
}
std::string PlusMinus(double x, double e, int decimals) {
  if (!std::isfinite(x)) return "-";
  // Non-breaking spaces: a figure and its error stay on one line in a narrow table cell.
  return std::isfinite(e) ? fmt::format("{:.{}f}\u00a0±\u00a0{:.{}f}", x, decimals, e, decimals)
                          : Num(x, decimals);
}
std::string Percent(double p, double e) { return PlusMinus(100 * p, 100 * e, 1) + "\u00a0%"; }

// Plans by series, each sorted by speed; the series in order of first appearance.
struct PlanSeries {
  std::string name;
  std::vector<const StoredRiskPlan*> plans;
};
std::vector<PlanSeries> BySeries(const StoredRisk& risk) {
  std::vector<PlanSeries> out;
  for (const StoredRiskPlan& p : risk.plans) {
    if (!p.evaluated) continue;
    auto it =
        std::find_if(out.begin(), out.end(), [&](const PlanSeries& s) { return s.name == p.series; });
    if (it == out.end()) {
      out.push_back({p.series, {}});
      it = out.end() - 1;
    }
    it->plans.push_back(&p);
  }
  for (PlanSeries& s : out)
    std::stable_sort(s.plans.begin(), s.plans.end(),
        [](const StoredRiskPlan* a, const StoredRiskPlan* b) { return a->stw_mps < b->stw_mps; });
  return out;
}

// The series drawn as the risk-against-speed curve: the one with the most plans (first on a tie).
const PlanSeries* MainSeries(const std::vector<PlanSeries>& all) {
  const PlanSeries* best = nullptr;
  for (const PlanSeries& s : all)
    if (!best || s.plans.size() > best->plans.size()) best = &s;
  return best;
}

const StoredRiskPlan* PlanNumbered(const StoredRisk& risk, int plan) {
  for (const StoredRiskPlan& p : risk.plans)
    if (p.plan == plan) return &p;
  return nullptr;
}

// The largest driver's name and figure ("hotel load (Sobol S1 0.58 ± 0.03)").
std::string Driver(const StoredSensitivity& s) {
  if (std::isfinite(s.sobol_first))
    return fmt::format("{} (Sobol S1 {})", s.factor, PlusMinus(s.sobol_first, s.sobol_first_error, 2));
  return fmt::format("{} (Spearman {:+.2f})", s.factor, s.spearman);
}

// A round bin width (1, 2 or 5 x 10^k km) giving about `bins` bins over `span`.
double BinWidth(double span, int bins) {
  const double raw = std::max(span, 1e-9) / bins;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw) return m * decade;
  return 10 * decade;
}

}  // namespace

RiskRun ReadRisk(const std::filesystem::path& run_dir) {
  RiskRun r;
  r.risk = ReadRiskRun(run_dir);
  if (r.present()) r.samples = ReadRiskSamples(run_dir);
  return r;
}

int FocusPlan(const RiskRun& run, std::optional<double> design_stw_mps) {
  const std::vector<PlanSeries> all = BySeries(run.risk);
  const PlanSeries* main = MainSeries(all);
  if (!main) return -1;
  if (design_stw_mps)
    for (const StoredRiskPlan* p : main->plans)
      if (std::abs(p->stw_mps - *design_stw_mps) < kSameSpeed) return p->plan;
  const StoredRiskPlan* best = main->plans.front();
  for (const StoredRiskPlan* p : main->plans)
    if (p->p_reserve_kept > best->p_reserve_kept) best = p;
  return best->plan;
}

std::vector<std::pair<std::string, std::string>> RiskFacts(
    const RiskRun& run, double route_km, std::optional<double> design_stw_mps) {
  std::vector<std::pair<std::string, std::string>> facts;
  const std::vector<PlanSeries> all = BySeries(run.risk);
  const PlanSeries* main = MainSeries(all);
  if (!main) return facts;
  // P(reserve kept) across the curve's speeds: its best and its spread.
  const StoredRiskPlan* best = main->plans.front();
  const StoredRiskPlan* worst = main->plans.front();
  for (const StoredRiskPlan* p : main->plans) {
    if (p->p_reserve_kept > best->p_reserve_kept) best = p;
    if (p->p_reserve_kept < worst->p_reserve_kept) worst = p;
  }
  if (main->plans.size() >= 2)
    facts.push_back({"risk: P(reserve kept), best speed",
        fmt::format(
            "{} at {:.2f} m/s ({:.1f} to {:.1f} % over {:.2f} to {:.2f} m/s; {} samples per speed)",
            Percent(best->p_reserve_kept, best->p_reserve_kept_error), best->stw_mps,
            100 * worst->p_reserve_kept, 100 * best->p_reserve_kept, main->plans.front()->stw_mps,
            main->plans.back()->stw_mps, best->samples)});
  else
    facts.push_back({"risk: P(reserve kept)",
        fmt::format("{} at {:.2f} m/s ({} samples; one speed in this study, so no curve against "
                    "speed: sweep stw_mps for one)",
            Percent(best->p_reserve_kept, best->p_reserve_kept_error), best->stw_mps, best->samples)});
  const StoredRiskPlan* focus = PlanNumbered(run.risk, FocusPlan(run, design_stw_mps));
  if (focus) {
    const bool at_design = design_stw_mps && std::abs(focus->stw_mps - *design_stw_mps) < kSameSpeed;
    facts.push_back(
        {fmt::format("risk: range at {:.2f} m/s{}", focus->stw_mps, at_design ? " (design speed)" : ""),
            fmt::format("P5 {} km, P50 {} km, P95 {} km{}",
                PlusMinus(focus->range_p5_km, focus->range_p5_error_km, 1),
                PlusMinus(focus->range_p50_km, focus->range_p50_error_km, 1),
                PlusMinus(focus->range_p95_km, focus->range_p95_error_km, 1),
                std::isfinite(route_km) ? fmt::format(" (route {:.0f} km)", route_km) : std::string())});
    if (focus->p_stop > 0)
      facts.push_back({fmt::format("risk: P(stop) at {:.2f} m/s", focus->stw_mps),
          Percent(focus->p_stop, focus->p_stop_error)});
    if (!focus->sensitivity.empty()) {
      std::string text = Driver(focus->sensitivity.front());
      if (focus->sensitivity.size() > 1) text += ", then " + Driver(focus->sensitivity[1]);
      facts.push_back(
          {fmt::format("risk: what drives the range's spread at {:.2f} m/s", focus->stw_mps), text});
    }
  }
  // The full-mission check: each plan flown by the full model, against the quick model.
  for (const StoredRiskPlan& p : run.risk.plans)
    if (p.evaluated && p.full_samples > 0)
      facts.push_back({fmt::format("risk: full-mission check ({})", p.label),
          fmt::format(
              "P(reserve kept) {} of {} full missions at {:.2f} m/s; quick model {} on {} samples",
              Percent(p.full_p_reserve_kept, p.full_p_reserve_kept_error), p.full_samples, p.stw_mps,
              Percent(p.p_reserve_kept, p.p_reserve_kept_error), p.samples)});
  if (run.risk.navigation)
    for (const StoredNavigationScenario& sc : run.risk.navigation->scenarios)
      for (const StoredWithin& w : sc.within)
        facts.push_back({fmt::format("risk: return error <= {} m ({})", w.radius_m, sc.name),
            fmt::format("{:.1f} % (95 % Wilson {:.1f}-{:.1f} %; {} worlds, P50 return error {} m)",
                100 * w.p, 100 * w.lo, 100 * w.hi, w.worlds, Num(sc.p50_m, 1))});
  return facts;
}

void RiskSection(const SectionContext& ctx, const RiskRun& run, double route_km,
    std::optional<double> design_stw_mps, const std::string& vehicle) {
  const std::vector<PlanSeries> all = BySeries(run.risk);
  const PlanSeries* main = MainSeries(all);
  if (!main) {
    ctx.notes->push_back("risk.json has no evaluated plan: the risk figures are left out.");
    return;
  }
  const std::string title_suffix = fmt::format(" ({})", vehicle);
  ctx.page->Heading(2, "Mission risk: Monte Carlo over the uncertain inputs");
  ctx.page->Paragraph(fmt::format(
      "Each plan was flown by the quick model in {} sampled worlds (seed {}; the same samples at every "
      "speed); ranges are P5 / P50 / P95 with one sampling error, probabilities k/N with "
      "sqrt(p(1 - p)/N). The reserve is kept exactly when the range reaches the route.",
      run.risk.samples, run.risk.seed));

  // --- The table: every plan -----------------------------------------------------------
  {
    std::vector<std::vector<std::string>> rows;
    for (const StoredRiskPlan& p : run.risk.plans) {
      if (!p.evaluated) {
        rows.push_back(
            {Num(p.stw_mps, 2), p.label + " (not evaluated)", "-", "-", "-", "-", "-", "-", "-"});
        continue;
      }
      const StoredSensitivity* top = p.sensitivity.empty() ? nullptr : &p.sensitivity.front();
      rows.push_back({Num(p.stw_mps, 2), p.label, PlusMinus(p.range_p5_km, p.range_p5_error_km, 1),
          PlusMinus(p.range_p50_km, p.range_p50_error_km, 1),
          PlusMinus(p.range_p95_km, p.range_p95_error_km, 1),
          Percent(p.p_reserve_kept, p.p_reserve_kept_error),
          p.p_stop > 0 ? Percent(p.p_stop, p.p_stop_error) : "none",
          p.full_samples > 0
              ? fmt::format("{} (n = {})", Percent(p.full_p_reserve_kept, p.full_p_reserve_kept_error),
                    p.full_samples)
              : "-",
          !top ? "-"
          : std::isfinite(top->sobol_first)
              ? fmt::format("{} (S1 {:.2f})", top->factor, top->sobol_first)
              : fmt::format("{} (rho {:+.2f})", top->factor, top->spearman)});
    }
    ctx.page->Table({"speed (m/s)", "plan", "range P5 (km)", "P50 (km)", "P95 (km)", "P(reserve kept)",
                        "P(stop)", "full missions: P(reserve kept)", "largest driver"},
        rows);
  }

  // --- Range quantile band against speed -------------------------------------------------
  std::vector<const PlanSeries*> curves, singles;
  for (const PlanSeries& s : all) (s.plans.size() >= 2 ? curves : singles).push_back(&s);
  const std::string kBand = "risk_range.dat";
  {
    std::ostringstream d;
    d << "# one block per series (gnuplot index i): 1:stw_mps 2:p5_km 3:p50_km 4:p95_km 5:p5_error_km "
         "6:p50_error_km 7:p95_error_km 8:p_reserve_kept_pct 9:error_pct 10:p_stop_pct 11:error_pct "
         "12:full_p_reserve_kept_pct 13:error_pct\n";
    auto block = [&](const PlanSeries& s, std::size_t index) {
      d << "# index " << index << ": " << s.name << "\n";
      for (const StoredRiskPlan* p : s.plans)
        d << fmt::format(
            "{:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {} {}\n",
            p->stw_mps, p->range_p5_km, p->range_p50_km, p->range_p95_km, p->range_p5_error_km,
            p->range_p50_error_km, p->range_p95_error_km, 100 * p->p_reserve_kept,
            100 * p->p_reserve_kept_error, 100 * p->p_stop, 100 * p->p_stop_error,
            p->full_samples > 0 ? fmt::format("{:.6g}", 100 * p->full_p_reserve_kept) : "NaN",
            p->full_samples > 0 ? fmt::format("{:.6g}", 100 * p->full_p_reserve_kept_error) : "NaN");
      d << "\n\n";
    };
    std::size_t i = 0;
    for (const PlanSeries* s : curves) block(*s, i++);
    for (const PlanSeries* s : singles) block(*s, i++);
    ctx.WriteData(kBand, d.str());
  }
  FigureSpec f;
  f.width_px = ctx.options.width_px;
  f.height_px = ctx.options.height_px;
  f.xlabel = "speed through the water (m/s)";
  const std::string route_line =
      std::isfinite(route_km)
          ? fmt::format(
                "set arrow from graph 0, first {0} to graph 1, first {0} nohead dt 2 lw 1.5 lc rgb "
                "'#555555'\n"
                "set label 'route {0:.0f} km' at graph 0.02, first {0} offset 0,0.7 tc rgb '#555555'\n",
                route_km)
          : std::string();
  if (!curves.empty()) {
    f.name = "risk_range";
    f.title = "Range distribution against transit speed: P5 to P95 band and median" + title_suffix;
    f.ylabel = "range (km)";
    f.alt =
        "Shaded band of the 5th to 95th percentile of range against speed, the median as a line, "
        "and the route length";
    f.caption =
        "Quick model over the sampled worlds: the band holds 90 % of them (P5 to P95), the line is the "
        "median; the reserve is kept in the worlds whose range reaches the dashed route line" +
        std::string(singles.empty() ? "" : "; single plans are drawn as bars from P5 to P95 about P50") +
        ".";
    f.data_files = {kBand};
    std::string cmd =
        "set key inside bottom center horizontal\nset offsets 0.05, 0.05, 0, 0\n" + route_line;
    double lo = INFINITY, hi = -INFINITY;
    for (const PlanSeries& s : all)
      for (const StoredRiskPlan* p : s.plans)
        lo = std::min(lo, p->range_p5_km), hi = std::max(hi, p->range_p95_km);
    if (std::isfinite(route_km)) lo = std::min(lo, route_km), hi = std::max(hi, route_km);
    // Room below the lowest band for the key.
    cmd += fmt::format("set yrange [{:.6g}:{:.6g}]\n", lo - 0.35 * (hi - lo), hi + 0.08 * (hi - lo));
    cmd += "plot ";
    std::size_t i = 0;
    for (const PlanSeries* s : curves) {
      const std::string name = curves.size() > 1 ? " (" + s->name + ")" : std::string();
      cmd += fmt::format(
          "{0}'{1}' index {2} using 1:2:4 with filledcurves fc rgb '{3}' fs transparent solid 0.25 "
          "noborder "
          "title {4}, '{1}' index {2} using 1:3 with linespoints lw 2 pt 7 ps 0.7 lc rgb '{3}' title "
          "{5}",
          i ? ", " : "", kBand, i, Colour(i), GnuplotQuote("P5 to P95" + name),
          GnuplotQuote("median P50" + name));
      ++i;
    }
    for (const PlanSeries* s : singles) {
      cmd += fmt::format(
          ", '{}' index {} using 1:3:2:4 with yerrorbars lw 2 pt 9 ps 1.5 lc rgb '{}' title {}", kBand,
          i, Colour(i), GnuplotQuote(s->name + ": P5, P50, P95"));
      ++i;
    }
    f.commands = cmd + "\n";
    ctx.AddFigure(f);
  } else {
    ctx.notes->push_back(
        "The risk study has one speed per plan series: the range band and the risk against speed curve "
        "need two or more speeds (sweep stw_mps); the histogram and the sensitivity are shown.");
  }

  // --- Histograms of range, one per speed of the main series -----------------------------
  {
    std::map<int, std::vector<double>> ranges;  // plan -> feasible samples' range
    std::map<int, int> counts;                  // plan -> samples
    for (const StoredRiskSample& s : run.samples) {
      ++counts[s.plan];
      if (s.feasible && std::isfinite(s.range_km)) ranges[s.plan].push_back(s.range_km);
    }
    // At most four outlines stay readable: the slowest and fastest speeds, the focus plan and
    // the speed most likely to keep the reserve.
    const std::size_t n = main->plans.size();
    const StoredRiskPlan* focus_plan = PlanNumbered(run.risk, FocusPlan(run, design_stw_mps));
    const StoredRiskPlan* best = main->plans.front();
    for (const StoredRiskPlan* p : main->plans)
      if (p->p_reserve_kept > best->p_reserve_kept) best = p;
    std::vector<const StoredRiskPlan*> shown;
    for (const StoredRiskPlan* p : main->plans)
      if ((p == main->plans.front() || p == main->plans.back() || p == focus_plan || p == best) &&
          !ranges[p->plan].empty())
        shown.push_back(p);
    if (shown.size() < 3 && n >= 3 && !ranges[main->plans[n / 2]->plan].empty() &&
        std::find(shown.begin(), shown.end(), main->plans[n / 2]) == shown.end()) {
      shown.push_back(main->plans[n / 2]);
      std::sort(shown.begin(), shown.end(),
          [](const StoredRiskPlan* a, const StoredRiskPlan* b) { return a->stw_mps < b->stw_mps; });
    }
    if (!shown.empty()) {
      double lo = INFINITY, hi = -INFINITY;
      for (const StoredRiskPlan* p : shown)
        for (double r : ranges[p->plan]) lo = std::min(lo, r), hi = std::max(hi, r);
      const double width = BinWidth(hi - lo, 40);
      const double first = std::floor(lo / width) * width;
      const int bins = std::max(1, static_cast<int>(std::ceil((hi - first) / width + 1e-9)));
      std::ostringstream d;
      d << fmt::format(
          "# range histograms, one block per plan (gnuplot index i): 1:bin_centre_km 2:share_pct of the "
          "plan's samples in the {:g} km bin\n",
          width);
      for (std::size_t i = 0; i < shown.size(); ++i) {
        std::vector<int> h(static_cast<std::size_t>(bins), 0);
        for (double r : ranges[shown[i]->plan])
          ++h[static_cast<std::size_t>(std::clamp(static_cast<int>((r - first) / width), 0, bins - 1))];
        d << fmt::format(
            "# index {}: {:.2f} m/s, {} samples\n", i, shown[i]->stw_mps, counts[shown[i]->plan]);
        for (int b = 0; b < bins; ++b)
          d << fmt::format("{:.6g} {:.6g}\n", first + (b + 0.5) * width,
              100.0 * h[static_cast<std::size_t>(b)] / std::max(1, counts[shown[i]->plan]));
        d << "\n\n";
      }
      ctx.WriteData("risk_histogram.dat", d.str());
      f.name = "risk_histogram";
      f.title = "How far the vehicle gets: range histogram per transit speed" + title_suffix;
      f.xlabel = "range (km)";
      f.ylabel = fmt::format("share of samples per {:g} km (%)", width);
      f.alt = "Histogram outlines of the sampled range, one per speed, with the route length marked";
      f.caption = fmt::format(
          "Each outline is one speed's {} sampled worlds (share per {:g} km bin); the samples right of "
          "the dashed route line keep the reserve{}.",
          shown.front()->samples, width,
          shown.size() < n ? fmt::format(" ({} of the {} speeds shown)", shown.size(), n)
                           : std::string());
      f.data_files = {"risk_histogram.dat"};
      std::string cmd = "set key inside top left\nset yrange [0:*]\nset offsets 0, 0, graph 0.2, 0\n";
      if (std::isfinite(route_km))
        cmd += fmt::format(
            "set arrow from first {0}, graph 0 to first {0}, graph 1 nohead dt 2 lw 2 lc rgb '#333333'\n"
            "set label 'route {0:.0f} km' at first {0}, graph 0.96 offset 0.5,0 tc rgb '#333333'\n",
            route_km);
      cmd += "plot ";
      for (std::size_t i = 0; i < shown.size(); ++i)
        cmd += fmt::format(
            "{}'risk_histogram.dat' index {} using 1:2 with histeps lw 2 lc rgb '{}' title {}",
            i ? ", " : "", i, Colour(i),
            GnuplotQuote(fmt::format("{:.2f} m/s: {:.0f} % keep the reserve", shown[i]->stw_mps,
                100 * shown[i]->p_reserve_kept)));
      f.commands = cmd + "\n";
      ctx.AddFigure(f);
    }
  }

  // --- P(reserve kept) against speed --------------------------------------------------------
  if (!curves.empty()) {
    bool any_stop = false, any_full = false;
    for (const PlanSeries& s : all)
      for (const StoredRiskPlan* p : s.plans)
        any_stop = any_stop || p->p_stop > 0, any_full = any_full || p->full_samples > 0;
    f.name = "risk_reserve";
    f.title =
        "Risk against speed: probability of finishing the route with the reserve kept" + title_suffix;
    f.xlabel = "speed through the water (m/s)";
    f.ylabel = "probability (%)";
    f.alt = "Probability of keeping the reserve against speed with sampling error bars";
    f.caption = "Bars are one sampling error, sqrt(p(1 - p)/N), of the quick model's Monte Carlo" +
                std::string(any_full ? "; diamonds are the full closed-loop missions flown for the same "
                                       "sampled worlds (fewer, so wider bars)"
                                     : "") +
                std::string(any_stop ? "; the dashed line is the probability of a stop (a current the "
                                       "vehicle cannot make good)"
                                     : "") +
                ".";
    f.data_files = {kBand};
    std::string cmd =
        "set key inside bottom center\nset yrange [-2:102]\nset offsets 0.05, 0.05, 0, 0\nplot ";
    std::size_t i = 0;
    for (const PlanSeries* s : curves) {
      const std::string name = curves.size() > 1 ? " (" + s->name + ")" : std::string();
      cmd += fmt::format(
          "{}'{}' index {} using 1:8:9 with yerrorlines lw 2 pt 7 ps 0.8 lc rgb '{}' title {}",
          i ? ", " : "", kBand, i, Colour(i), GnuplotQuote("quick model" + name));
      if (any_stop)
        cmd += fmt::format(", '{}' index {} using 1:10 with lines dt 2 lw 2 lc rgb '{}' title {}", kBand,
            i, Colour(i), GnuplotQuote("P(stop)" + name));
      ++i;
    }
    const std::size_t n_blocks = curves.size() + singles.size();
    for (std::size_t b = 0; b < n_blocks && any_full; ++b)
      cmd += fmt::format(
          ", '{}' index {} using 1:12:13 with yerrorbars lw 2 pt 12 ps 2 lc rgb '#c0392b' title {}",
          kBand, b, b == 0 ? "'full missions'" : "''");
    f.commands = cmd + "\n";
    ctx.AddFigure(f);
  }

  // --- Sensitivity of the focus plan ------------------------------------------------------
  const StoredRiskPlan* focus = PlanNumbered(run.risk, FocusPlan(run, design_stw_mps));
  if (focus && !focus->sensitivity.empty()) {
    const bool sobol = std::isfinite(focus->sensitivity.front().sobol_first);
    std::ostringstream d;
    d << "# sensitivity, most influential first: 1:factor 2:sobol_first 3:error 4:sobol_total 5:error "
         "6:spearman\n";
    for (const StoredSensitivity& s : focus->sensitivity)
      d << fmt::format("\"{}\" {:.6g} {:.6g} {:.6g} {:.6g} {:.6g}\n", s.factor, s.sobol_first,
          s.sobol_first_error, s.sobol_total, s.sobol_total_error, s.spearman);
    ctx.WriteData("risk_sensitivity.dat", d.str());
    f.name = "risk_sensitivity";
    f.title =
        fmt::format("What drives the spread of range at {:.2f} m/s", focus->stw_mps) + title_suffix;
    f.xlabel = "uncertain input, most influential first (-)";
    f.ylabel = "index or correlation (-)";
    f.alt =
        "Bar chart of the Sobol indices and the Spearman correlation of each uncertain input with range";
    f.caption =
        std::string(sobol ? "S1: the share of the range's variance the input explains alone; ST: with "
                            "its interactions (bars: one sampling error); "
                          : "") +
        "Spearman: the rank correlation of the input with the range (negative: more of it, less "
        "range).";
    f.data_files = {"risk_sensitivity.dat"};
    double rho_min = 0;
    for (const StoredSensitivity& s : focus->sensitivity) rho_min = std::min(rho_min, s.spearman);
    std::string cmd = fmt::format(
        "set style data histogram\nset style histogram errorbars gap 1.5 lw 1.5\n"
        "set style fill solid 0.85 border -1\nset boxwidth 0.9\nset xtics nomirror rotate by 25 right\n"
        "set bmargin 7\n"
        "set grid ytics\nset yrange [{}:1.15]\nset key inside top right horizontal\n"
        "set arrow from graph 0, first 0 to graph 1, first 0 nohead lc rgb 'black'\nplot ",
        rho_min < 0 ? "-1" : "0");
    if (sobol)
      cmd +=
          "'risk_sensitivity.dat' using 2:3:xtic(1) lc rgb '#1f77b4' title 'first-order Sobol S1', "
          "'' using 4:5 lc rgb '#9ecae1' title 'total Sobol ST', "
          "'' using 6:(0) lc rgb '#ff7f0e' title 'Spearman rho'";
    else cmd += "'risk_sensitivity.dat' using 6:(0):xtic(1) lc rgb '#ff7f0e' title 'Spearman rho'";
    f.commands = cmd + "\n";
    ctx.AddFigure(f);
    std::vector<std::vector<std::string>> rows;
    for (const StoredSensitivity& s : focus->sensitivity)
      rows.push_back({s.factor, PlusMinus(s.sobol_first, s.sobol_first_error, 3),
          PlusMinus(s.sobol_total, s.sobol_total_error, 3), fmt::format("{:+.3f}", s.spearman)});
    ctx.page->Heading(3, fmt::format("Sensitivity at {:.2f} m/s ({})", focus->stw_mps, focus->label));
    ctx.page->Table({"input", "Sobol S1", "Sobol ST", "Spearman rho"}, rows);
  }

  // --- Navigation: back to the recovery point ---------------------------------------------
  if (run.risk.navigation) {
    const StoredNavigation& n = *run.risk.navigation;
    ctx.page->Heading(3, "Navigation: the return error at the recovery point");
    ctx.page->Paragraph(fmt::format(
        "{} worlds of the instruments' errors (sensors.yaml; world j has navigation seed {} + j), the "
        "navigation filter replayed over {} flown once on the truth ({:.1f} km, {:.1f} h; its true end "
        "{} m from the recovery point). The return error is the estimated minus the true position "
        "at the end: a vehicle homing on its estimate comes back that far off. Steering on its "
        "estimate, the vehicle's true end is the flight's less the return error (the last "
        "waypoint's acceptance radius included). Probabilities with their 95 % Wilson interval.",
        n.samples, n.seed, n.mission_name, n.track_length_km, n.track_duration_h,
        Num(n.flight_end_to_recovery_m, 1)));
    std::vector<std::vector<std::string>> rows;
    for (const StoredNavigationScenario& sc : n.scenarios) {
      std::string within;
      for (const StoredWithin& w : sc.within)
        within += fmt::format("{}{} m: {:.1f} % ({:.1f}-{:.1f} %)", within.empty() ? "" : "; ",
            w.radius_m, 100 * w.p, 100 * w.lo, 100 * w.hi);
      std::string captured;
      for (const StoredWithin& w : sc.captured)
        captured += fmt::format("{}{} m: {:.1f} % ({:.1f}-{:.1f} %)", captured.empty() ? "" : "; ",
            w.radius_m, 100 * w.p, 100 * w.lo, 100 * w.hi);
      rows.push_back({sc.name, Num(sc.mean_error_m, 1), Num(sc.p5_m, 1),
          PlusMinus(sc.p50_m, sc.p50_error_m, 1), PlusMinus(sc.p95_m, sc.p95_error_m, 1),
          Num(sc.max_m, 1), Num(sc.mean_fixes, 0), within,
          captured.empty() ? "-"
                           : fmt::format("P50 {} m; {}", Num(sc.end_to_recovery_p50_m, 1), captured)});
    }
    ctx.page->Table(
        {"navigation", "mean (m)", "P5 (m)", "P50 (m)", "P95 (m)", "max (m)", "fixes",
            "P(return error <= r)", "steering on the estimate: end to the recovery point, P(<= r)"},
        rows);
  }
}

}  // namespace simauv::report
