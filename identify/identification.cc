// Identify: the two fits, their effect searches, one merged result.
#include "identify/identification.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <set>
#include <stdexcept>

#include "identify/separation.h"

namespace simauv::identify {
namespace {

std::string Fmt(double x) { return std::isfinite(x) ? fmt::format("{:.5g}", x) : "unbounded"; }

// The values of one fit: its defs, solver values and parameters' sigmas.
std::vector<IdentifiedValue> FitValues(const std::vector<ParameterDef>& defs,
    const std::vector<double>& s, const std::vector<FittedParameter>& parameters,
    const std::string& data) {
  std::vector<IdentifiedValue> out;
  for (std::size_t k = 0; k < defs.size() && k < s.size(); ++k) {
    IdentifiedValue v;
    v.def = defs[k];
    v.s = s[k];
    v.value = defs[k].FileValue(s[k]);
    if (k < parameters.size())
      v.sigma = parameters[k].sigma_inflated > 0 ? parameters[k].sigma_inflated : parameters[k].sigma;
    v.data = data;
    out.push_back(v);
  }
  return out;
}

}  // namespace

std::vector<IdentifiedValue> MergeValues(
    const std::vector<IdentifiedValue>& logs, const std::vector<IdentifiedValue>& steady) {
  std::vector<IdentifiedValue> out = logs;
  for (const IdentifiedValue& b : steady) {
    IdentifiedValue* a = nullptr;
    for (IdentifiedValue& o : out)
      if (o.def.Label() == b.def.Label()) a = &o;
    if (a == nullptr) {
      out.push_back(b);
      continue;
    }
    // Joint estimate: inverse-variance weights; a fit without a finite positive sigma
    // gives way to the other.
    const bool a_ok = std::isfinite(a->sigma) && a->sigma > 0,
               b_ok = std::isfinite(b.sigma) && b.sigma > 0;
    if (a_ok && b_ok) {
      const double wa = 1 / (a->sigma * a->sigma), wb = 1 / (b.sigma * b.sigma);
      a->value = (wa * a->value + wb * b.value) / (wa + wb);
      a->sigma = 1 / std::sqrt(wa + wb);
    } else if (b_ok) {
      a->value = b.value;
      a->sigma = b.sigma;
    }
    a->s = a->def.SFromFile(a->value);
    a->data = "logs + steady";
  }
  return out;
}

Identification Identify(const Vehicle& vehicle, const ControllerGains& gains,
    const std::vector<LoggedRun>& runs, const std::vector<SteadyRun>& steady,
    const IdentifyOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  if (runs.empty() && steady.empty())
    throw std::invalid_argument("identify: no data (neither logged nor steady runs)");
  Identification id;
  id.options = options;
  id.vehicle_name = vehicle.name;
  std::vector<IdentifiedValue> log_values, steady_values;

  if (!runs.empty()) {
    LogIdentification L;
    L.runs = runs.size();
    for (const std::string& f : options.logs) {
      const std::string name = f.substr(f.find_last_of('/') + 1);
      L.sources += (L.sources.empty() ? "" : ", ") + name;
    }
    const LogProblem problem(vehicle, Environment{}, runs, options.log);
    L.search = SearchLogEffects(problem, options.defs, options.effects);
    SuggestSeparatingRuns(problem, gains, &L.search);
    const LogFitResult& f = L.search.final;
    if (!f.ok) id.ok = false, id.failure = "time-series fit: " + f.message;
    for (const auto& w : f.identifiability.warnings) id.warnings.push_back("logs: " + w);
    L.residuals_before = AnalyseResiduals(L.search.before);
    L.residuals_after = AnalyseResiduals(f);
    id.unexplained = L.residuals_after.unexplained;
    for (const auto& w : L.search.warnings) id.warnings.push_back("logs: " + w);
    id.converged = id.converged && L.search.converged;
    log_values = FitValues(f.defs, f.state.s, f.parameters, "logs");
    // --- Residual to physics (issue 11 part 1, identify/term_search.h) --------------------
    // The force residual of the fixed-list fit regressed on the named-term dictionary; the
    // selected parameters refit by output error replace the log values when that refit works.
    if (f.ok && options.effects.max_effects > 0) {
      L.terms = SearchResidualTerms(problem, f, options.terms);
      if (L.terms.refit && !L.terms.refit_ok)
        id.warnings.push_back(
            "logs: the refit with the residual terms failed: " + L.terms.refit_message);
      else if (L.terms.refit && !L.terms.refit_converged)
        id.warnings.push_back("logs: the refit with the residual terms stopped at its iteration limit");
      if (L.terms.refit && L.terms.refit_ok)
        log_values = FitValues(L.terms.refit_defs, L.terms.refit_s, L.terms.refit_parameters, "logs");
    }
    // --- end residual to physics ----------------------------------------------------------
    id.sources = L.sources;
    id.logs = std::move(L);
  }

  if (!steady.empty()) {
    SteadyIdentification S;
    S.source = options.steady.substr(options.steady.find_last_of('/') + 1);
    S.search =
        SearchSteadyEffects(vehicle, gains, steady, options.defs, options.steady_fit, options.effects);
    const SteadyFitResult& f = S.search.final;
    if (!f.ok) id.ok = false, id.failure = "steady fit: " + f.message;
    for (const auto& w : f.identifiability.warnings) id.warnings.push_back("steady: " + w);
    for (const auto& w : S.search.base.identifiability.warnings)
      if (f.defs.size() != S.search.base.defs.size())
        id.warnings.push_back("steady (requested fit alone): " + w);
    if (f.ok && !f.defs.empty() && f.iterations >= options.steady_fit.max_iterations) {
      id.converged = false;
      id.warnings.push_back(fmt::format(
          "steady: the final fit stopped at its iteration limit ({}): {}", f.iterations, f.message));
    }
    for (std::size_t k = 0; k < f.parameters.size() && k < f.s.size(); ++k)
      if (f.s[k] == 0.0) {
        id.converged = false;
        id.warnings.push_back(fmt::format("steady: {} was left at its start value {:.5g} {}",
            f.parameters[k].label, f.parameters[k].initial, f.parameters[k].unit));
      }
    steady_values = FitValues(f.defs, f.s, f.parameters, "steady");
    id.sources += (id.sources.empty() ? "" : ", ") + S.source;
    id.steady = std::move(S);
  }

  id.values = MergeValues(log_values, steady_values);
  std::vector<ParameterDef> defs;
  std::vector<double> s;
  for (const IdentifiedValue& v : id.values) defs.push_back(v.def), s.push_back(v.s);
  id.corrected = VehicleWithValues(vehicle, defs, s);
  id.corrected_gains = GainsWithValues(gains, defs, s);
  std::set<std::string> seen;  // file:key (cg_x and cg_y share cg_m): the first note stays
  for (const IdentifiedValue& v : id.values)
    for (const std::string& q : v.def.quantities) {
      std::optional<QuantityRow> row = FindQuantity(q, vehicle);
      if (!row) row = FindControlQuantity(q);
      if (!row || !seen.insert(row->file + ":" + row->key).second) continue;
      id.calibrated.push_back(
          {q, fmt::format("simauv identify from {}: {} = {} (sigma {}) {}", id.sources, v.def.Label(),
                  Fmt(v.value), Fmt(v.sigma), v.def.unit)});
    }
  id.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return id;
}

}  // namespace simauv::identify
