// The identification's files, from and to the typed result.
#include "missions/identification_io.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "missions/input_error.h"
#include "missions/input_file.h"
#include "missions/output_files.h"
#include "missions/vehicle_writer.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;
using namespace simauv::identify;
using nlohmann::json;

json Num(double x, int decimals = -1) { return JsonNumber(x, decimals); }

std::string Fmt(double x) { return std::isfinite(x) ? fmt::format("{:.5g}", x) : "unbounded"; }

std::string ChannelKey(int c) { return std::string(kChannelNames[c]) + "_" + kChannelUnits[c]; }

// A unit fit for a column name: m/s -> mps, deg/s -> degps.
std::string ColumnUnit(int c) {
  std::string u = kChannelUnits[c];
  const auto slash = u.find("/s");
  return slash == std::string::npos ? u : u.substr(0, slash) + "ps";
}

json ParamJson(const FittedParameter& p) {
  json j = {{"name", p.label}, {"value", Num(p.value)}, {"sigma", Num(p.sigma)},
      {"sigma_inflated", Num(p.sigma_inflated)}, {"initial", Num(p.initial)}, {"unit", p.unit},
      {"at_bound", p.at_bound}};
  if (p.prior) j["prior"] = {{"mean", p.prior->mean}, {"sigma", p.prior->sigma}};
  return j;
}

json StatsJson(const std::array<ChannelStats, kNumLogChannels>& s, bool rms) {
  json j = json::object();
  for (int c = 0; c < kNumLogChannels; ++c)
    if (s[c].n > 0) j[ChannelKey(c)] = Num((rms ? s[c].rms : s[c].bias) * kChannelFileFactor[c], 6);
  return j;
}

json EffectJson(const AddedEffect& e, const char* data, int loo_decimals) {
  json ps = json::array();
  for (const auto& p : e.parameters) ps.push_back(ParamJson(p));
  return {{"name", e.name}, {"value", Num(e.parameters[0].value)}, {"sigma", Num(e.parameters[0].sigma)},
      {"unit", e.parameters[0].unit}, {"parameters", ps}, {"evidence", e.evidence},
      {"signature", e.signature}, {"statement", e.statement}, {"delta_bic", Num(e.delta_bic, 2)},
      {"loo_chi2_before", Num(e.loo_before, loo_decimals)},
      {"loo_chi2_after", Num(e.loo_after, loo_decimals)}, {"data", data}};
}

json ResidualJson(const ResidualAnalysis& ra) {
  json out = json::object();
  for (const ChannelResiduals& ch : ra.channels) {
    json trends = json::array();
    for (const BiasTrend& t : ch.trends) {
      if (!t.refused.empty()) {
        trends.push_back({{"regressor", t.regressor}, {"refused", t.refused}});
        continue;
      }
      if (!t.fitted) continue;
      json jt = {{"regressor", t.regressor}, {"unit", t.unit}, {"slope", Num(t.slope, 6)},
          {"sigma", Num(t.sigma, 6)}, {"r2", Num(t.r2, 4)}, {"significant", t.significant}};
      if (t.regressor == "heading") jt["phase_deg"] = Num(t.phase_deg, 1);
      trends.push_back(jt);
    }
    out[ChannelKey(ch.channel)] = {{"n", ch.n}, {"bias", Num(ch.bias, 6)}, {"rms", Num(ch.rms, 6)},
        {"rho1", Num(ch.rho1, 4)}, {"ljung_box_q", Num(ch.ljung_box_q, 4)}, {"ljung_box_dof", ch.dof},
        {"ljung_box_q95", Num(ch.q_critical, 4)}, {"white", ch.white}, {"noise", Num(ch.noise, 6)},
        {"noise_phi", Num(ch.noise_phi, 3)}, {"innovation_ljung_box_q", Num(ch.innovation_q, 4)},
        {"innovation_ljung_box_q95", Num(ch.innovation_q95, 4)},
        {"innovations_white", ch.innovations_white}, {"unexplained", ch.unexplained},
        {"trends", trends}};
    if (ch.unexplained)
      out[ChannelKey(ch.channel)]["statement"] = ch.statement,
      out[ChannelKey(ch.channel)]["period_s"] = Num(ch.period_s, 4),
      out[ChannelKey(ch.channel)]["period_amplitude"] = Num(ch.period_amplitude, 6);
  }
  return out;
}

