// The risk analysis's outputs: risk.json and risk_samples.csv, and risk.json read back.
#include "missions/study_risk_io.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/units.h"
#include "missions/input_error.h"
#include "missions/json_fields.h"
#include "missions/output_files.h"

namespace simauv {

namespace {

using nlohmann::json;
using namespace simauv::endurance;

json Num(double x) { return JsonNumber(x); }  // NaN and infinities: null

json Est(const Estimate& e, double scale = 1) {
  return {{"value", Num(e.value * scale)}, {"error", Num(e.error * scale)}};
}

json QuantilesJson(const Quantiles& q, double scale) {
  return {{"p5", Est(q.p5, scale)}, {"p50", Est(q.p50, scale)}, {"p95", Est(q.p95, scale)}};
}

json LawJson(const std::optional<Distribution>& d) {
  if (!d) return nullptr;
  return {{"law", LawName(d->law)}, {"mean", std::isnan(d->mean) ? json("the case's") : Num(d->mean)},
      {"sd", std::isnan(d->cv) ? Num(d->sd) : json(nullptr)}, {"cv", Num(d->cv)}, {"min", Num(d->min)},
      {"max", Num(d->max)}};
}

std::string Cell(double x) { return std::isfinite(x) ? fmt::format("{}", x) : ""; }

json NavigationJson(const NavigationRisk& n) {
  auto within = [](const std::vector<WithinRadius>& list) {
    json out = json::array();
    for (const WithinRadius& w : list)
      out.push_back({{"radius_m", Num(w.radius_m)}, {"hits", w.hits}, {"worlds", w.worlds},
          {"p", Num(w.p)}, {"wilson95_lo", Num(w.interval.lo)}, {"wilson95_hi", Num(w.interval.hi)}});
    return out;
  };
  json scenarios = json::array();
  for (const NavigationScenario& s : n.scenarios) {
    json js = {{"name", s.name}, {"fixes", s.fixes}, {"mean_error_m", Num(s.mean_error_m)},
        {"error_m", QuantilesJson(s.error_m, 1)}, {"max_error_m", Num(s.max_error_m)},
        {"mean_fixes", Num(s.mean_fixes)}, {"within", within(s.within)}};
    if (!s.captured.empty()) {
      js["end_to_recovery_p50_m"] = Est(s.end_to_recovery_p50_m);
      js["captured"] = within(s.captured);
    }
    scenarios.push_back(js);
  }
  return {{"mission", n.spec.mission}, {"mission_name", n.mission_name}, {"samples", n.spec.samples},
      {"seed", n.spec.seed}, {"radii_m", n.spec.radii_m}, {"flight_ok", n.flight_ok},
      {"flight_stop_reason", n.flight_stop_reason}, {"track_ticks", n.track_ticks},
      {"track_length_km", Num(n.track_length_m / 1e3)},
      {"track_duration_h", Num(n.track_duration_s / 3600)},
      {"flight_end_to_recovery_m", Num(n.flight_end_to_recovery_m)}, {"scenarios", scenarios}};
}

}  // namespace

std::string NavigationSamplesCsv(const NavigationRisk& n) {
  const bool fixes = n.scenarios.size() > 1;
  const bool recovery = !n.scenarios.empty() && !n.scenarios[0].end_to_recovery_m.empty();
  std::string csv =
      "sample,seed,heading_bias_deg,heading_drift_degph,dvl_scale_error_pct,dvl_misalignment_deg,"
      "dr_error_m,dr_error_north_m,dr_error_east_m,dr_max_error_m";
  if (recovery) csv += ",dr_end_to_recovery_m";
  if (fixes) csv += ",fix_error_m,fix_error_north_m,fix_error_east_m,fix_max_error_m,fix_count";
  if (fixes && recovery) csv += ",fix_end_to_recovery_m";
  csv += "\n";
  for (std::size_t j = 0; j < n.seeds.size() && !n.scenarios.empty(); ++j) {
    const SensorErrors& e = n.errors[j];
    const NavigationReplay& d = n.scenarios[0].worlds[j];
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{}", j, n.seeds[j],
        Cell(e.heading_bias_rad * kDegPerRad), Cell(e.heading_drift_radps * kDegPerRad * 3600),
        Cell(100 * e.dvl_scale_error), Cell(e.dvl_misalignment_rad * kDegPerRad), Cell(d.error_m),
        Cell(d.error_north_m), Cell(d.error_east_m), Cell(d.max_error_m));
    if (recovery) csv += "," + Cell(n.scenarios[0].end_to_recovery_m[j]);
    if (fixes) {
      const NavigationReplay& f = n.scenarios[1].worlds[j];
      csv += fmt::format(",{},{},{},{},{}", Cell(f.error_m), Cell(f.error_north_m), Cell(f.error_east_m),
          Cell(f.max_error_m), f.fixes);
      if (recovery) csv += "," + Cell(n.scenarios[1].end_to_recovery_m[j]);
    }
    csv += "\n";
  }
  return csv;
}

