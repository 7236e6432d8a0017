// simauv identify: refit a vehicle from trials logs and steady-run tables, search for the
// effects the model lacks, write the report and the corrected vehicle folder.
#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <set>

#include "cli/command.h"
#include "identify/effects.h"
#include "identify/residual_analysis.h"
#include "identify/synthetic_logs.h"
#include "missions/control_reader.h"
#include "missions/input_error.h"
#include "missions/trials_reader.h"
#include "missions/vehicle_reader.h"
#include "missions/vehicle_writer.h"

namespace simauv::cli {

namespace {

namespace fs = std::filesystem;
using namespace simauv::identify;

struct IdentifyArgs {
  std::string vehicle = "theseus";
  std::vector<std::string> logs;
  std::string steady;
  std::string fit;
  std::vector<std::string> priors;
  std::string out = "out/identify";
  bool json = false;
  bool robust = false;
  bool no_effects = false;
  double segment_s = 30;
  double rk4_step_s = 0.5;
  int mode = 1;
  // --make-synthetic
  std::string make_synthetic;
  std::string truth;
  unsigned long seed = 1;
  double duration_s = 300;
  double interval_s = 0.5;
};

std::vector<std::string> SplitList(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (c != ' ') {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

double ParseNumber(const std::string& s, const std::string& option) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || !std::isfinite(v)) throw InputError(option, 0, "", "'" + s + "'", "a number");
  return v;
}

std::vector<ParameterDef> FitDefs(const IdentifyArgs& a, const Vehicle& v) {
  std::vector<ParameterDef> defs;
  for (const std::string& n : SplitList(a.fit)) {
    try {
      defs.push_back(ResolveParameter(n, v));
    } catch (const std::invalid_argument& e) {
      throw InputError("--fit", 0, "", e.what(), "registry names (identify/README.md)");
    }
  }
  for (const std::string& p : a.priors) {
    const auto eq = p.find('='), colon = p.find(':');
    if (eq == std::string::npos || colon == std::string::npos || colon < eq)
      throw InputError("--prior", 0, "", "'" + p + "'", "NAME=MEAN:SIGMA in file units");
    const std::string name = p.substr(0, eq);
    Prior pr{ParseNumber(p.substr(eq + 1, colon - eq - 1), "--prior"),
        ParseNumber(p.substr(colon + 1), "--prior")};
    if (!(pr.sigma > 0)) throw InputError("--prior", 0, "", "'" + p + "'", "a positive sigma");
    bool found = false;
    for (auto& d : defs)
      if (d.name == name) d.prior = pr, found = true;
    if (!found) throw InputError("--prior", 0, "", "'" + name + "'", "a name also given to --fit");
  }
  return defs;
}

nlohmann::json ParamJson(const FittedParameter& p) {
  nlohmann::json j = {{"name", p.label}, {"value", Num(p.value)}, {"sigma", Num(p.sigma)},
      {"sigma_inflated", Num(p.sigma_inflated)}, {"initial", Num(p.initial)}, {"unit", p.unit},
      {"at_bound", p.at_bound}};
  if (p.prior) j["prior"] = {{"mean", p.prior->mean}, {"sigma", p.prior->sigma}};
  return j;
}

nlohmann::json StatsJson(const std::array<ChannelStats, kNumLogChannels>& s, bool rms) {
  nlohmann::json j = nlohmann::json::object();
  for (int c = 0; c < kNumLogChannels; ++c)
    if (s[c].n > 0)
      j[std::string(kChannelNames[c]) + "_" + kChannelUnits[c]] =
          Num((rms ? s[c].rms : s[c].bias) * kChannelFileFactor[c], 6);
  return j;
}

// The vehicle-file quantities a parameter changes (for the corrected folder).
std::vector<std::string> QuantityKeys(const ParameterDef& d) {
  switch (d.kind) {
    case ParameterKind::kHullPrime:
      return {d.name};
    case ParameterKind::kCrossflowScale:
      return {"crossflow_scale"};
    case ParameterKind::kPitchRatio:
      return {"pitch_ratio"};
    case ParameterKind::kWakeFraction:
      return {"wake_fraction"};
    case ParameterKind::kThrustDeduction:
      return {"thrust_deduction"};
    case ParameterKind::kPropellerDiameter:
      return {"propeller_diameter_m"};
    case ParameterKind::kMass:
    case ParameterKind::kNetWeight:
      return {"mass_kg"};
    case ParameterKind::kVolume:
      return {"volume_m3"};
    case ParameterKind::kCgX:
    case ParameterKind::kCgY:
    case ParameterKind::kCgZ:
      return {"cg_m"};
    case ParameterKind::kCbX:
    case ParameterKind::kCbZ:
      return {"cb_m"};
    case ParameterKind::kTowedDrag:
      return {"Xuu", "Mstar"};
    case ParameterKind::kPlaneLiftSlope:
    case ParameterKind::kPlaneOffset:
    case ParameterKind::kPlaneEffectiveness: {
      const char* attr = d.kind == ParameterKind::kPlaneLiftSlope ? "lift_slope_per_rad"
                         : d.kind == ParameterKind::kPlaneOffset  ? "offset_deg"
                                                                  : "effectiveness";
      std::vector<std::string> keys;
      for (int i : d.planes) keys.push_back(fmt::format("planes[{}].{}", i, attr));
      return keys;
    }
    default:
      return {};
  }
}

std::string Fmt(double x) { return std::isfinite(x) ? fmt::format("{:.5g}", x) : "unbounded"; }

nlohmann::json ResidualJson(const ResidualAnalysis& ra) {
  nlohmann::json out = nlohmann::json::object();
  for (const ChannelResiduals& ch : ra.channels) {
    nlohmann::json trends = nlohmann::json::array();
    for (const BiasTrend& t : ch.trends) {
      if (!t.fitted) continue;
      nlohmann::json jt = {{"regressor", t.regressor}, {"unit", t.unit}, {"slope", Num(t.slope, 6)},
          {"sigma", Num(t.sigma, 6)}, {"r2", Num(t.r2, 4)}, {"significant", t.significant}};
      if (t.regressor == "heading") jt["phase_deg"] = Num(t.phase_deg, 1);
      trends.push_back(jt);
    }
    out[std::string(kChannelNames[ch.channel]) + "_" + kChannelUnits[ch.channel]] = {{"n", ch.n},
        {"bias", Num(ch.bias, 6)}, {"rms", Num(ch.rms, 6)}, {"rho1", Num(ch.rho1, 4)},
        {"ljung_box_q", Num(ch.ljung_box_q, 4)}, {"ljung_box_dof", ch.dof},
        {"ljung_box_q95", Num(ch.q_critical, 4)}, {"white", ch.white}, {"trends", trends}};
  }
  return out;
}

// The trends across runs that stand out (|slope| > 3 sigma), before and after, and the
// whiteness test per channel.
std::string ResidualMarkdown(const ResidualAnalysis& before, const ResidualAnalysis& after) {
  std::string md = fmt::format("### Residual analysis ({} runs)\n\n", after.runs);
  md +=
      "Whiteness: Ljung-Box Q over 20 lags per run, summed, against the chi-square 95 % point.\n\n"
      "| channel | rho1 before | Q before | rho1 after | Q after | Q 95 % | white after "
      "|\n|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < after.channels.size(); ++i) {
    const ChannelResiduals& a = after.channels[i];
    const ChannelResiduals* b = nullptr;
    for (const auto& c : before.channels)
      if (c.channel == a.channel) b = &c;
    md += fmt::format("| {} ({}) | {} | {} | {:.3f} | {:.4g} | {:.4g} | {} |\n",
        kChannelNames[a.channel], kChannelUnits[a.channel], b ? fmt::format("{:.3f}", b->rho1) : "-",
        b ? fmt::format("{:.4g}", b->ljung_box_q) : "-", a.rho1, a.ljung_box_q, a.q_critical,
        a.dof == 0 ? "-"
        : a.white  ? "yes"
                   : "no");
  }
  md +=
      "\nRun biases against the runs' mean speed, 1/u², rpm, depth and heading (weighted least squares "
      "across runs; heading: the amplitude of a cos ψ + b sin ψ and the heading of its maximum). "
      "Listed: trends beyond 3 sigma, before or after, that change the bias across the runs by at least "
      "0.2 of the channel's noise sigma.\n\n";
  std::string rows;
  auto find = [](const ResidualAnalysis& ra, int channel, const std::string& reg) -> const BiasTrend* {
    for (const auto& c : ra.channels)
      if (c.channel == channel)
        for (const auto& t : c.trends)
          if (t.regressor == reg && t.fitted) return &t;
    return nullptr;
  };
  auto cell = [](const BiasTrend* t) {
    if (!t) return std::string("-");
    std::string s = fmt::format("{:+.3g} ± {:.2g} (R² {:.2f})", t->slope, t->sigma, t->r2);
    if (t->regressor == "heading") s += fmt::format(" max at {:.0f} deg", t->phase_deg);
    return t->significant ? "**" + s + "**" : s;
  };
  for (const ChannelResiduals& ch : after.channels)
    for (const BiasTrend& t : ch.trends) {
      const BiasTrend* b = find(before, ch.channel, t.regressor);
      const BiasTrend* a = t.fitted ? &t : nullptr;
      if (!(b && b->significant) && !(a && a->significant)) continue;
      rows += fmt::format("| {} | {} | {} | {} | {} |\n", kChannelNames[ch.channel], t.regressor, t.unit,
          cell(b), cell(a));
    }
  if (after.runs < 3)
    md += "Too few runs for a trend (at least 3 are needed: a slope and its scatter).\n\n";
  else if (rows.empty()) md += "No such trend in any channel, before or after.\n\n";
  else
    md += "| channel | against | slope unit | before | after |\n|---|---|---|---|---|\n" + rows + "\n";
  return md;
}

int MakeSynthetic(const IdentifyArgs& a) {
  const fs::path folder = ResolveVehicle(a.vehicle);
  const Vehicle v = ReadVehicle(folder);
  const ControllerGains g = ReadControllerGains(folder, v);
  SyntheticLogOptions o;
  const double T = a.duration_s;
  o.runs = {{1.5, 0, 50, T}, {2.0, 90, 60, T}, {1.8, 180, 50, T}, {2.2, 270, 40, T}};
  o.noise = RealisticNoise();
  o.output_interval_s = a.interval_s;
  o.seed = a.seed;
  for (const std::string& item : SplitList(a.truth)) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw InputError("--truth", 0, "", "'" + item + "'", "NAME=VALUE in file units");
    o.truth.push_back({item.substr(0, eq), ParseNumber(item.substr(eq + 1), "--truth")});
  }
  const SyntheticLog log = MakeSyntheticLog(v, g, o);
  if (!log.ok) throw NumericalFailure("synthetic log: " + log.message);
  std::string comment = fmt::format(
      "Synthetic trials log made by `simauv identify --make-synthetic` (identify/synthetic_logs.h): "
      "RunMission of {} ({}),\n"
      "4 runs of {:.0f} s (1.5, 2.0, 1.8, 2.2 m/s at headings 0, 90, 180, 270 deg), depth and heading "
      "steps, speed step,\n"
      "sampled every {} s with seeded sensor noise (seed {}: position 0.5 m, depth 0.02 m, roll/pitch "
      "0.05 deg,\n"
      "heading 0.1 deg, DVL 0.01 m/s, rates 0.02 deg/s, planes 0.05 deg, rpm 0.2).\nTruth not in the "
      "declared vehicle: {}",
      v.name, folder.string(), T, a.interval_s, a.seed, a.truth.empty() ? "none (clean log)" : a.truth);
  WriteFileAtomically(a.make_synthetic, LogCsv(log.runs, v, comment));
  fmt::print(
      "wrote {} ({} runs, {} samples each)\n", a.make_synthetic, log.runs.size(), log.runs[0].size());
  return kDone;
}