// --- Residual to physics (issue 11 part 1): report.json's `logs.residual_terms` and the
// report.md section, from identify/term_search.h's result.  One function for both files.
void AddTermSearch(const TermSearch& t, json* logs_json, std::string* md) {
  json j = {{"ran", t.ran}, {"skipped", t.skipped}, {"samples", t.samples}, {"n_eff", Num(t.n_eff, 1)},
      {"rho1", Num(t.rho1, 4)}, {"bic_empty", Num(t.bic_empty, 2)}, {"loo_empty", Num(t.loo_empty, 2)},
      {"dictionary", t.dictionary}, {"rejected", t.rejected}, {"refit", t.refit},
      {"refit_ok", t.refit_ok}, {"screened", t.screened}, {"refit_delta_bic", Num(t.refit_delta_bic, 2)},
      {"converged", t.refit ? t.refit_converged : true}, {"refit_message", t.refit_message},
      {"refit_iterations", t.refit_iterations}};
  json dof = json::object();
  for (int k = 0; k < 6; ++k)
    dof[std::string(kDofNames[k]) + "_" + kDofUnits[k]] = {{"rms_before", Num(t.rms_before[k], 6)},
        {"rms_after", Num(t.rms_after[k], 6)}, {"sigma", Num(t.sigma[k], 6)}};
  j["residual_wrench"] = dof;
  json sel = json::array();
  for (const SelectedTerm& s : t.selected)
    sel.push_back({{"term", s.term}, {"parameter", s.parameter}, {"unit", s.unit},
        {"declared", Num(s.declared)}, {"value", Num(s.value)}, {"sigma", Num(s.sigma)},
        {"refit_value", Num(s.refit_value)}, {"refit_sigma", Num(s.refit_sigma)},
        {"explained", Num(s.explained, 4)}, {"statement", s.statement}, {"confusable", s.confusable}});
  j["selected"] = sel;
  json path = json::array();
  for (const TermSupport& p : t.path)
    path.push_back(
        {{"terms", p.terms}, {"bic", Num(p.bic, 2)}, {"loo", Num(p.loo, 2)}, {"source", p.source}});
  j["path"] = path;
  if (t.refit) {
    j["rms_before"] = StatsJson(t.stats_before, true);
    j["rms_after"] = StatsJson(t.stats_after, true);
  }
  if (logs_json) (*logs_json)["residual_terms"] = j;
  if (!md) return;
  *md += "### Residual to physics (beyond the fixed list)\n\n";
  if (!t.ran) {
    *md += "Not run: " + (t.skipped.empty() ? std::string("the effect search is off") : t.skipped) +
           ".\n\n";
    return;
  }
  *md += fmt::format(
      "The force and moment residual of the fitted model, time-averaged over {} windows of the logged "
      "motion ("
      "N_eff {:.0f}), regressed on {} named terms (instrumental variables at the fit's prediction); "
      "selection by BIC and leave-one-run-out, confirmed by the output-error refit.\n\n",
      t.samples, t.n_eff, t.dictionary.size());
  if (t.selected.empty()) *md += "No term selected: the residual wrench holds no named term.\n\n";
  if (t.screened && !t.selected.empty())
    *md += "Below the force-domain evidence; taken from the output-error screen.\n\n";
  for (const SelectedTerm& s : t.selected) {
    *md += fmt::format("- **{}**: {}", s.term, s.statement);
    if (!s.confusable.empty())
      *md += "; confusable on these runs with " + fmt::format("{}", fmt::join(s.confusable, "; "));
    *md += "\n";
  }
  for (const std::string& r : t.rejected) *md += "- rejected " + r + "\n";
  *md += "\n| DOF | residual RMS before | after | unit |\n|---|---|---|---|\n";
  for (int k = 0; k < 6; ++k)
    *md += fmt::format(
        "| {} | {:.4g} | {:.4g} | {} |\n", kDofNames[k], t.rms_before[k], t.rms_after[k], kDofUnits[k]);
  if (t.refit) {
    *md += fmt::format("\nOutput-error refit with the selected parameters: {} ({} iterations{}).\n\n",
        t.refit_ok ? "done" : "FAILED: " + t.refit_message, t.refit_iterations,
        t.refit_converged ? "" : ", stopped at the iteration limit");
    *md += "| channel | RMS before | after | unit |\n|---|---|---|---|\n";
    for (int c = 0; c < kNumLogChannels; ++c)
      if (t.stats_before[c].n > 0)
        *md += fmt::format("| {} | {:.4g} | {:.4g} | {} |\n", kChannelNames[c],
            t.stats_before[c].rms * kChannelFileFactor[c], t.stats_after[c].rms * kChannelFileFactor[c],
            kChannelUnits[c]);
  }
  *md += "\n";
}
// --- end residual to physics

