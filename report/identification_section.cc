// The identification page: what the fit found and how well the model now follows the trials.
//
// What it renders (report/README.md, "Identification"): the typed result that `simauv
// identify` writes, read back through the I/O layer (missions/identification_io.h:
// ReadIdentification for report.json, ReadPredictions for predictions.csv): a summary, the
// fitted values with sigmas, the effects added with their evidence (ΔBIC, leave-one-run-out,
// significance), the confusable pairs, the residuals per channel before and after with their
// whiteness (Ljung-Box p), every logged channel measured against the model before and after
// (one grid), and the steady rows with their measurement error bars.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "missions/identification_io.h"
#include "report/chi_square.h"
#include "report/panel_grid.h"
#include "report/sections.h"

namespace simauv::report {

namespace {

constexpr double kWhiteP = 0.05;  // Ljung-Box: white when p > 5 %

// "pitch_deg" -> "pitch (deg)"; the unit from the name's suffix.
std::string AxisLabel(const std::string& channel) {
  static const std::map<std::string, std::string> units = {{"deg", "deg"}, {"rad", "rad"}, {"m", "m"},
      {"mps", "m/s"}, {"dps", "deg/s"}, {"degps", "deg/s"}, {"rpm", "rpm"}, {"s", "s"}, {"kg", "kg"},
      {"N", "N"}, {"W", "W"}, {"pct", "%"}};
  auto words = [](std::string s) {
    std::replace(s.begin(), s.end(), '_', ' ');
    return s;
  };
  const std::size_t u = channel.rfind('_');
  if (u != std::string::npos) {
    auto it = units.find(channel.substr(u + 1));
    if (it != units.end()) return words(channel.substr(0, u)) + " (" + it->second + ")";
  }
  if (channel == "rpm") return "propeller speed (rpm)";
  return words(channel) + " (as logged)";
}

// report.json's channel keys carry the unit as written ("q_deg/s"); predictions.csv's are
// column names ("q_degps").  One key for both.
std::string ChannelKey(std::string c) {
  const auto slash = c.find("/s");
  if (slash != std::string::npos) c.replace(slash, 2, "ps");
  return c;
}

std::string G(double x, int digits = 4) {
  return std::isfinite(x) ? fmt::format("{:.{}g}", x, digits) : std::string("-");
}

std::string ValueSigma(double value, double sigma, const std::string& unit) {
  return fmt::format("{} ± {}{}{}", G(value, 6), G(sigma, 3), unit.empty() ? "" : " ", unit);
}

using Rms = std::vector<std::tuple<std::string, double, double>>;

// The channels with a finite value before and after.
Rms Pairs(const StoredChannels& before, const StoredChannels& after) {
  Rms out;
  for (const auto& [channel, b] : before) {
    const auto a = after.find(channel);
    if (a != after.end() && std::isfinite(b) && std::isfinite(a->second))
      out.emplace_back(ChannelKey(channel), b, a->second);
  }
  return out;
}

const StoredWhiteness* Whiteness(const StoredIdentification& s, const std::string& channel) {
  for (const StoredWhiteness& w : s.whiteness)
    if (ChannelKey(w.channel) == channel) return &w;
  return nullptr;
}

double LjungBoxP(const StoredWhiteness& w) { return ChiSquareSurvival(w.ljung_box_q, w.dof); }

// What a trials engineer asks first: what was found, how much better the model now follows
// the trials, whether what is left is noise.
std::vector<std::pair<std::string, std::string>> Glance(const StoredIdentification& s, const Rms& rms) {
  std::vector<std::pair<std::string, std::string>> g;
  if (!s.vehicle.empty()) g.emplace_back("vehicle", s.vehicle);
  g.emplace_back("status", s.message.empty() ? s.status : s.status + ": " + s.message);
  std::string data;
  if (s.has_logs) data = "time-series logs";
  if (s.has_steady) data += std::string(data.empty() ? "" : " and ") + "a steady-run table";
  if (!data.empty()) g.emplace_back("data", data);
  std::string effects;
  for (const StoredParameter& e : s.effects)
    effects +=
        (effects.empty() ? "" : "; ") + e.name + " (" + ValueSigma(e.value, e.sigma, e.unit) + ")";
  g.emplace_back(
      fmt::format("effects added ({})", s.effects.size()), effects.empty() ? "none" : effects);
  if (!rms.empty()) {
    // The channels whose RMS changed most, as before -> after in their units.
    Rms sorted = rms;
    std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
      return std::get<2>(a) / std::get<1>(a) < std::get<2>(b) / std::get<1>(b);
    });
    std::string best;
    for (std::size_t k = 0; k < sorted.size() && k < 3; ++k) {
      const auto& [c, b, a] = sorted[k];
      best += fmt::format("{}{}: {} → {}", k ? "; " : "", AxisLabel(c), G(b), G(a));
    }
    g.emplace_back("largest improvements (RMS before → after)", best);
    int better = 0;
    for (const auto& [c, b, a] : rms)
      if (a < b) ++better;
    g.emplace_back("channels improved", fmt::format("{} of {}", better, rms.size()));
  }
  if (!s.whiteness.empty()) {
    int white = 0;
    std::string unexplained;
    for (const StoredWhiteness& w : s.whiteness) {
      if (LjungBoxP(w) > kWhiteP) ++white;
      if (w.unexplained)
        unexplained += (unexplained.empty() ? "" : ", ") + AxisLabel(ChannelKey(w.channel));
    }
    g.emplace_back("residuals white after the fit",
        fmt::format("{} of {} channels (Ljung-Box p > {})", white, s.whiteness.size(), kWhiteP));
    g.emplace_back(
        "channels the model still cannot explain", unexplained.empty() ? "none" : unexplained);
  }
  if (!s.confusions.empty())
    g.emplace_back("confusable pairs",
        fmt::format("{} (see below: the manoeuvre that separates each)", s.confusions.size()));
  if (s.has_logs) g.emplace_back("condition number (logs)", G(s.log_condition_number));
  if (s.has_steady) g.emplace_back("condition number (steady)", G(s.steady_condition_number));
  g.emplace_back("warnings", s.warnings.empty() ? "none" : fmt::format("{} (below)", s.warnings.size()));
  if (!s.vehicle_folder.empty()) g.emplace_back("corrected vehicle folder", s.vehicle_folder);
  return g;
}