int RunIdentify(const IdentifyArgs& a) {
  if (!a.make_synthetic.empty()) return MakeSynthetic(a);
  const auto wall0 = std::chrono::steady_clock::now();
  if (a.logs.empty() && a.steady.empty())
    throw InputError("simauv identify", 0, "", "no data", "--log FILE and/or --steady FILE");
  const fs::path folder = ResolveVehicle(a.vehicle);
  const Vehicle v = ReadVehicle(folder);
  const ControllerGains gains = ReadControllerGains(folder, v);
  const std::vector<ParameterDef> defs = FitDefs(a, v);
  EffectSearchOptions eo;
  if (a.no_effects) eo.max_effects = 0;
  nlohmann::json j;
  std::string md = fmt::format("# simauv identify: {}\n\nVehicle folder `{}`; refit: {}.\n\n", v.name,
      folder.string(), a.fit.empty() ? "nothing requested (effect search only)" : a.fit);
  std::vector<ParameterDef> final_defs;
  std::vector<double> final_s;
  std::string sources;

  nlohmann::json fitted = nlohmann::json::array(), added = nlohmann::json::array();
  nlohmann::json rms_before = nlohmann::json::object(), rms_after = nlohmann::json::object();
  nlohmann::json bias_before = nlohmann::json::object(), bias_after = nlohmann::json::object();
  std::vector<std::string> warnings;
  bool ok = true;
  std::string failure;

  if (!a.logs.empty()) {
    std::vector<LoggedRun> runs;
    for (const std::string& f : a.logs) {
      const TrialsLog log = ReadTrialsLog(f, v);
      for (const TrialsLogRun& r : log.runs)
        runs.push_back(LoggedRunFromColumns(
            log.runs.size() > 1 ? fmt::format("{} run {}", fs::path(f).filename().string(), r.run)
                                : fs::path(f).filename().string(),
            r.columns, v, a.mode - 1, r.line));
      sources += (sources.empty() ? "" : ", ") + fs::path(f).filename().string();
    }
    LogFitOptions lo;
    lo.segment_s = a.segment_s;
    lo.rk4_step_s = a.rk4_step_s;
    lo.robust = a.robust;
    const LogProblem problem(v, Environment{}, runs, lo);
    const LogEffectSearch s = SearchLogEffects(problem, defs, eo);
    ok = ok && s.final.ok;
    if (!s.final.ok) failure = "time-series fit: " + s.final.message;
    final_defs = s.final.defs;
    final_s = s.final.state.s;
    for (std::size_t k = 0; k < s.base.parameters.size(); ++k)
      fitted.push_back(ParamJson(s.final.parameters[k]));
    for (const AddedEffect& e : s.added) {
      nlohmann::json ps = nlohmann::json::array();
      for (const auto& p : e.parameters) ps.push_back(ParamJson(p));
      added.push_back({{"name", e.name}, {"value", Num(e.parameters[0].value)},
          {"sigma", Num(e.parameters[0].sigma)}, {"unit", e.parameters[0].unit}, {"parameters", ps},
          {"evidence", e.evidence}, {"signature", e.signature}, {"delta_bic", Num(e.delta_bic, 2)},
          {"loo_chi2_before", Num(e.loo_before, 2)}, {"loo_chi2_after", Num(e.loo_after, 2)},
          {"data", "logs"}});
    }
    rms_before = StatsJson(s.before.stats, true);
    bias_before = StatsJson(s.before.stats, false);
    rms_after = StatsJson(s.final.stats, true);
    bias_after = StatsJson(s.final.stats, false);
    for (const auto& w : s.final.identifiability.warnings) warnings.push_back("logs: " + w);
    nlohmann::json dec = nlohmann::json::array();
    for (const auto& d : s.decisions)
      dec.push_back({{"round", d.round}, {"effect", d.effect},
          {"predicted_delta_bic", Num(d.predicted_delta_bic, 2)}, {"refit", d.refit},
          {"delta_bic", Num(d.delta_bic, 2)}, {"significance", Num(d.significance, 2)},
          {"loo_before", Num(d.loo_before, 2)}, {"loo_after", Num(d.loo_after, 2)},
          {"accepted", d.accepted}, {"reason", d.reason}});
    j["logs"] = {{"files", a.logs}, {"runs", runs.size()}, {"segments", s.final.segments},
        {"residuals", s.final.n_residuals}, {"dropped_samples", s.final.dropped_samples},
        {"chi2", Num(s.final.chi2, 3)}, {"rho1", Num(s.final.rho1, 4)}, {"n_eff", Num(s.final.n_eff, 1)},
        {"condition_number", Num(s.final.identifiability.condition_number, 4)},
        {"weakest_combination", s.final.identifiability.weakest_combination}, {"folds", s.folds},
        {"solver", s.final.message}, {"decisions", dec}};
    nlohmann::json sig = nlohmann::json::object();
    for (int c = 0; c < kNumLogChannels; ++c)
      if (s.final.stats[c].n > 0)
        sig[std::string(kChannelNames[c]) + "_" + kChannelUnits[c]] =
            Num(s.final.sigma[c] * kChannelFileFactor[c], 6);
    j["logs"]["sigma"] = sig;
    // Markdown.
    md += fmt::format("## Time-series logs\n\n{} ({} runs, {} segments of {} s, {} residuals; {}).\n\n",
        sources, runs.size(), s.final.segments, a.segment_s, s.final.n_residuals, s.folds);
    md += "| parameter | initial | value | sigma | sigma (N_eff) | unit |\n|---|---|---|---|---|---|\n";
    for (const auto& p : s.final.parameters)
      md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", p.label, Fmt(p.initial),
          Fmt(p.value) + (p.at_bound ? " (at its bound)" : ""), Fmt(p.sigma), Fmt(p.sigma_inflated),
          p.unit);
    md += fmt::format("\nCondition number {:.3g}; weakest combination: {}.\n\n",
        s.final.identifiability.condition_number,
        s.final.identifiability.weakest_combination.empty()
            ? "-"
            : s.final.identifiability.weakest_combination);
    if (!s.final.parameters.empty()) {
      md += "Correlation:\n\n|   |";
      for (const auto& p : s.final.parameters) md += " " + p.label + " |";
      md += "\n|---|" + std::string(s.final.parameters.size() * 4, '-') + "\n";
      const auto& C = s.final.identifiability.correlation;
      for (int r = 0; r < C.rows(); ++r) {
        md += "| " + s.final.parameters[r].label + " |";
        for (int c = 0; c < C.cols(); ++c)
          md += fmt::format(" {}{:+.3f}{} |", std::abs(C(r, c)) > 0.9 && r != c ? "**" : "", C(r, c),
              std::abs(C(r, c)) > 0.9 && r != c ? "**" : "");
        md += "\n";
      }
      md += "\n";
    }
    md +=
        "| channel | sigma | RMS before | bias before | RMS after | bias after | rho1 after "
        "|\n|---|---|---|---|---|---|---|\n";
    for (int c = 0; c < kNumLogChannels; ++c)
      if (s.final.stats[c].n > 0) {
        const double f = kChannelFileFactor[c];
        md += fmt::format("| {} ({}) | {:.4g} | {:.4g} | {:+.3g} | {:.4g} | {:+.3g} | {:.3f} |\n",
            kChannelNames[c], kChannelUnits[c], s.final.sigma[c] * f, s.before.stats[c].rms * f,
            s.before.stats[c].bias * f, s.final.stats[c].rms * f, s.final.stats[c].bias * f,
            s.final.rho1_channel[c]);
      }
    md += "\n### Effects added\n\n";
    if (s.added.empty()) md += "None passed (BIC, significance, materiality, leave-one-run-out).\n";
    for (const auto& e : s.added) {
      md += fmt::format("- **{}**: ", e.name);
      for (const auto& p : e.parameters)
        md += fmt::format("{} = {} ± {} {}; ", p.label, Fmt(p.value), Fmt(p.sigma), p.unit);
      md += fmt::format("ΔBIC {:.1f}, leave-one-out χ² {:.1f} → {:.1f}. Evidence: {}. Signature: {}.\n",
          e.delta_bic, e.loo_before, e.loo_after, e.evidence, e.signature);
    }
    md +=
        "\n### Candidates considered\n\n| round | effect | predicted ΔBIC | ΔBIC | significance | "
        "decision |\n|---|---|---|---|---|---|\n";
    for (const auto& d : s.decisions)
      md += fmt::format("| {} | {} | {:.1f} | {} | {} | {} |\n", d.round, d.effect,
          d.predicted_delta_bic, d.refit ? fmt::format("{:.1f}", d.delta_bic) : "-",
          d.refit ? fmt::format("{:.1f}", d.significance) : "-", d.reason);
    md +=
        "\n### Residuals per run\n\n| run | speed m/s | heading deg | channel | bias before | bias "
        "after | RMS after |\n|---|---|---|---|---|---|---|\n";
    for (std::size_t r = 0; r < s.final.residuals.size(); ++r)
      for (int c : {kChPitch, kChRoll, kChDepth, kChSog, kChHeading}) {
        if (s.final.run_stats[r][c].n == 0) continue;
        const double f = kChannelFileFactor[c];
        md += fmt::format("| {} | {:.2f} | {:.0f} | {} | {:+.3g} | {:+.3g} | {:.3g} |\n",
            s.final.residuals[r].label, s.final.residuals[r].mean_speed_mps,
            s.final.residuals[r].mean_heading_rad * kDegPerRad, kChannelNames[c],
            s.before.run_stats[r][c].bias * f, s.final.run_stats[r][c].bias * f,
            s.final.run_stats[r][c].rms * f);
      }
    md += "\n";
    const ResidualAnalysis ra_before = AnalyseResiduals(s.before), ra_after = AnalyseResiduals(s.final);
    j["logs"]["residual_analysis"] = {
        {"before", ResidualJson(ra_before)}, {"after", ResidualJson(ra_after)}};
    md += ResidualMarkdown(ra_before, ra_after);
  }

  if (!a.steady.empty()) {
    const SteadyRunTable table = ReadSteadyRuns(a.steady);
    std::vector<SteadyRun> rows;
    for (std::size_t i = 0; i < table.rows.size(); ++i)
      rows.push_back(SteadyRunFromValues(
          fmt::format("{} line {}", fs::path(a.steady).filename().string(), table.line[i]),
          table.rows[i], table.line[i]));
    sources += (sources.empty() ? "" : ", ") + fs::path(a.steady).filename().string();
    const SteadyEffectSearch s = SearchSteadyEffects(v, gains, rows, defs, SteadyFitOptions{}, eo);
    ok = ok && s.final.ok;
    if (!s.final.ok) failure = "steady fit: " + s.final.message;
    nlohmann::json sf = nlohmann::json::array(), rj = nlohmann::json::array();
    for (std::size_t k = 0; k < s.base.parameters.size(); ++k)
      sf.push_back(ParamJson(s.final.parameters[k]));
    for (const auto& p : s.base.parameters) (void)p;
    for (const AddedEffect& e : s.added) {
      nlohmann::json ps = nlohmann::json::array();
      for (const auto& p : e.parameters) ps.push_back(ParamJson(p));
      added.push_back({{"name", e.name}, {"value", Num(e.parameters[0].value)},
          {"sigma", Num(e.parameters[0].sigma)}, {"unit", e.parameters[0].unit}, {"parameters", ps},
          {"evidence", e.evidence}, {"signature", e.signature}, {"delta_bic", Num(e.delta_bic, 2)},
          {"loo_chi2_before", Num(e.loo_before, 3)}, {"loo_chi2_after", Num(e.loo_after, 3)},
          {"data", "steady"}});
    }
    for (const auto& r : s.final.rows)
      rj.push_back({{"row", r.label}, {"speed_measured_mps", r.speed_measured},
          {"speed_fitted_mps", Num(r.speed_fitted, 4)}, {"rpm_measured", r.rpm_measured},
          {"rpm_before", Num(r.rpm_before, 3)}, {"rpm_after", Num(r.rpm_after, 3)},
          {"pitch_measured_deg", Num(r.pitch_measured * kDegPerRad, 4)},
          {"pitch_before_deg", Num(r.pitch_before * kDegPerRad, 4)},
          {"pitch_after_deg", Num(r.pitch_after * kDegPerRad, 4)},
          {"sternplane_after_deg", Num(r.sternplane_after * kDegPerRad, 3)}});
    nlohmann::json err_b = nlohmann::json::object(), err_a = nlohmann::json::object();
    for (const auto& e : s.final.errors) {
      err_b[e.channel + "_" + e.unit] = Num(e.rms_before, 5);
      err_a[e.channel + "_" + e.unit] = Num(e.rms_after, 5);
    }
    for (const auto& w : s.final.identifiability.warnings) warnings.push_back("steady: " + w);
    for (const auto& w : s.base.identifiability.warnings)
      if (s.final.defs.size() != s.base.defs.size())
        warnings.push_back("steady (requested fit alone): " + w);
    j["steady"] = {{"file", a.steady}, {"fitted", sf}, {"rows", rj}, {"rms_before", err_b},
        {"rms_after", err_a}, {"chi2_before", Num(s.final.chi2_before, 3)},
        {"chi2_after", Num(s.final.chi2, 3)},
        {"condition_number", Num(s.final.identifiability.condition_number, 4)},
        {"covariance", s.final.ceres_covariance_ok ? "ceres::Covariance DENSE_SVD"
                                                   : "Schur complement pseudo-inverse"}};
    if (fitted.empty()) fitted = sf;
    if (rms_before.empty()) rms_before = err_b, rms_after = err_a;
    md += fmt::format(
        "## Steady runs ({})\n\n| parameter | initial | value | sigma | unit |\n|---|---|---|---|---|\n",
        a.steady);
    for (const auto& p : s.final.parameters)
      md += fmt::format("| {} | {} | {} | {} | {} |\n", p.label, Fmt(p.initial),
          Fmt(p.value) + (p.at_bound ? " (at its bound)" : ""), Fmt(p.sigma), p.unit);
    md +=
        "\n| row | speed meas / fit | rpm meas | rpm before / after | pitch meas | pitch before / after "
        "| sternplane after |\n|---|---|---|---|---|---|---|\n";
    for (const auto& r : s.final.rows)
      md += fmt::format(
          "| {} | {:.3f} / {:.3f} | {:.1f} | {:.2f} / {:.2f} | {:.2f} | {:.2f} / {:.2f} | {:.2f} |\n",
          r.label, r.speed_measured, r.speed_fitted, r.rpm_measured, r.rpm_before, r.rpm_after,
          r.pitch_measured * kDegPerRad, r.pitch_before * kDegPerRad, r.pitch_after * kDegPerRad,
          r.sternplane_after * kDegPerRad);
    md += "\n| channel | RMS before | bias before | RMS after | bias after |\n|---|---|---|---|---|\n";
    for (const auto& e : s.final.errors)
      md += fmt::format("| {} ({}) | {:.4g} | {:+.4g} | {:.4g} | {:+.4g} |\n", e.channel, e.unit,
          e.rms_before, e.bias_before, e.rms_after, e.bias_after);
    md += "\n### Effects (steady)\n\n";
    if (s.added.empty()) md += "None passed.\n";
    for (const auto& e : s.added) {
      md += fmt::format("- **{}**: ", e.name);
      for (const auto& p : e.parameters)
        md += fmt::format("{} = {} ± {} {}; ", p.label, Fmt(p.value), Fmt(p.sigma), p.unit);
      md += fmt::format("ΔBIC {:.1f}, leave-one-row-out χ² {:.1f} → {:.1f}. Evidence: {}.\n",
          e.delta_bic, e.loo_before, e.loo_after, e.evidence);
    }
    md += "\n| round | effect | ΔBIC | significance | decision |\n|---|---|---|---|---|\n";
    for (const auto& d : s.decisions)
      md += fmt::format("| {} | {} | {:.1f} | {} | {} |\n", d.round, d.effect, d.delta_bic,
          d.reason.rfind("not compared", 0) == 0 ? "-" : fmt::format("{:.1f}", d.significance),
          d.reason);
    md += "\n";
    final_defs.insert(final_defs.end(), s.final.defs.begin(), s.final.defs.end());
    final_s.insert(final_s.end(), s.final.s.begin(), s.final.s.end());
  }
  if (!warnings.empty()) {
    md += "## Warnings\n\n";
    for (const auto& w : warnings) md += "- " + w + "\n";
  }
  j["fitted"] = fitted;
  j["effects_added"] = added;
  j["rms_before"] = rms_before;
  j["rms_after"] = rms_after;
  j["bias_before"] = bias_before;
  j["bias_after"] = bias_after;
  j["warnings"] = warnings;
  j["status"] = ok ? "done" : "solver_failure";
  if (!ok) j["message"] = failure;

  // The corrected vehicle folder.
  const Vehicle corrected = VehicleWithValues(v, final_defs, final_s);
  std::vector<CalibratedQuantity> cal;
  std::set<std::string> seen;
  for (std::size_t k = 0; k < final_defs.size(); ++k)
    for (const std::string& q : QuantityKeys(final_defs[k])) {
      if (seen.count(q)) continue;
      seen.insert(q);
      cal.push_back(VehicleQuantityKey(q,
          fmt::format("simauv identify from {}: {} = {} (sigma {}) {}", sources, final_defs[k].Label(),
              Fmt(final_defs[k].FileValue(final_s[k])), Fmt(0.0), final_defs[k].unit)));
    }
  const fs::path out(a.out);
  WriteVehicleFolder(folder, corrected, cal, out / "vehicle");
  j["vehicle_folder"] = (out / "vehicle").string();
  j["calibrated_quantities"] = nlohmann::json::array();
  for (const auto& c : cal) j["calibrated_quantities"].push_back(c.file + ":" + c.key);
  j["wall_time_s"] =
      Num(std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(), 3);
  nlohmann::json config = {{"vehicle", a.vehicle}, {"logs", a.logs}, {"steady", a.steady},
      {"fit", a.fit}, {"priors", a.priors}, {"robust", a.robust}, {"effects", !a.no_effects},
      {"segment_s", a.segment_s}, {"rk4_step_s", a.rk4_step_s}, {"mode", a.mode},
      {"bic_threshold", eo.bic_threshold}, {"min_significance", eo.min_significance}};
  WriteFileAtomically(out / "report.json", j.dump(2) + "\n");
  WriteFileAtomically(out / "config.json", config.dump(2) + "\n");
  WriteFileAtomically(out / "report.md", md);
  if (a.json) {
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("{}", md);
    fmt::print("wrote {}, {}, {}/\n", (out / "report.md").string(), (out / "report.json").string(),
        (out / "vehicle").string());
  }
  if (!ok) throw NumericalFailure(failure);
  return kDone;
}

}  // namespace