json LogsJson(const Identification& id, const LogIdentification& L) {
  const LogEffectSearch& s = L.search;
  json dec = json::array();
  for (const auto& d : s.decisions)
    dec.push_back({{"round", d.round}, {"effect", d.effect},
        {"predicted_delta_bic", Num(d.predicted_delta_bic, 2)}, {"refit", d.refit},
        {"delta_bic", Num(d.delta_bic, 2)}, {"significance", Num(d.significance, 2)},
        {"loo_before", Num(d.loo_before, 2)}, {"loo_after", Num(d.loo_after, 2)},
        {"accepted", d.accepted}, {"reason", d.reason}});
  json j = {{"files", id.options.logs}, {"runs", L.runs}, {"segments", s.final.segments},
      {"residuals", s.final.n_residuals}, {"dropped_samples", s.final.dropped_samples},
      {"chi2", Num(s.final.chi2, 3)}, {"rho1", Num(s.final.rho1, 4)}, {"n_eff", Num(s.final.n_eff, 1)},
      {"condition_number", Num(s.final.identifiability.condition_number, 4)},
      {"weakest_combination", s.final.identifiability.weakest_combination}, {"folds", s.folds},
      {"solver", s.final.message}, {"decisions", dec}};
  json sig = json::object();
  for (int c = 0; c < kNumLogChannels; ++c)
    if (s.final.stats[c].n > 0) sig[ChannelKey(c)] = Num(s.final.sigma[c] * kChannelFileFactor[c], 6);
  j["sigma"] = sig;
  json rounds = json::array();
  for (const auto& sr : s.sigma_rounds) {
    json r = json::object();
    for (int c = 0; c < kNumLogChannels; ++c)
      if (s.final.stats[c].n > 0) r[ChannelKey(c)] = Num(sr[c] * kChannelFileFactor[c], 6);
    rounds.push_back(r);
  }
  j["sigma_rounds"] = rounds;
  j["converged"] = s.converged;
  j["warnings"] = s.warnings;
  json conf = json::array();
  for (const Confusion& c : s.confusions) {
    json jc = {{"effect", c.effect}, {"other", c.other}, {"other_accepted", c.other_accepted},
        {"correlation", Num(c.correlation, 4)}, {"statement", c.statement}};
    if (!c.manoeuvre.empty()) {
      jc["manoeuvre"] = c.manoeuvre;
      jc["parameter"] = c.parameter;
      jc["unit"] = c.unit;
      jc["sigma_now"] = Num(c.sigma_now);
      jc["sigma_with_manoeuvre"] = Num(c.sigma_with);
      json by = json::object();
      for (const auto& [m, sg] : c.sigma_by_manoeuvre) by[m] = Num(sg);
      jc["sigma_by_manoeuvre"] = by;
    }
    conf.push_back(jc);
  }
  j["confusions"] = conf;
  j["unexplained"] = L.residuals_after.unexplained;
  j["residual_analysis"] = {
      {"before", ResidualJson(L.residuals_before)}, {"after", ResidualJson(L.residuals_after)}};
  AddTermSearch(L.terms, &j, nullptr);
  return j;
}

json SteadyJson(const Identification& id, const SteadyIdentification& S) {
  const SteadyEffectSearch& s = S.search;
  json sf = json::array(), rj = json::array();
  for (std::size_t k = 0; k < s.base.parameters.size(); ++k)
    sf.push_back(ParamJson(s.final.parameters[k]));
  for (const auto& r : s.final.rows)
    rj.push_back({{"row", r.label}, {"stw_measured_mps", r.speed_measured},
        {"stw_fitted_mps", Num(r.speed_fitted, 4)}, {"rpm_measured", r.rpm_measured},
        {"rpm_before", Num(r.rpm_before, 3)}, {"rpm_after", Num(r.rpm_after, 3)},
        {"pitch_measured_deg", Num(r.pitch_measured * kDegPerRad, 4)},
        {"pitch_before_deg", Num(r.pitch_before * kDegPerRad, 4)},
        {"pitch_after_deg", Num(r.pitch_after * kDegPerRad, 4)},
        {"sternplane_after_deg", Num(r.sternplane_after * kDegPerRad, 3)},
        {"stw_sigma_mps", Num(r.speed_sigma, 4)}, {"rpm_sigma", Num(r.rpm_sigma, 3)},
        {"pitch_sigma_deg", Num(r.pitch_sigma * kDegPerRad, 4)}, {"sigmas_assumed", r.sigmas_assumed}});
  json err_b = json::object(), err_a = json::object();
  for (const auto& e : s.final.errors) {
    err_b[e.channel + "_" + e.unit] = Num(e.rms_before, 5);
    err_a[e.channel + "_" + e.unit] = Num(e.rms_after, 5);
  }
  return {{"file", id.options.steady}, {"fitted", sf}, {"rows", rj}, {"rms_before", err_b},
      {"rms_after", err_a}, {"chi2_before", Num(s.final.chi2_before, 3)},
      {"chi2_after", Num(s.final.chi2, 3)},
      {"condition_number", Num(s.final.identifiability.condition_number, 4)},
      {"covariance", s.final.ceres_covariance_ok ? "ceres::Covariance DENSE_SVD"
                                                 : "Schur complement pseudo-inverse"}};
}