void FittedTable(const SectionContext& ctx, const StoredIdentification& s) {
  // Every final value (report.json `values`), the declared value where the file has it.
  std::map<std::string, double> initial;
  for (const StoredParameter& p : s.fitted) initial[p.name] = p.initial;
  for (const StoredParameter& p : s.effects) initial.emplace(p.name, p.initial);
  const std::vector<StoredParameter>& values = s.values.empty() ? s.fitted : s.values;
  if (values.empty()) return;
  std::vector<std::vector<std::string>> rows;
  for (const StoredParameter& p : values) {
    const auto it = initial.find(p.name);
    const double init = it != initial.end() ? it->second : NAN;
    rows.push_back({p.name, G(p.value, 6), G(p.sigma, 3), p.unit.empty() ? "-" : p.unit,
        p.data.empty() ? "-" : p.data, G(init, 6),
        std::isfinite(init) && p.sigma > 0 ? fmt::format("{:+.1f}", (p.value - init) / p.sigma) : "-"});
  }
  ctx.page->Heading(2, "Fitted values");
  ctx.page->Table({"quantity", "value", "sigma", "unit", "data", "declared", "change (sigmas)"}, rows);
}

void EffectsTables(const SectionContext& ctx, const StoredIdentification& s) {
  if (!s.effects.empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const StoredParameter& e : s.effects)
      rows.push_back({e.name, ValueSigma(e.value, e.sigma, e.unit), e.data.empty() ? "-" : e.data,
          G(e.delta_bic, 6),
          std::isfinite(e.loo_before) ? fmt::format("{} → {}", G(e.loo_before, 6), G(e.loo_after, 6))
                                      : "-",
          std::isfinite(e.significance) ? fmt::format("{:.1f}", e.significance) : "-"});
    ctx.page->Heading(2, "Effects added, with their evidence");
    ctx.page->Paragraph(
        "Each effect was added only because it lowered BIC (ΔBIC, effective sample size), was "
        "significant (|value| / sigma), lowered some channel's RMS and improved the "
        "leave-one-run-out prediction (χ² before → after).");
    ctx.page->Table(
        {"effect", "value ± sigma", "data", "ΔBIC", "leave-one-out χ²", "|value| / sigma"}, rows);
    for (const StoredParameter& e : s.effects)
      if (!e.evidence.empty() || !e.signature.empty())
        ctx.page->Paragraph(
            e.name + ": " + e.evidence + (e.signature.empty() ? "" : " (known by " + e.signature + ")"));
  }
  if (!s.confusions.empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const StoredConfusion& c : s.confusions)
      rows.push_back({c.effect, c.other, G(c.correlation, 4), c.manoeuvre.empty() ? "-" : c.manoeuvre,
          fmt::format("{}: {} → {}{}{}", c.parameter, G(c.sigma_now, 3), G(c.sigma_with, 3),
              c.unit.empty() ? "" : " ", c.unit)});
    ctx.page->Heading(2, "Confusable pairs");
    ctx.page->Paragraph(
        "Accepted effects and the candidates these runs cannot tell from them (canonical correlation "
        "of their sensitivities), with the manoeuvre that would separate them best and the sigma it "
        "would bring.");
    ctx.page->Table({"effect", "confusable with", "correlation", "separating manoeuvre",
                        "sigma now → with that run"},
        rows);
  }
}

