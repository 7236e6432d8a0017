// The identification page: measured against model, before and after the fit.
//
// What it reads (report/README.md, "Identification"): report.json's scalars; RMS residuals
// per channel before and after, from objects `rms_before` and `rms_after` (channel -> value;
// at the top level and in any top-level object, e.g. `steady`) or from `channels` (channel ->
// {rms_before, rms_after}, or a list of {channel, rms_before, rms_after}); measured-vs-model
// series from predictions.csv (a column t_s, or the first column, and per channel the columns
// X_measured, X_before, X_after, or X_measured_U, X_before_U, X_after_U with U a unit) and
// from any list of records in report.json, at the top level or one object down (e.g.
// `steady.rows`), whose keys hold such triples (x: t_s, a measured speed, or the row number).
#include <fmt/format.h>

#include <cmath>
#include <map>
#include <sstream>

#include "report/sections.h"
#include "report/text_table.h"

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

// A measured / before / after triple of column or key names, and the channel it is of.
struct Triple {
  std::string channel;  // e.g. pitch_deg
  std::string measured, before, after;
};

// The triples among `names`: X_measured, X_before, X_after, or X_measured_U, X_before_U, X_after_U.
std::vector<Triple> Triples(const std::vector<std::string>& names) {
  std::vector<Triple> out;
  auto has = [&](const std::string& n) {
    return std::find(names.begin(), names.end(), n) != names.end();
  };
  for (const std::string& n : names) {
    const std::size_t at = n.find("_measured");
    if (at == std::string::npos || at == 0) continue;
    const std::string prefix = n.substr(0, at), suffix = n.substr(at + 9);
    Triple t{prefix + suffix, n, prefix + "_before" + suffix, prefix + "_after" + suffix};
    if (has(t.before) && has(t.after)) out.push_back(t);
  }
  return out;
}