json ReportJson(const Identification& id) {
  json j;
  json fitted = json::array(), added = json::array();
  json rms_before = json::object(), rms_after = json::object(), bias_before = json::object(),
       bias_after = json::object();
  if (id.logs) {
    const LogEffectSearch& s = id.logs->search;
    for (std::size_t k = 0; k < s.base.parameters.size(); ++k)
      fitted.push_back(ParamJson(s.final.parameters[k]));
    for (const AddedEffect& e : s.added) added.push_back(EffectJson(e, "logs", 2));
    rms_before = StatsJson(s.before.stats, true);
    bias_before = StatsJson(s.before.stats, false);
    rms_after = StatsJson(s.final.stats, true);
    bias_after = StatsJson(s.final.stats, false);
    j["logs"] = LogsJson(id, *id.logs);
  }
  if (id.steady) {
    const SteadyEffectSearch& s = id.steady->search;
    for (const AddedEffect& e : s.added) added.push_back(EffectJson(e, "steady", 3));
    j["steady"] = SteadyJson(id, *id.steady);
    if (fitted.empty()) fitted = j["steady"]["fitted"];
    if (rms_before.empty()) rms_before = j["steady"]["rms_before"], rms_after = j["steady"]["rms_after"];
  }
  j["kind"] = "identification";
  j["vehicle"] = id.vehicle_name;
  j["fitted"] = fitted;
  // The correlation of the fitted parameters (the set "fitted" lists: the logs', else the
  // steady fit's), for a risk study's multivariate normal (endurance/README.md §9).
  {
    const Identifiability* ident =
        id.logs ? &id.logs->search.final.identifiability
                : (id.steady ? &id.steady->search.final.identifiability : nullptr);
    if (ident && ident->correlation.rows() == static_cast<Eigen::Index>(fitted.size())) {
      json names = json::array(), rows = json::array();
      for (const json& p : fitted) names.push_back(p["name"]);
      for (Eigen::Index r = 0; r < ident->correlation.rows(); ++r) {
        json row = json::array();
        for (Eigen::Index c = 0; c < ident->correlation.cols(); ++c)
          row.push_back(Num(ident->correlation(r, c), 6));
        rows.push_back(row);
      }
      j["correlation"] = {{"parameters", names}, {"matrix", rows}};
    }
  }
  j["effects_added"] = added;
  j["rms_before"] = rms_before;
  j["rms_after"] = rms_after;
  j["bias_before"] = bias_before;
  j["bias_after"] = bias_after;
  j["warnings"] = id.warnings;
  j["unexplained"] = id.unexplained;
  j["converged"] = id.converged;
  j["status"] = !id.ok ? "solver_failure" : (id.converged ? "done" : "done_not_converged");
  if (!id.ok) j["message"] = id.failure;
  json merged = json::array();
  for (const IdentifiedValue& v : id.values)
    merged.push_back({{"name", v.def.Label()}, {"value", Num(v.value)}, {"sigma", Num(v.sigma)},
        {"unit", v.def.unit}, {"data", v.data}});
  j["values"] = merged;
  j["calibrated_quantities"] = json::array();
  for (const QuantityNote& q : id.calibrated) {
    const CalibratedQuantity c = VehicleQuantityKey(q.quantity, id.corrected, q.note);
    j["calibrated_quantities"].push_back(c.file + ":" + c.key);
  }
  j["wall_time_s"] = Num(id.wall_s, 3);
  return j;
}

json ConfigJson(const Identification& id) {
  const IdentifyOptions& o = id.options;
  return {{"vehicle", o.vehicle}, {"logs", o.logs}, {"steady", o.steady}, {"fit", o.fit},
      {"priors", o.priors}, {"robust", o.log.robust}, {"effects", o.effects.max_effects != 0},
      {"segment_s", o.log.segment_s}, {"rk4_step_s", o.log.rk4_step_s}, {"mode", o.mode},
      {"bic_threshold", o.effects.bic_threshold}, {"min_significance", o.effects.min_significance}};
}

// The trends across runs that stand out (|slope| > 3 sigma), before and after, and the
// whiteness test per channel.
std::string ResidualMarkdown(const ResidualAnalysis& before, const ResidualAnalysis& after) {
  std::string md = fmt::format("### Residual analysis ({} runs)\n\n", after.runs);
  md +=
      "Whiteness: Ljung-Box Q over 20 lags per run, summed, against the chi-square 95 % point. "
      "Noise: model-free, an AR(1) fitted to the residual's variogram at lags 1-10 (with a term for a "
      "smooth misfit); innovations: the residual with that AR(1) removed, Ljung-Box again. A channel "
      "is unexplained when its RMS exceeds 1.5 noise sigmas, or 1.3 with innovations not white.\n\n"
      "| channel | rho1 before | Q before | rho1 after | Q after | Q 95 % | white after | noise | "
      "AR(1) phi | RMS / noise | innovations white | unexplained "
      "|\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < after.channels.size(); ++i) {
    const ChannelResiduals& a = after.channels[i];
    const ChannelResiduals* b = nullptr;
    for (const auto& c : before.channels)
      if (c.channel == a.channel) b = &c;
    md += fmt::format(
        "| {} ({}) | {} | {} | {:.3f} | {:.4g} | {:.4g} | {} | {:.3g} | {:.2f} | {} | {} | {} |\n",
        kChannelNames[a.channel], kChannelUnits[a.channel], b ? fmt::format("{:.3f}", b->rho1) : "-",
        b ? fmt::format("{:.4g}", b->ljung_box_q) : "-", a.rho1, a.ljung_box_q, a.q_critical,
        a.dof == 0 ? "-"
        : a.white  ? "yes"
                   : "no",
        a.noise, a.noise_phi, a.noise > 0 ? fmt::format("{:.2f}", a.rms / a.noise) : "-",
        a.innovations_white ? "yes" : "no", a.unexplained ? "**yes**" : "no");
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
  std::string refused;
  for (const ChannelResiduals& ch : after.channels)
    for (const BiasTrend& t : ch.trends)
      if (!t.refused.empty() && ch.channel == after.channels.front().channel)
        refused += fmt::format("- {}: {}\n", t.regressor, t.refused);
  if (!refused.empty()) md += "Trends refused (every channel alike):\n\n" + refused + "\n";
  if (after.runs < 3)
    md += "Too few runs for a trend (at least 3 are needed: a slope and its scatter).\n\n";
  else if (rows.empty()) md += "No such trend in any channel, before or after.\n\n";
  else
    md += "| channel | against | slope unit | before | after |\n|---|---|---|---|---|\n" + rows + "\n";
  return md;
}