// The residual table (RMS before, after, noise, whiteness) and the bar chart of the RMS after
// as a percentage of before (each channel in its own unit, so a ratio: no channel dominates).
void ResidualSection(const SectionContext& ctx, const StoredIdentification& s, const std::string& name,
    const std::string& what, const Rms& rms, bool whiteness) {
  std::ostringstream d;
  d << "# " << what << ": 1:index 2:channel 3:rms_before 4:rms_after 5:after_pct_of_before\n";
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < rms.size(); ++i) {
    const auto& [channel, b, a] = rms[i];
    d << i << " \"" << channel << "\" "
      << fmt::format("{:.8g} {:.8g} {:.6g}", b, a, b > 0 ? 100 * a / b : NAN) << "\n";
    std::vector<std::string> row = {
        AxisLabel(channel), G(b), G(a), b > 0 ? fmt::format("{:+.1f} %", 100 * (a / b - 1)) : "-"};
    if (whiteness) {
      const StoredWhiteness* w = Whiteness(s, channel);
      if (w) {
        const double p = LjungBoxP(*w);
        row.insert(
            row.end(), {G(w->noise), G(w->rho1, 3), fmt::format("{} ({})", G(w->ljung_box_q, 5), w->dof),
                           p < 1e-4 ? fmt::format("{:.1e}", p) : fmt::format("{:.4f}", p),
                           p > kWhiteP ? "yes" : "no"});
      } else {
        row.insert(row.end(), {"-", "-", "-", "-", "-"});
      }
    }
    rows.push_back(row);
  }
  ctx.WriteData(name + ".dat", d.str());
  ctx.page->Heading(2, "Residuals per channel, before and after (" + what + ")");
  std::vector<std::string> header = {"channel", "RMS before", "RMS after", "change"};
  if (whiteness) {
    header.insert(
        header.end(), {"noise (AR(1))", "lag-1 autocorrelation", "Ljung-Box Q (dof)", "p", "white"});
    ctx.page->Paragraph(fmt::format(
        "Whiteness of each channel's residual after the fit: Ljung-Box Q over its lags, p from the "
        "chi-square distribution; white when p > {}. The noise is the model-free estimate the fit "
        "weighs the channel by.",
        kWhiteP));
  }
  ctx.page->Table(header, rows);
  FigureSpec f;
  f.name = name;
  f.title = "RMS residual after the fit as a percentage of before, per channel (" + what + ")";
  f.xlabel = "output channel (unit in its name)";
  f.ylabel = "RMS after / RMS before (%)";
  f.width_px = ctx.options.width_px;
  f.height_px = ctx.options.height_px;
  f.data_files = {name + ".dat"};
  f.alt = "Bar chart of each channel's RMS residual after identification as a percentage of before (" +
          what + ")";
  f.caption =
      "Each channel's root-mean-square prediction error with the vehicle as refitted, as a percentage "
      "of that with the vehicle as declared (100 %: no change; the table above has the values in "
      "their units).";
  double top = 100;
  for (const auto& [c, b, a] : rms)
    if (b > 0 && std::isfinite(a / b)) top = std::max(top, 100 * a / b);
  f.commands = fmt::format(
      "set style fill solid 0.8 border -1\nset boxwidth 0.7\nset yrange [0:{:.0f}]\nset xrange "
      "[-0.6:{}]\n"
      "set xtics rotate by -35 left\nset bmargin 7\nset key top center horizontal\n"
      "plot '{}.dat' using 1:5:xtic(2) with boxes lc rgb '#1f5fa8' title 'RMS after / before', "
      "100 with lines dt 2 lw 1.5 lc rgb '#c0392b' title 'no change (100 %)'\n",
      1.3 * top, rms.size() - 0.4, name);
  ctx.AddFigure(f);
}