std::string RiskJson(const StudyFile& file, const RiskResult& risk, const NavigationRisk* navigation) {
  const Uncertainty& u = *file.study.uncertainty;
  json legs = json::array();
  for (const RouteLeg& l : u.legs)
    legs.push_back({{"length_km", Num(l.length_m / 1e3)}, {"current_mps", Num(l.current_mps)},
        {"current_sd_mps", Num(l.current_sd_mps)}, {"direction_deg", Num(l.direction_rad * kDegPerRad)},
        {"direction_sd_deg", Num(l.direction_sd_rad * kDegPerRad)}});
  json identified = nullptr;
  if (u.identified)
    identified = {{"from", u.identified->source}, {"parameters", u.identified->names},
        {"value", u.identified->value}, {"sigma", u.identified->sigma},
        {"correlation", u.identified->correlation}};
  json factors = json::array();
  for (const RiskFactor& f : risk.inputs.factors) factors.push_back(f.name);
  json uncertainty = {{"seed", u.seed}, {"samples", u.samples}, {"full_samples", u.full_samples},
      {"sobol", u.sobol}, {"capacity_kWh", LawJson(u.capacity_kWh)},
      {"capacity_fraction", LawJson(u.capacity_fraction)},
      {"temperature_factor", LawJson(u.temperature_factor)}, {"hotel_W", LawJson(u.hotel_W)},
      {"water_density_kgpm3", LawJson(u.water_density_kgpm3)}, {"legs", legs},
      {"identified", identified}};
  json plans = json::array();
  for (const RiskPlan& p : risk.plans) {
    json jp = {{"case", p.plan}, {"label", p.label}, {"series", p.series}, {"stw_mps", Num(p.stw_mps)},
        {"evaluated", p.evaluated}};
    if (p.evaluated) {
      jp["samples"] = p.samples;
      jp["range_km"] = QuantilesJson(p.range_m, 1e-3);
      jp["range_km"]["mean"] = Est(p.mean_range_m, 1e-3);
      jp["range_km"]["sd"] = Num(p.sd_range_m / 1e3);
      jp["route_energy_kWh"] = QuantilesJson(p.route_energy_J, 1 / kJPerKWh);
      jp["p_reserve_kept"] = Est(p.p_reserve_kept);
      jp["p_stop"] = Est(p.p_stop);
      if (p.full_samples > 0)
        jp["full"] = {{"samples", p.full_samples}, {"p_reserve_kept", Est(p.full_p_reserve_kept)},
            {"p_stop", Est(p.full_p_stop)}, {"range_over_quick", Est(p.full_over_quick_range)}};
      json spearman = json::object();
      for (std::size_t i = 0; i < p.spearman.size(); ++i)
        spearman[risk.inputs.scalars[i]] = Num(p.spearman[i]);
      json sens = json::array();
      for (int f : p.ranking) {
        json s = {{"factor", risk.inputs.factors[f].name}};
        if (!p.sobol_first.empty()) {
          s["sobol_first"] = Est(p.sobol_first[f]);
          s["sobol_total"] = Est(p.sobol_total[f]);
        }
        double best = 0;
        int scalar = 0;
        for (int g = 0; g < f; ++g) scalar += risk.inputs.factors[g].dims;
        for (int q = 0; q < risk.inputs.factors[f].dims; ++q)
          if (std::abs(p.spearman[scalar + q]) > std::abs(best)) best = p.spearman[scalar + q];
        s["spearman"] = Num(best);
        sens.push_back(s);
      }
      jp["spearman"] = spearman;
      jp["sensitivity"] = sens;
    }
    plans.push_back(jp);
  }
  json j = {{"kind", "endurance_risk"}, {"study", file.study.options.name}, {"uncertainty", uncertainty},
      {"factors", factors}, {"scalars", risk.inputs.scalars}, {"evaluations", risk.evaluations},
      {"full_flights", risk.full_flights}, {"plans", plans},
      {"navigation", navigation ? NavigationJson(*navigation) : json(nullptr)}};
  return j.dump(2) + "\n";
}