std::string LogsMarkdown(const Identification& id, const LogIdentification& L) {
  const LogEffectSearch& s = L.search;
  std::string md =
      fmt::format("## Time-series logs\n\n{} ({} runs, {} segments of {} s, {} residuals; {}).\n\n",
          L.sources, L.runs, s.final.segments, id.options.log.segment_s, s.final.n_residuals, s.folds);
  md += "| parameter | initial | value | sigma | sigma (N_eff) | unit |\n|---|---|---|---|---|---|\n";
  for (const auto& p : s.final.parameters)
    md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", p.label, Fmt(p.initial),
        Fmt(p.value) + (p.at_bound ? " (at its bound)" : ""), Fmt(p.sigma), Fmt(p.sigma_inflated),
        p.unit);
  md += fmt::format("\nCondition number {:.3g}; weakest combination: {}.\n\n",
      s.final.identifiability.condition_number,
      s.final.identifiability.weakest_combination.empty() ? "-"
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
    if (!e.statement.empty()) md += e.statement + ". ";
    for (const auto& p : e.parameters)
      md += fmt::format("{} = {} ± {} {}; ", p.label, Fmt(p.value), Fmt(p.sigma), p.unit);
    md += fmt::format("ΔBIC {:.1f}, leave-one-out χ² {:.1f} → {:.1f}. Evidence: {}. Signature: {}.\n",
        e.delta_bic, e.loo_before, e.loo_after, e.evidence, e.signature);
  }
  md +=
      "\n### Candidates considered\n\n| round | effect | predicted ΔBIC | ΔBIC | significance | "
      "decision |\n|---|---|---|---|---|---|\n";
  for (const auto& d : s.decisions)
    md += fmt::format("| {} | {} | {:.1f} | {} | {} | {} |\n", d.round, d.effect, d.predicted_delta_bic,
        d.refit ? fmt::format("{:.1f}", d.delta_bic) : "-",
        d.refit ? fmt::format("{:.1f}", d.significance) : "-", d.reason);
  md +=
      "\n### Residuals per run\n\n| run | speed m/s | heading deg | channel | bias before | bias after "
      "| RMS after |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < s.final.residuals.size(); ++r)
    for (int c : {kChPitch, kChRoll, kChDepth, kChSog, kChHeading}) {
      if (s.final.run_stats[r][c].n == 0) continue;
      const double f = kChannelFileFactor[c];
      md += fmt::format("| {} | {:.2f} | {:.0f} | {} | {:+.3g} | {:+.3g} | {:.3g} |\n",
          s.final.residuals[r].label, s.final.residuals[r].mean_stw_mps,
          s.final.residuals[r].mean_heading_rad * kDegPerRad, kChannelNames[c],
          s.before.run_stats[r][c].bias * f, s.final.run_stats[r][c].bias * f,
          s.final.run_stats[r][c].rms * f);
    }
  md += "\n";
  md += ResidualMarkdown(L.residuals_before, L.residuals_after);
  AddTermSearch(L.terms, nullptr, &md);
  return md;
}

std::string SteadyMarkdown(const Identification& id, const SteadyIdentification& S) {
  const SteadyEffectSearch& s = S.search;
  std::string md = fmt::format(
      "## Steady runs ({})\n\n| parameter | initial | value | sigma | unit |\n|---|---|---|---|---|\n",
      id.options.steady);
  for (const auto& p : s.final.parameters)
    md += fmt::format("| {} | {} | {} | {} | {} |\n", p.label, Fmt(p.initial),
        Fmt(p.value) + (p.at_bound ? " (at its bound)" : ""), Fmt(p.sigma), p.unit);
  md +=
      "\n| row | speed meas / fit | rpm meas | rpm before / after | pitch meas | pitch before / after | "
      "sternplane after |\n|---|---|---|---|---|---|---|\n";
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
    md += fmt::format("ΔBIC {:.1f}, leave-one-row-out χ² {:.1f} → {:.1f}. Evidence: {}.\n", e.delta_bic,
        e.loo_before, e.loo_after, e.evidence);
  }
  md += "\n| round | effect | ΔBIC | significance | decision |\n|---|---|---|---|---|\n";
  for (const auto& d : s.decisions)
    md += fmt::format("| {} | {} | {:.1f} | {} | {} |\n", d.round, d.effect, d.delta_bic,
        d.reason.rfind("not compared", 0) == 0 ? "-" : fmt::format("{:.1f}", d.significance), d.reason);
  md += "\n";
  return md;
}

}  // namespace