// Every logged channel measured against the model before and after, the runs end to end.
int PredictionGrid(const SectionContext& ctx, const StoredPredictions& p) {
  if (p.channels.empty() || p.t_s.empty()) return 0;
  const std::size_t n = p.t_s.size();
  // Each run's time shifted to follow the previous run's end (one sample interval apart).
  std::vector<double> t(n);
  std::vector<double> starts;
  double offset = 0, last_end = 0, dt = 0;
  for (std::size_t r = 0; r < n; ++r) {
    if (r == 0 || p.run[r] != p.run[r - 1]) {
      offset = r == 0 ? -p.t_s[0] : last_end + dt - p.t_s[r];
      starts.push_back(p.t_s[r] + offset);
    } else if (std::isfinite(p.t_s[r] - p.t_s[r - 1])) {
      dt = p.t_s[r] - p.t_s[r - 1];
    }
    t[r] = p.t_s[r] + offset;
    last_end = t[r];
  }
  const bool minutes = last_end > 600;
  const double scale = minutes ? 60 : 1;
  const std::string unit = minutes ? "min" : "s";
  std::ostringstream d;
  d << "# from predictions.csv, runs end to end; time in " << unit << ": 1:t 2:run";
  for (std::size_t c = 0; c < p.channels.size(); ++c)
    d << fmt::format(" {}:{}_measured {}:{}_before {}:{}_after", 3 + 3 * c, p.channels[c], 4 + 3 * c,
        p.channels[c], 5 + 3 * c, p.channels[c]);
  d << "\n";
  const std::size_t stride =
      std::max<std::size_t>(1, (n + ctx.options.max_points - 1) / ctx.options.max_points);
  // Headings unwrapped along each run (no jump at 0/360 deg), the model within half a turn of
  // the measured heading.
  std::vector<std::vector<double>> measured = p.measured, before = p.before, after = p.after;
  for (std::size_t c = 0; c < p.channels.size(); ++c) {
    if (p.channels[c].rfind("heading", 0) != 0) continue;
    const double turn = p.channels[c].find("_rad") != std::string::npos ? 2 * M_PI : 360;
    for (std::size_t r = 0; r < n; ++r) {
      double& m = measured[c][r];
      if (r > 0 && p.run[r] == p.run[r - 1] && std::isfinite(m) && std::isfinite(measured[c][r - 1]))
        m -= turn * std::round((m - measured[c][r - 1]) / turn);
      for (double* x : {&before[c][r], &after[c][r]})
        if (std::isfinite(*x) && std::isfinite(m)) *x -= turn * std::round((*x - m) / turn);
    }
  }
  int run = 0;
  for (std::size_t r = 0; r < n; r += stride) {
    if (r > 0 && p.run[r] != p.run[r - stride]) d << "\n", ++run;  // a break in the lines between runs
    std::vector<double> v = {t[r] / scale, static_cast<double>(run)};
    for (std::size_t c = 0; c < p.channels.size(); ++c)
      v.insert(v.end(), {measured[c][r], before[c][r], after[c][r]});
    for (std::size_t i = 0; i < v.size(); ++i)
      d << (i ? " " : "") << (std::isfinite(v[i]) ? fmt::format("{:.8g}", v[i]) : "NaN");
    d << "\n";
  }
  ctx.WriteData("predictions.dat", d.str());
  std::string separators = "unset arrow\n";
  for (std::size_t k = 1; k < starts.size(); ++k)
    separators +=
        fmt::format("set arrow from {0:.6g}, graph 0 to {0:.6g}, graph 1 nohead dt 3 lc rgb '#777777'\n",
            starts[k] / scale);
  std::vector<GridPanel> panels;
  for (std::size_t c = 0; c < p.channels.size(); ++c) {
    const int base = 3 + 3 * static_cast<int>(c);
    GridPanel g;
    g.title = AxisLabel(p.channels[c]);
    g.title = g.title.substr(0, g.title.rfind(" ("));
    g.xlabel = fmt::format("time, runs end to end ({})", unit);
    g.ylabel = AxisLabel(p.channels[c]);
    g.settings = separators + (c == 0 ? "" : "unset key\n");
    g.plot = fmt::format(
        "plot 'predictions.dat' using 1:{} with lines lw 1.5 lc rgb '#222222' title 'measured', "
        "'' using 1:{} with lines lw 1.2 dt 2 lc rgb '#c0392b' title 'model before the fit', "
        "'' using 1:{} with lines lw 1.2 lc rgb '#1f5fa8' title 'model after the fit'",
        base, base + 1, base + 2);
    panels.push_back(g);
  }
  FigureSpec s = GridFigure("identify_channels", "Measured against the model before and after the fit",
      fmt::format("time, runs end to end ({})", unit), panels,
      GridGeometry::For(ctx.options.width_px, panels.size() > 8));
  s.data_files = {"predictions.dat"};
  s.alt = fmt::format(
      "A grid of {} plots, one per logged channel, of the measured signal and the model's "
      "prediction before and after identification",
      panels.size());
  s.caption = fmt::format(
      "Each logged channel from predictions.csv: measured (black), the model before the fit (red, "
      "dashed) and after (blue); the {} runs laid end to end, dotted lines between them. The model's "
      "prediction restarts from the measured state at each segment of the multiple-shooting fit.",
      starts.size());
  ctx.page->Heading(2, "Measured against model, each channel (predictions.csv)");
  ctx.AddFigure(s);
  return 1;
}