double JsonNumber(const nlohmann::json& j, const std::string& key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return NAN;
  return j[key].get<double>();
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

// RMS pairs from an object holding `rms_before` and `rms_after` objects (channel -> value).
std::vector<std::tuple<std::string, double, double>> RmsPairs(const nlohmann::json& j) {
  std::vector<std::tuple<std::string, double, double>> out;
  if (!j.is_object() || !j.contains("rms_before") || !j.contains("rms_after")) return out;
  const nlohmann::json &b = j["rms_before"], &a = j["rms_after"];
  if (!b.is_object() || !a.is_object()) return out;
  for (auto it = b.begin(); it != b.end(); ++it)
    if (it->is_number() && a.contains(it.key()) && a[it.key()].is_number())
      out.emplace_back(it.key(), it->get<double>(), a[it.key()].get<double>());
  return out;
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

// Figures from a list of records with measured / before / after triples.
int RecordFigures(
    const SectionContext& ctx, const std::string& where, const nlohmann::json& list, int budget) {
  if (!list.is_array() || list.empty() || !list[0].is_object()) return 0;
  std::vector<std::string> keys;
  for (auto kt = list[0].begin(); kt != list[0].end(); ++kt) keys.push_back(kt.key());
  const std::vector<Triple> triples = Triples(keys);
  if (triples.empty()) return 0;
  std::string xkey;
  for (const char* x : {"speed_setpoint_mps", "speed_mps", "speed_measured_mps", "t_s"})
    if (std::find(keys.begin(), keys.end(), x) != keys.end()) xkey = x;
  std::string stem = "identify_" + where;
  std::replace(stem.begin(), stem.end(), '.', '_');
  std::ostringstream d;
  d << "# from report.json '" << where << "': 1:" << (xkey.empty() ? "row" : xkey);
  for (std::size_t i = 0; i < triples.size(); ++i)
    d << " " << 2 + 3 * i << ":" << triples[i].measured << " " << 3 + 3 * i << ":" << triples[i].before
      << " " << 4 + 3 * i << ":" << triples[i].after;
  d << "\n";
  for (std::size_t r = 0; r < list.size(); ++r) {
    const nlohmann::json& e = list[r];
    std::vector<double> v = {xkey.empty() ? static_cast<double>(r + 1) : JsonNumber(e, xkey)};
    for (const Triple& t : triples)
      for (const std::string* k : {&t.measured, &t.before, &t.after}) v.push_back(JsonNumber(e, *k));
    for (std::size_t i = 0; i < v.size(); ++i)
      d << (i ? " " : "") << (std::isfinite(v[i]) ? fmt::format("{:.8g}", v[i]) : "NaN");
    d << "\n";
  }
  ctx.WriteData(stem + ".dat", d.str());
  ctx.page->Heading(2, fmt::format("Measured against model ({})", where));
  int n = 0;
  for (std::size_t i = 0; i < triples.size() && n < budget; ++i, ++n) {
    const int base = 2 + 3 * static_cast<int>(i);
    ChannelFigure(ctx, stem + "_" + triples[i].channel, stem + ".dat", triples[i].channel,
        xkey.empty() ? "row (number)" : AxisLabel(xkey), 1, base, base + 1, base + 2,
        "report.json '" + where + "'", true);
  }
  return n;
}

}  // namespace

void IdentificationSection(const SectionContext& ctx) {
  const nlohmann::json report = ReadJson(ctx.run_dir / "report.json");
  ctx.page->Heading(1, "Identification");
  ctx.page->KeyValues(
      ScalarRows(report, {"configuration", "config", "rms_before", "rms_after", "bias_before",
                             "bias_after", "steady", "logs", "fitted", "effects_added"}));
  int figures = 0;

  // RMS residuals: top-level rms_before / rms_after, `channels`, and those of each object.
  std::vector<std::tuple<std::string, double, double>> rms = RmsPairs(report);
  if (report.contains("channels")) {
    const nlohmann::json& ch = report["channels"];
    if (ch.is_object()) {
      for (auto it = ch.begin(); it != ch.end(); ++it)
        rms.emplace_back(it.key(), JsonNumber(*it, "rms_before"), JsonNumber(*it, "rms_after"));
    } else if (ch.is_array()) {
      for (const auto& e : ch)
        if (e.is_object())
          rms.emplace_back(e.value("channel", e.value("name", std::string("?"))),
              JsonNumber(e, "rms_before"), JsonNumber(e, "rms_after"));
    }
  }
  auto finite = [](auto& v) {
    v.erase(std::remove_if(v.begin(), v.end(),
                [](const auto& r) {
                  return !std::isfinite(std::get<1>(r)) || !std::isfinite(std::get<2>(r));
                }),
        v.end());
  };
  finite(rms);
  if (!rms.empty()) {
    RmsFigure(ctx, "identify_rms", "the fit", rms);
    ++figures;
  }
  for (auto it = report.begin(); it != report.end(); ++it) {
    std::vector<std::tuple<std::string, double, double>> sub = RmsPairs(*it);
    finite(sub);
    if (sub.empty()) continue;
    // The same pairs as the top level's (identify copies them up when only one fit ran).
    if (sub == rms) continue;
    RmsFigure(ctx, "identify_rms_" + it.key(), it.key(), sub);
    ++figures;
  }

  // Series from predictions.csv.
  const std::filesystem::path pred = ctx.run_dir / "predictions.csv";
  if (std::filesystem::is_regular_file(pred)) {
    const TextTable t = ReadTextTable(pred);
    const std::vector<Triple> triples = Triples(t.columns);
    const bool time = t.Find("t_s") >= 0;
    const int ix = time ? t.Find("t_s") : 0;
    std::ostringstream d;
    d << "# from " << t.file << ": 1:" << t.columns[ix];
    for (std::size_t i = 0; i < triples.size(); ++i)
      d << " " << 2 + 3 * i << ":" << triples[i].measured << " " << 3 + 3 * i << ":" << triples[i].before
        << " " << 4 + 3 * i << ":" << triples[i].after;
    d << "\n";
    const std::size_t stride =
        std::max<std::size_t>(1, (t.rows.size() + ctx.options.max_points - 1) / ctx.options.max_points);
    for (std::size_t r = 0; r < t.rows.size(); r += stride) {
      std::vector<double> v = {t.Number(r, ix)};
      for (const Triple& tr : triples)
        for (const std::string* k : {&tr.measured, &tr.before, &tr.after})
          v.push_back(t.Number(r, t.Find(*k)));
      for (std::size_t i = 0; i < v.size(); ++i)
        d << (i ? " " : "") << (std::isfinite(v[i]) ? fmt::format("{:.8g}", v[i]) : "NaN");
      d << "\n";
    }
    ctx.WriteData("predictions.dat", d.str());
    if (!triples.empty()) ctx.page->Heading(2, "Measured against model (predictions.csv)");
    for (std::size_t i = 0; i < triples.size() && i < static_cast<std::size_t>(kMaxChannelFigures);
         ++i) {
      const int base = 2 + 3 * static_cast<int>(i);
      ChannelFigure(ctx, "identify_" + triples[i].channel, "predictions.dat", triples[i].channel,
          time ? "time (s)" : AxisLabel(t.columns[ix]), 1, base, base + 1, base + 2, "predictions.csv",
          false);
      ++figures;
    }
  }

  // Lists of records with measured / before / after triples, top level and one object down.
  for (auto it = report.begin(); it != report.end(); ++it) {
    figures += RecordFigures(ctx, it.key(), *it, kMaxChannelFigures);
    if (it->is_object())
      for (auto jt = it->begin(); jt != it->end(); ++jt)
        figures += RecordFigures(ctx, it.key() + "." + jt.key(), *jt, kMaxChannelFigures);
  }
  if (figures == 0)
    ctx.notes->push_back(
        "report.json has no RMS residuals before and after and the run folder no predictions.csv or "
        "measured/before/after records, so there is nothing to plot; see report/README.md for what the "
        "identification page reads.");
}

}  // namespace simauv::report