std::string IdentificationJson(const Identification& id, const fs::path& out) {
  json j = ReportJson(id);
  j["vehicle_folder"] = (out / "vehicle").string();
  return j.dump(2) + "\n";
}

std::string IdentificationMarkdown(const Identification& id) {
  std::string md = fmt::format("# simauv identify: {}\n\nVehicle folder `{}`; refit: {}.\n\n",
      id.vehicle_name, id.options.vehicle_folder,
      id.options.fit.empty() ? "nothing requested (effect search only)" : id.options.fit);
  // The honest ending first: what the model still does not explain, and fits that did not end.
  if (!id.unexplained.empty()) {
    md += "**Unexplained residual.** The corrected model does not explain everything in these logs:\n\n";
    for (const auto& u : id.unexplained) md += "- " + u + "\n";
    md += "\n";
  }
  if (!id.converged) {
    md += "**Not converged** (exit status 6): a kept fit did not reach a tolerance; see Warnings.\n\n";
  }
  if (id.logs && !id.logs->search.confusions.empty()) {
    md += "**Confusable causes.**\n\n";
    for (const Confusion& c : id.logs->search.confusions) {
      md += "- " + c.statement;
      if (!c.manoeuvre.empty())
        md +=
            fmt::format(" The run that separates them best: **{}** (predicted sigma of {} {} → {} {}).",
                c.manoeuvre, c.parameter, Fmt(c.sigma_now), Fmt(c.sigma_with), c.unit);
      md += "\n";
    }
    md += "\n";
  }
  if (id.logs) md += LogsMarkdown(id, *id.logs);
  if (id.steady) md += SteadyMarkdown(id, *id.steady);
  if (!id.warnings.empty()) {
    md += "## Warnings\n\n";
    for (const auto& w : id.warnings) md += "- " + w + "\n";
  }
  return md;
}

std::string PredictionsCsv(const Identification& id, const std::vector<LoggedRun>& runs) {
  std::vector<int> channels;
  if (id.logs)
    for (int c = 0; c < kNumLogChannels; ++c)
      if (id.logs->search.final.stats[c].n > 0) channels.push_back(c);
  std::string csv = "run,t_s";
  for (int c : channels)
    for (const char* w : {"measured", "before", "after"})
      csv += fmt::format(",{}_{}_{}", kChannelNames[c], w, ColumnUnit(c));
  csv += "\n";
  if (!id.logs) return csv;
  const LogEffectSearch& s = id.logs->search;
  auto find = [](const std::vector<RunResiduals>& rs, const std::string& label) -> const RunResiduals* {
    for (const auto& r : rs)
      if (r.label == label) return &r;
    return nullptr;
  };
  auto cell = [](double x) { return std::isfinite(x) ? fmt::format("{:.8g}", x) : std::string(); };
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const LoggedRun& run = runs[k];
    const RunResiduals* b = find(s.before.residuals, run.label);
    const RunResiduals* a = find(s.final.residuals, run.label);
    if (!a || !b) continue;
    for (std::size_t j = 0; j < run.size(); ++j) {
      csv += fmt::format("\"{}\",{}", run.label, cell(run.t_s[j]));
      for (int c : channels) {
        const double f = kChannelFileFactor[c];
        const double m = run.Has(static_cast<Channel>(c)) ? run.y[c][j] : NAN;
        // Residual = model - measured (identify/log_fit.cc); NaN outside the fitted segments.
        const double rb = j < b->r[c].size() ? b->r[c][j] : NAN,
                     ra = j < a->r[c].size() ? a->r[c][j] : NAN;
        csv += fmt::format(",{},{},{}", cell(m * f), cell((m + rb) * f), cell((m + ra) * f));
      }
      csv += "\n";
    }
  }
  return csv;
}

void WriteIdentification(const fs::path& out, const Identification& id,
    const std::vector<LoggedRun>& runs, const fs::path& shown_out) {
  std::vector<CalibratedQuantity> cal;
  for (const QuantityNote& q : id.calibrated)
    cal.push_back(VehicleQuantityKey(q.quantity, id.corrected, q.note));
  WriteVehicleFolder(id.options.vehicle_folder, id.corrected, cal, out / "vehicle", &id.corrected_gains);
  WriteFileAtomically(out / "report.json", IdentificationJson(id, shown_out.empty() ? out : shown_out));
  WriteFileAtomically(out / "config.json", ConfigJson(id).dump(2) + "\n");
  WriteFileAtomically(out / "report.md", IdentificationMarkdown(id));
  WriteFileAtomically(out / "predictions.csv", PredictionsCsv(id, runs));
}