// The steady rows' rpm and pitch against speed: measured with one-sigma error bars, the model
// before and after.
int SteadyGrid(const SectionContext& ctx, const std::vector<StoredSteadyRow>& rows) {
  if (rows.empty()) return 0;
  std::ostringstream d;
  d << "# steady rows of report.json: 1:stw_measured_mps 2:rpm_measured 3:rpm_before 4:rpm_after "
       "5:pitch_measured_deg 6:pitch_before_deg 7:pitch_after_deg 8:stw_sigma_mps 9:rpm_sigma "
       "10:pitch_sigma_deg\n";
  bool sigmas = false, assumed = false;
  for (const StoredSteadyRow& r : rows) {
    const double v[] = {r.stw_measured_mps, r.rpm_measured, r.rpm_before, r.rpm_after,
        r.pitch_measured_deg, r.pitch_before_deg, r.pitch_after_deg, r.stw_sigma_mps, r.rpm_sigma,
        r.pitch_sigma_deg};
    for (std::size_t i = 0; i < std::size(v); ++i)
      d << (i ? " " : "") << (std::isfinite(v[i]) ? fmt::format("{:.8g}", v[i]) : "NaN");
    d << "\n";
    sigmas = sigmas || std::isfinite(r.rpm_sigma) || std::isfinite(r.pitch_sigma_deg);
    assumed = assumed || r.sigmas_assumed;
  }
  ctx.WriteData("identify_steady_rows.dat", d.str());
  auto panel = [&](const char* title, const char* ylabel, int m, int b, int a, int sigma) {
    GridPanel g;
    g.title = title;
    g.xlabel = "speed through the water, measured (m/s)";
    g.ylabel = ylabel;
    g.settings = "set autoscale x\nset offsets graph 0.05, graph 0.05, graph 0.2, graph 0.05\n";
    const std::string measured =
        sigmas ? fmt::format(
                     "'identify_steady_rows.dat' using 1:{}:8:{} with xyerrorbars pt 7 ps 1.2 lw 1.5 lc "
                     "rgb '#222222' title 'measured ± 1 sigma'",
                     m, sigma)
               : fmt::format(
                     "'identify_steady_rows.dat' using 1:{} with points pt 7 ps 1.2 lc rgb '#222222' "
                     "title 'measured'",
                     m);
    g.plot = fmt::format(
        "plot {}, '' using 1:{} with linespoints pt 6 ps 1 lw 1.5 dt 2 lc rgb '#c0392b' title 'model "
        "before "
        "the fit', '' using 1:{} with linespoints pt 4 ps 1 lw 1.5 lc rgb '#1f5fa8' title 'model after "
        "the fit'",
        measured, b, a);
    return g;
  };
  FigureSpec s =
      GridFigure("identify_steady_rows", "Steady rows: measured against the model before and after",
          "speed through the water, measured (m/s)",
          {panel("Propeller speed", "propeller speed (rpm)", 2, 3, 4, 9),
              panel("Pitch", "pitch (deg)", 5, 6, 7, 10)},
          GridGeometry::For(ctx.options.width_px));
  s.data_files = {"identify_steady_rows.dat"};
  s.alt =
      "Two plots of the steady-run table's rpm and pitch against speed, measured with error bars and "
      "the "
      "model before and after identification";
  s.caption = std::string("The steady-run table's rows: measured") +
              (sigmas ? (assumed ? " with the fit's assumed one-sigma errors (the table gives none)"
                                 : " with the table's one-sigma measurement errors")
                      : "") +
              ", the model's closed-loop trim at the measured speed before and after the fit.";
  ctx.page->Heading(2, "Measured against model (steady rows)");
  ctx.AddFigure(s);
  return 1;
}

}  // namespace

