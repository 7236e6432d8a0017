// The identification page: measured against model, before and after the fit.
//
// What it renders (report/README.md, "Identification"): the typed result that `simauv
// identify` writes, read back through the I/O layer (missions/identification_io.h:
// ReadIdentification for report.json, ReadPredictions for predictions.csv): the status,
// fitted values and effects, RMS residuals per channel before and after (the fit, and the
// steady fit's own when both ran), each logged channel measured against the model before
// and after, and the steady rows' rpm and pitch against speed.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "missions/identification_io.h"
#include "report/sections.h"

namespace simauv::report {

namespace {

constexpr int kMaxChannelFigures = 8;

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

// A figure of one channel, measured and model before and after, from columns of `data`.
void ChannelFigure(const SectionContext& ctx, const std::string& name, const std::string& data,
    const std::string& channel, const std::string& xlabel, int cx, int cm, int cb, int ca,
    const std::string& source, bool points) {
  FigureSpec s;
  s.name = name;
  s.title = fmt::format("{}: measured and model before and after the fit", AxisLabel(channel));
  s.xlabel = xlabel;
  s.ylabel = AxisLabel(channel);
  s.width_px = ctx.options.width_px;
  s.height_px = ctx.options.height_px;
  s.data_files = {data};
  s.alt = fmt::format("Plot of measured {} against the model before and after identification", channel);
  s.caption = fmt::format(
      "Measured {} from {}, with the model's prediction before and after the fit.", channel, source);
  const std::string style = points ? "linespoints pt 7 ps 0.8" : "lines";
  s.commands = fmt::format(
      "set key top right\n"
      "plot '{0}' using {1}:{2} with {5} lw 2 lc rgb '#222222' title 'measured', "
      "'' using {1}:{3} with {5} lw 1.5 dt 2 lc rgb '#c0392b' title 'model before the fit', "
      "'' using {1}:{4} with {5} lw 1.5 lc rgb '#1f5fa8' title 'model after the fit'\n",
      data, cx, cm, cb, ca, style);
  ctx.AddFigure(s);
}

// A bar chart of RMS residuals before and after, and its table.
void RmsFigure(const SectionContext& ctx, const std::string& name, const std::string& what,
    const std::vector<std::tuple<std::string, double, double>>& rms) {
  std::ostringstream d;
  d << "# " << what << ": 1:index 2:channel 3:rms_before 4:rms_after\n";
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < rms.size(); ++i) {
    const auto& [channel, b, a] = rms[i];
    d << i << " \"" << channel << "\" " << fmt::format("{:.8g} {:.8g}", b, a) << "\n";
    rows.push_back({channel, fmt::format("{:.4g}", b), fmt::format("{:.4g}", a),
        b > 0 ? fmt::format("{:.1f} %", 100 * (a / b - 1)) : "-"});
  }
  ctx.WriteData(name + ".dat", d.str());
  ctx.page->Heading(2, "Residuals before and after (" + what + ")");
  ctx.page->Table({"channel", "RMS before", "RMS after", "change"}, rows);
  FigureSpec s;
  s.name = name;
  s.title = "RMS residual per output channel, before and after the fit (" + what + ")";
  s.xlabel = "output channel (unit in its name)";
  s.ylabel = "RMS residual (channel unit)";
  s.width_px = ctx.options.width_px;
  s.height_px = ctx.options.height_px;
  s.data_files = {name + ".dat"};
  s.alt = "Bar chart of the RMS residual of each channel before and after identification (" + what + ")";
  s.caption =
      "Root-mean-square prediction error of each channel with the vehicle as declared (before) and as "
      "refitted (after).";
  s.commands = fmt::format(
      "set style data histograms\nset style histogram clustered gap 1\nset style fill solid 0.8 border "
      "-1\n"
      "set boxwidth 0.9\nset yrange [0:*]\nset xtics rotate by -30\nset key top right\n"
      "plot '{}.dat' using 3:xtic(2) lc rgb '#c0392b' title 'before the fit', "
      "'' using 4 lc rgb '#1f5fa8' title 'after the fit'\n",
      name);
  ctx.AddFigure(s);
}

using Rms = std::vector<std::tuple<std::string, double, double>>;

// The channels with a finite value before and after.
Rms Pairs(const StoredChannels& before, const StoredChannels& after) {
  Rms out;
  for (const auto& [channel, b] : before) {
    const auto a = after.find(channel);
    if (a != after.end() && std::isfinite(b) && std::isfinite(a->second))
      out.emplace_back(channel, b, a->second);
  }
  return out;
}

std::string Value(const StoredParameter& p) {
  return fmt::format("{:.5g} ± {:.3g}{}{}", p.value, p.sigma, p.unit.empty() ? "" : " ", p.unit);
}

std::vector<std::pair<std::string, std::string>> Summary(const StoredIdentification& s) {
  std::vector<std::pair<std::string, std::string>> rows = {{"status", s.status}};
  if (!s.message.empty()) rows.emplace_back("message", s.message);
  if (!s.vehicle.empty()) rows.emplace_back("vehicle", s.vehicle);
  for (const StoredParameter& p : s.fitted) rows.emplace_back("fitted " + p.name, Value(p));
  for (const StoredParameter& e : s.effects)
    rows.emplace_back(
        "effect added", fmt::format("{}: {} ({}; {})", e.name, Value(e), e.data, e.evidence));
  if (s.has_logs)
    rows.emplace_back("condition number (logs)", fmt::format("{:.4g}", s.log_condition_number));
  if (s.has_steady)
    rows.emplace_back("condition number (steady)", fmt::format("{:.4g}", s.steady_condition_number));
  for (const std::string& w : s.warnings) rows.emplace_back("warning", w);
  for (const std::string& q : s.calibrated_quantities) rows.emplace_back("calibrated", q);
  if (!s.vehicle_folder.empty()) rows.emplace_back("corrected vehicle folder", s.vehicle_folder);
  return rows;
}

// The steady rows' rpm and pitch, measured and model before and after, against speed.
int SteadyFigures(const SectionContext& ctx, const std::vector<StoredSteadyRow>& rows) {
  if (rows.empty()) return 0;
  std::ostringstream d;
  d << "# steady rows of report.json: 1:stw_measured_mps 2:rpm_measured 3:rpm_before 4:rpm_after "
       "5:pitch_measured_deg 6:pitch_before_deg 7:pitch_after_deg\n";
  for (const StoredSteadyRow& r : rows) {
    const double v[] = {r.stw_measured_mps, r.rpm_measured, r.rpm_before, r.rpm_after,
        r.pitch_measured_deg, r.pitch_before_deg, r.pitch_after_deg};
    for (std::size_t i = 0; i < std::size(v); ++i)
      d << (i ? " " : "") << (std::isfinite(v[i]) ? fmt::format("{:.8g}", v[i]) : "NaN");
    d << "\n";
  }
  ctx.WriteData("identify_steady_rows.dat", d.str());
  ctx.page->Heading(2, "Measured against model (steady rows)");
  ChannelFigure(ctx, "identify_steady_rows_rpm", "identify_steady_rows.dat", "rpm",
      AxisLabel("stw_measured_mps"), 1, 2, 3, 4, "the steady-run table", true);
  ChannelFigure(ctx, "identify_steady_rows_pitch_deg", "identify_steady_rows.dat", "pitch_deg",
      AxisLabel("stw_measured_mps"), 1, 5, 6, 7, "the steady-run table", true);
  return 2;
}

// Each logged channel measured against the model before and after, over the samples.
int PredictionFigures(const SectionContext& ctx, const StoredPredictions& p) {
  if (p.channels.empty() || p.t_s.empty()) return 0;
  std::ostringstream d;
  d << "# from predictions.csv: 1:t_s";
  for (std::size_t c = 0; c < p.channels.size(); ++c)
    d << fmt::format(" {}:{}_measured {}:{}_before {}:{}_after", 2 + 3 * c, p.channels[c], 3 + 3 * c,
        p.channels[c], 4 + 3 * c, p.channels[c]);
  d << "\n";
  const std::size_t n = p.t_s.size();
  const std::size_t stride =
      std::max<std::size_t>(1, (n + ctx.options.max_points - 1) / ctx.options.max_points);
  for (std::size_t r = 0; r < n; r += stride) {
    if (r > 0 && p.run[r] != p.run[r - stride]) d << "\n";  // a break in the lines between runs
    std::vector<double> v = {p.t_s[r]};
    for (std::size_t c = 0; c < p.channels.size(); ++c)
      v.insert(v.end(), {p.measured[c][r], p.before[c][r], p.after[c][r]});
    for (std::size_t i = 0; i < v.size(); ++i)
      d << (i ? " " : "") << (std::isfinite(v[i]) ? fmt::format("{:.8g}", v[i]) : "NaN");
    d << "\n";
  }
  ctx.WriteData("predictions.dat", d.str());
  ctx.page->Heading(2, "Measured against model (predictions.csv)");
  int figures = 0;
  for (std::size_t c = 0; c < p.channels.size() && figures < kMaxChannelFigures; ++c, ++figures) {
    const int base = 2 + 3 * static_cast<int>(c);
    ChannelFigure(ctx, "identify_" + p.channels[c], "predictions.dat", p.channels[c], "time (s)", 1,
        base, base + 1, base + 2, "predictions.csv", false);
  }
  return figures;
}

}  // namespace

void IdentificationSection(const SectionContext& ctx) {
  const StoredIdentification s = ReadIdentification(ctx.run_dir);
  ctx.page->Heading(1, "Identification");
  ctx.page->KeyValues(Summary(s));
  int figures = 0;
  const Rms rms = Pairs(s.rms_before, s.rms_after);
  if (!rms.empty()) {
    RmsFigure(ctx, "identify_rms", "the fit", rms);
    ++figures;
  }
  // The steady fit's own channels when the top level holds the log fit's.
  const Rms steady = Pairs(s.steady_rms_before, s.steady_rms_after);
  if (!steady.empty() && steady != rms) {
    RmsFigure(ctx, "identify_rms_steady", "steady", steady);
    ++figures;
  }
  figures += PredictionFigures(ctx, ReadPredictions(ctx.run_dir));
  figures += SteadyFigures(ctx, s.steady_rows);
  if (figures == 0)
    ctx.notes->push_back(
        "report.json has no RMS residuals before and after, no steady rows and the run folder no "
        "predictions.csv, "
        "so there is nothing to plot; see report/README.md for what the identification page reads.");
}

}  // namespace simauv::report