void RegisterIdentify(CLI::App& app, Action* action) {
  auto a = std::make_shared<IdentifyArgs>();
  CLI::App* sub = app.add_subcommand(
      "identify", "Refit a vehicle from trials logs and steady runs; find the effects it lacks");
  sub->add_option("--vehicle", a->vehicle, "vehicle folder or built-in name")->capture_default_str();
  sub->add_option("--log", a->logs, "time-series log CSV (repeatable)");
  sub->add_option("--steady", a->steady, "steady-run table CSV");
  sub->add_option(
      "--fit", a->fit, "comma-separated parameter names to refit (Xuu,pitch_ratio,cg_x,...)");
  sub->add_option("--prior", a->priors, "Gaussian prior NAME=MEAN:SIGMA in file units (repeatable)");
  sub->add_option("--out", a->out, "output folder")->capture_default_str();
  sub->add_flag("--json", a->json, "print the JSON report");
  sub->add_flag("--robust", a->robust, "Huber loss on the log residuals (IRLS)");
  sub->add_flag("--no-effects", a->no_effects, "refit only; no effect search");
  sub->add_option("--segment-s", a->segment_s, "log segment length, s")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 3600.0));
  sub->add_option("--rk4-step-s", a->rk4_step_s, "RK4 step, s")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 10.0));
  sub->add_option("--mode", a->mode, "control mode 1-3 for virtual plane commands in logs")
      ->capture_default_str()
      ->check(CLI::Range(1, 3));
  sub->add_option("--make-synthetic", a->make_synthetic, "write a synthetic log to this CSV and stop");
  sub->add_option(
      "--truth", a->truth, "with --make-synthetic: NAME=VALUE,... effects of the truth vehicle");
  sub->add_option("--seed", a->seed, "with --make-synthetic: noise seed")->capture_default_str();
  sub->add_option("--duration", a->duration_s, "with --make-synthetic: seconds per run")
      ->capture_default_str()
      ->check(CLI::Range(20.0, 20000.0));
  sub->add_option("--interval", a->interval_s, "with --make-synthetic: sample interval, s")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 10.0));
  sub->callback([a, action] { *action = [a] { return RunIdentify(*a); }; });
}

}  // namespace simauv::cli