namespace {

std::string Text(const json& j, const char* key) {
  return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : "";
}

double Number(const json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
}

StoredChannels Channels(const json& j, const char* key) {
  StoredChannels out;
  if (j.contains(key) && j[key].is_object())
    for (auto it = j[key].begin(); it != j[key].end(); ++it)
      if (it->is_number()) out[it.key()] = it->get<double>();
  return out;
}

std::vector<StoredParameter> Parameters(const json& j, const char* key) {
  std::vector<StoredParameter> out;
  if (!j.contains(key) || !j[key].is_array()) return out;
  for (const json& p : j[key]) {
    StoredParameter q;
    q.name = Text(p, "name"), q.unit = Text(p, "unit"), q.value = Number(p, "value");
    q.sigma = Number(p, "sigma"), q.data = Text(p, "data"), q.evidence = Text(p, "evidence");
    q.initial = Number(p, "initial");
    q.delta_bic = Number(p, "delta_bic");
    q.loo_before = Number(p, "loo_chi2_before");
    q.loo_after = Number(p, "loo_chi2_after");
    q.signature = Text(p, "signature");
    if (p.contains("parameters") && p["parameters"].is_array() && !p["parameters"].empty() &&
        p["parameters"][0].is_object())
      q.initial = Number(p["parameters"][0], "initial");
    out.push_back(q);
  }
  return out;
}

// logs.confusions, logs.residual_analysis.after and the accepted decisions' significance.
void ReadLogExtras(const json& logs, StoredIdentification* s) {
  if (logs.contains("confusions") && logs["confusions"].is_array())
    for (const json& c : logs["confusions"])
      s->confusions.push_back({Text(c, "effect"), Text(c, "other"), Text(c, "parameter"),
          Text(c, "unit"), Text(c, "manoeuvre"), Text(c, "statement"), Number(c, "correlation"),
          Number(c, "sigma_now"), Number(c, "sigma_with_manoeuvre")});
  if (logs.contains("residual_analysis") && logs["residual_analysis"].is_object() &&
      logs["residual_analysis"].contains("after") && logs["residual_analysis"]["after"].is_object()) {
    const json& after = logs["residual_analysis"]["after"];
    for (auto it = after.begin(); it != after.end(); ++it) {
      const json& c = *it;
      if (!c.is_object()) continue;
      StoredWhiteness w;
      w.channel = it.key();
      const auto slash = w.channel.find("/s");
      if (slash != std::string::npos) w.channel.replace(slash, 2, "ps");
      w.n = c.contains("n") && c["n"].is_number_integer() ? c["n"].get<int>() : 0;
      w.dof = c.contains("ljung_box_dof") && c["ljung_box_dof"].is_number_integer()
                  ? c["ljung_box_dof"].get<int>()
                  : 0;
      w.rms = Number(c, "rms"), w.noise = Number(c, "noise"), w.rho1 = Number(c, "rho1");
      w.ljung_box_q = Number(c, "ljung_box_q"), w.q95 = Number(c, "ljung_box_q95");
      w.white = c.contains("white") && c["white"].is_boolean() && c["white"].get<bool>();
      w.unexplained =
          c.contains("unexplained") && c["unexplained"].is_boolean() && c["unexplained"].get<bool>();
      s->whiteness.push_back(w);
    }
  }
  if (logs.contains("decisions") && logs["decisions"].is_array())
    for (const json& d : logs["decisions"])
      if (d.contains("accepted") && d["accepted"].is_boolean() && d["accepted"].get<bool>())
        for (StoredParameter& e : s->effects)
          if (e.name == Text(d, "effect")) e.significance = Number(d, "significance");
}

std::vector<std::string> Strings(const json& j, const char* key) {
  std::vector<std::string> out;
  if (j.contains(key) && j[key].is_array())
    for (const json& s : j[key])
      if (s.is_string()) out.push_back(s.get<std::string>());
  return out;
}

}  // namespace