std::string RiskSamplesCsv(const RiskResult& risk, const std::vector<RiskSample>& samples) {
  std::string csv =
      "case,sample,feasible,range_km,route_energy_kWh,usable_kWh,reserve_kept,full_flown,full_ok,"
      "full_power_W,full_range_km,full_reserve_kept";
  for (const std::string& s : risk.inputs.scalars) {
    csv += ',';
    csv += s;
  }
  csv += "\n";
  std::vector<const RiskSample*> rows;
  for (const RiskSample& s : samples)
    if (s.block == 0 && s.evaluated) rows.push_back(&s);
  std::sort(rows.begin(), rows.end(), [](const RiskSample* a, const RiskSample* b) {
    return a->plan != b->plan ? a->plan < b->plan : a->sample < b->sample;
  });
  for (const RiskSample* s : rows) {
    csv += fmt::format("{},{},{},{},{},{},{},{},", s->plan, s->sample, s->feasible ? 1 : 0,
        Cell(s->range_m / 1e3), Cell(s->route_energy_J / kJPerKWh), Cell(s->usable_J / kJPerKWh),
        s->reserve_kept ? 1 : 0, s->full_flown ? 1 : 0);
    if (s->full_flown)
      csv += fmt::format("{},{},{},{}", s->full_ok ? 1 : 0, Cell(s->full_power_W),
          Cell(s->full_range_m / 1e3), s->full_reserve_kept ? 1 : 0);
    else csv += ",,,";
    for (std::size_t i = 0; i < risk.inputs.scalars.size(); ++i) {
      csv += ',';
      if (i < s->inputs.size()) csv += Cell(s->inputs[i]);
    }
    csv += "\n";
  }
  return csv;
}

void WriteRiskRun(const std::filesystem::path& dir, const StudyFile& file, const RiskResult& risk,
    const std::vector<RiskSample>& samples, const NavigationRisk* navigation) {
  std::filesystem::create_directories(dir);
  WriteFileAtomically(dir / "risk.json", RiskJson(file, risk, navigation));
  WriteFileAtomically(dir / "risk_samples.csv", RiskSamplesCsv(risk, samples));
  if (navigation) WriteFileAtomically(dir / "navigation_samples.csv", NavigationSamplesCsv(*navigation));
}