void IdentificationSection(const SectionContext& ctx) {
  const StoredIdentification s = ReadIdentification(ctx.run_dir);
  const Rms rms = Pairs(s.rms_before, s.rms_after);
  ctx.page->Heading(1, "Identification");
  ctx.page->Summary(Glance(s, rms));
  FittedTable(ctx, s);
  EffectsTables(ctx, s);
  int figures = 0;
  if (!rms.empty()) {
    ResidualSection(ctx, s, "identify_rms", "the fit", rms, !s.whiteness.empty());
    ++figures;
  }
  // The steady fit's own channels when the top level holds the log fit's.
  const Rms steady = Pairs(s.steady_rms_before, s.steady_rms_after);
  if (!steady.empty() && steady != rms) {
    ResidualSection(ctx, s, "identify_rms_steady", "steady", steady, false);
    ++figures;
  }
  figures += PredictionGrid(ctx, ReadPredictions(ctx.run_dir));
  figures += SteadyGrid(ctx, s.steady_rows);
  if (!s.warnings.empty() || !s.calibrated_quantities.empty()) {
    ctx.page->BeginDetails(fmt::format("Warnings ({}) and calibrated quantities ({})", s.warnings.size(),
        s.calibrated_quantities.size()));
    for (const std::string& w : s.warnings) ctx.page->Paragraph("Warning: " + w);
    for (const std::string& q : s.calibrated_quantities) ctx.page->Paragraph("Calibrated: " + q);
    ctx.page->EndDetails();
  }
  if (figures == 0)
    ctx.notes->push_back(
        "report.json has no RMS residuals before and after, no steady rows and the run folder no "
        "predictions.csv, so there is nothing to plot; see report/README.md for what the "
        "identification page reads.");
}

}  // namespace simauv::report