StoredIdentification ReadIdentification(const fs::path& folder) {
  const fs::path file = folder / "report.json";
  std::ifstream in = OpenInputFile(file, "a report.json written by simauv identify");
  json j;
  try {
    in >> j;
  } catch (const json::exception& e) {
    throw InputError(file.string(), 0, "", e.what(), "JSON written by simauv identify");
  }
  if (!j.is_object() || Text(j, "kind") != "identification")
    throw InputError(file.string(), 0, "kind",
        j.is_object() ? fmt::format("'{}'", Text(j, "kind")) : "not an object", "\"identification\"");
  StoredIdentification s;
  s.status = Text(j, "status");
  s.message = Text(j, "message");
  s.vehicle = Text(j, "vehicle");
  s.fitted = Parameters(j, "fitted");
  s.effects = Parameters(j, "effects_added");
  s.values = Parameters(j, "values");
  s.rms_before = Channels(j, "rms_before");
  s.rms_after = Channels(j, "rms_after");
  s.bias_before = Channels(j, "bias_before");
  s.bias_after = Channels(j, "bias_after");
  s.has_logs = j.contains("logs");
  if (s.has_logs) {
    s.log_condition_number = Number(j["logs"], "condition_number");
    if (j["logs"].is_object()) ReadLogExtras(j["logs"], &s);
  }
  s.has_steady = j.contains("steady");
  if (s.has_steady) {
    s.steady_rms_before = Channels(j["steady"], "rms_before");
    s.steady_rms_after = Channels(j["steady"], "rms_after");
    s.steady_condition_number = Number(j["steady"], "condition_number");
    if (j["steady"].contains("rows") && j["steady"]["rows"].is_array())
      for (const json& r : j["steady"]["rows"]) {
        StoredSteadyRow row;
        row.row = Text(r, "row"), row.stw_measured_mps = Number(r, "stw_measured_mps");
        row.rpm_measured = Number(r, "rpm_measured"), row.rpm_before = Number(r, "rpm_before");
        row.rpm_after = Number(r, "rpm_after"), row.pitch_measured_deg = Number(r, "pitch_measured_deg");
        row.pitch_before_deg = Number(r, "pitch_before_deg");
        row.pitch_after_deg = Number(r, "pitch_after_deg");
        row.stw_sigma_mps = Number(r, "stw_sigma_mps");
        row.rpm_sigma = Number(r, "rpm_sigma");
        row.pitch_sigma_deg = Number(r, "pitch_sigma_deg");
        row.sigmas_assumed = r.contains("sigmas_assumed") && r["sigmas_assumed"].is_boolean() &&
                             r["sigmas_assumed"].get<bool>();
        s.steady_rows.push_back(row);
      }
  }
  s.warnings = Strings(j, "warnings");
  s.calibrated_quantities = Strings(j, "calibrated_quantities");
  if (j.contains("correlation") && j["correlation"].is_object()) {
    const json& c = j["correlation"];
    s.correlation_parameters = Strings(c, "parameters");
    const std::size_t n = s.correlation_parameters.size();
    if (!c.contains("matrix") || !c["matrix"].is_array() || c["matrix"].size() != n)
      throw InputError(file.string(), 0, "correlation.matrix", "(malformed)",
          fmt::format("a {} x {} matrix of numbers", n, n));
    for (const json& row : c["matrix"]) {
      if (!row.is_array() || row.size() != n)
        throw InputError(
            file.string(), 0, "correlation.matrix", row.dump(), fmt::format("a row of {} numbers", n));
      std::vector<double> r;
      for (const json& x : row) {
        if (!x.is_number())
          throw InputError(file.string(), 0, "correlation.matrix", x.dump(), "a number in [-1, 1]");
        r.push_back(x.get<double>());
      }
      s.correlation.push_back(r);
    }
  }
  s.vehicle_folder = Text(j, "vehicle_folder");
  return s;
}

namespace {

// The cells of a CSV line as PredictionsCsv writes it (a quoted first cell, no other quotes).
std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) out.emplace_back();
    else out.back() += c;
  }
  return out;
}

double Cell(const std::string& s) {
  if (s.empty()) return NAN;
  std::size_t used = 0;
  const double v = std::stod(s, &used);
  return used == s.size() ? v : NAN;
}

}  // namespace

StoredPredictions ReadPredictions(const fs::path& folder) {
  StoredPredictions p;
  const fs::path file = folder / "predictions.csv";
  if (!fs::is_regular_file(file)) return p;
  std::ifstream in = OpenInputFile(file, "a predictions.csv written by simauv identify");
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = Cells(line);
  if (header.size() < 2 || header[0] != "run" || header[1] != "t_s" || (header.size() - 2) % 3 != 0)
    throw InputError(file.string(), 1, "", line.substr(0, 72),
        "a header run,t_s, then X_measured_U,X_before_U,X_after_U triples");
  for (std::size_t c = 2; c < header.size(); c += 3) {
    const std::string& m = header[c];
    const auto at = m.find("_measured_");
    if (at == std::string::npos) throw InputError(file.string(), 1, "", m, "a column X_measured_U");
    p.channels.push_back(m.substr(0, at) + "_" + m.substr(at + 10));
  }
  const std::size_t n = p.channels.size();
  p.measured.assign(n, {}), p.before.assign(n, {}), p.after.assign(n, {});
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    const std::vector<std::string> cells = Cells(line);
    if (cells.size() != header.size())
      throw InputError(file.string(), number, "", fmt::format("{} cells", cells.size()),
          fmt::format("{} cells", header.size()));
    try {
      p.run.push_back(cells[0]);
      p.t_s.push_back(Cell(cells[1]));
      for (std::size_t c = 0; c < n; ++c) {
        p.measured[c].push_back(Cell(cells[2 + 3 * c]));
        p.before[c].push_back(Cell(cells[3 + 3 * c]));
        p.after[c].push_back(Cell(cells[4 + 3 * c]));
      }
    } catch (const std::logic_error&) {
      throw InputError(file.string(), number, "", line.substr(0, 72), "numbers or empty cells");
    }
  }
  return p;
}

}  // namespace simauv