StoredRisk ReadRiskRun(const std::filesystem::path& dir) {
  StoredRisk r;
  if (!std::filesystem::exists(dir / "risk.json")) return r;
  const JsonFields j = JsonFields::Read(dir / "risk.json");
  const JsonFields u = j.Object("uncertainty");
  r.samples = u.Integer("samples");
  r.seed = static_cast<unsigned long long>(u.Number("seed"));
  for (const JsonFields& p : j.Objects("plans")) {
    StoredRiskPlan s;
    s.plan = p.Integer("case");
    s.label = p.Text("label");
    s.series = p.Text("series");
    s.stw_mps = p.Number("stw_mps");
    s.evaluated = p.Flag("evaluated");
    if (s.evaluated) {
      s.samples = p.Integer("samples");
      const JsonFields range = p.Object("range_km");
      s.range_p5_km = range.Object("p5").Number("value");
      s.range_p50_km = range.Object("p50").Number("value");
      s.range_p95_km = range.Object("p95").Number("value");
      s.range_mean_km = range.Object("mean").Number("value");
      s.range_p5_error_km = range.Object("p5").Number("error");
      s.range_p50_error_km = range.Object("p50").Number("error");
      s.range_p95_error_km = range.Object("p95").Number("error");
      s.range_mean_error_km = range.Object("mean").Number("error");
      s.range_sd_km = range.Number("sd");
      s.p_reserve_kept = p.Object("p_reserve_kept").Number("value");
      s.p_reserve_kept_error = p.Object("p_reserve_kept").Number("error");
      s.p_stop = p.Object("p_stop").Number("value");
      s.p_stop_error = p.Object("p_stop").Number("error");
      if (p.Has("full")) {
        const JsonFields f = p.Object("full");
        s.full_samples = f.Integer("samples");
        s.full_p_reserve_kept = f.Object("p_reserve_kept").Number("value");
        s.full_p_reserve_kept_error = f.Object("p_reserve_kept").Number("error");
      }
      for (const JsonFields& e : p.Objects("sensitivity")) {
        s.ranking.push_back(e.Text("factor"));
        StoredSensitivity x;
        x.factor = e.Text("factor");
        x.spearman = e.Number("spearman");
        if (e.Has("sobol_first")) {
          x.sobol_first = e.Object("sobol_first").Number("value");
          x.sobol_first_error = e.Object("sobol_first").Number("error");
          x.sobol_total = e.Object("sobol_total").Number("value");
          x.sobol_total_error = e.Object("sobol_total").Number("error");
        }
        s.sensitivity.push_back(x);
        if (e.Has("sobol_first")) {
          s.score_kind = "sobol_first";
          s.ranking_score.push_back(e.Object("sobol_first").Number("value"));
        } else {
          s.score_kind = "spearman";
          s.ranking_score.push_back(std::abs(e.Number("spearman")));
        }
      }
    }
    r.plans.push_back(s);
  }
  if (j.Has("navigation") && j.Dump("navigation", -1) != "null") {
    const JsonFields n = j.Object("navigation");
    StoredNavigation sn;
    sn.mission = n.Text("mission");
    sn.mission_name = n.Text("mission_name");
    sn.samples = n.Integer("samples");
    sn.seed = static_cast<unsigned long long>(n.Number("seed"));
    sn.track_length_km = n.Number("track_length_km");
    sn.track_duration_h = n.Number("track_duration_h");
    sn.flight_end_to_recovery_m = n.Number("flight_end_to_recovery_m");  // null: NaN
    for (const JsonFields& sc : n.Objects("scenarios")) {
      StoredNavigationScenario x;
      x.name = sc.Text("name");
      x.mean_error_m = sc.Number("mean_error_m");
      const JsonFields e = sc.Object("error_m");
      x.p5_m = e.Object("p5").Number("value");
      x.p50_m = e.Object("p50").Number("value");
      x.p95_m = e.Object("p95").Number("value");
      x.p50_error_m = e.Object("p50").Number("error");
      x.p95_error_m = e.Object("p95").Number("error");
      x.max_m = sc.Number("max_error_m");
      x.mean_fixes = sc.Number("mean_fixes");
      auto within = [](const std::vector<JsonFields>& list) {
        std::vector<StoredWithin> out;
        for (const JsonFields& w : list) {
          StoredWithin sw;
          sw.radius_m = w.Number("radius_m");
          sw.p = w.Number("p");
          sw.lo = w.Number("wilson95_lo");
          sw.hi = w.Number("wilson95_hi");
          sw.hits = w.Integer("hits");
          sw.worlds = w.Integer("worlds");
          out.push_back(sw);
        }
        return out;
      };
      x.within = within(sc.Objects("within"));
      if (sc.Has("captured")) {
        x.captured = within(sc.Objects("captured"));
        x.end_to_recovery_p50_m = sc.Object("end_to_recovery_p50_m").Number("value");
      }
      sn.scenarios.push_back(x);
    }
    r.navigation = sn;
  }
  return r;
}

std::vector<StoredRiskSample> ReadRiskSamples(const std::filesystem::path& dir) {
  std::vector<StoredRiskSample> out;
  const std::filesystem::path path = dir / "risk_samples.csv";
  if (!std::filesystem::exists(path)) return out;
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), 0, "", "", "a readable file");
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    std::stringstream ss(line);
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    return cells;
  };
  std::string line;
  if (!std::getline(in, line)) throw InputError(path.string(), 1, "", "", "a header row");
  const std::vector<std::string> header = split(line);
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw InputError(path.string(), 1, name, "", "a column '" + name + "'");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t c_case = column("case"), c_sample = column("sample"),
                    c_feasible = column("feasible"), c_range = column("range_km"),
                    c_kept = column("reserve_kept");
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size())
      throw InputError(path.string(), line_no, "", std::to_string(cells.size()) + " cells",
          fmt::format("{} cells, as the header", header.size()));
    auto number = [&](std::size_t c, bool empty_ok) {
      const std::string& t = cells[c];
      if (t.empty() && empty_ok) return static_cast<double>(NAN);
      char* end = nullptr;
      const double v = std::strtod(t.c_str(), &end);
      if (t.empty() || end != t.c_str() + t.size() || !std::isfinite(v))
        throw InputError(path.string(), line_no, header[c], t, "a finite number");
      return v;
    };
    StoredRiskSample s;
    s.plan = static_cast<int>(number(c_case, false));
    s.sample = static_cast<int>(number(c_sample, false));
    s.feasible = number(c_feasible, false) != 0;
    s.range_km = number(c_range, true);
    s.reserve_kept = number(c_kept, false) != 0;
    out.push_back(s);
  }
  return out;
}

std::string ChanceJson(const ChanceConstraint& c, const ChancePlanResult& r) {
  json steps = json::array();
  for (const BackoffStep& st : r.steps)
    steps.push_back(
        {{"backoff_kWh", Num(st.backoff_J / kJPerKWh)}, {"reserve_fraction", Num(st.reserve_fraction)},
            {"answered", st.answered}, {"p_reserve_kept", Est(st.p_kept)},
            {"margin_quantile_kWh", Num(st.margin_quantile_J / kJPerKWh)}});
  const json j = {{"kind", "chance_constraint"},
      {"constraint", {{"probability", c.probability}, {"samples", c.samples}, {"seed", c.seed},
                         {"capacity_sd", c.capacity_sd}, {"hotel_cv", c.hotel_cv},
                         {"current_sd_mps", c.current_sd_mps}}},
      {"ok", r.ok}, {"converged", r.converged}, {"message", r.message},
      {"nominal_budget_kWh", Num(r.nominal_budget_J / kJPerKWh)},
      {"backoff_kWh", Num(r.backoff_J / kJPerKWh)},
      {"duration_h", Num(r.plan.schedule.duration_s / 3600)},
      {"energy_kWh", Num(r.plan.schedule.energy_J / kJPerKWh)},
      {"p_reserve_kept_design", Est(r.p_kept_design)}, {"p_reserve_kept_check", Est(r.p_kept_check)},
      {"flight_energy_error", Num(r.full_energy_error)}, {"p_reserve_kept_flown", Est(r.p_kept_flown)},
      {"full_samples", r.full_samples}, {"full_failed", r.full_failed},
      {"p_reserve_kept_full", Est(r.p_kept_full)}, {"steps", steps}};
  return j.dump(2) + "\n";
}

void WriteChanceRun(
    const std::filesystem::path& dir, const ChanceConstraint& chance, const ChancePlanResult& result) {
  std::filesystem::create_directories(dir);
  WriteFileAtomically(dir / "chance.json", ChanceJson(chance, result));
}

}  // namespace simauv
