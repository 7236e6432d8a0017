// The endurance command's outputs: cases.csv and summary.json, written and read back.
#include "missions/study_io.h"

#include <fmt/core.h>

#include <cmath>
#include <fstream>

#include "core/units.h"
#include "missions/input_error.h"
#include "missions/input_file.h"
#include "missions/json_fields.h"
#include "missions/output_files.h"

namespace simauv {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace simauv::endurance;

constexpr const char* kKind = "endurance";

json Num(double x, int decimals = -1) { return JsonNumber(x, decimals); }

// --- cases.csv -------------------------------------------------------------------------

std::string CsvText(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// A fixed-decimal cell, empty when not finite or not applicable.
std::string Cell(double x, int decimals, bool applies = true) {
  if (!applies || !std::isfinite(x)) return "";
  std::string s = fmt::format("{:.{}f}", x, decimals);
  if (s.find_first_not_of("-0.") == std::string::npos)
    s = fmt::format("{:.{}f}", 0.0, decimals);  // no "-0.000"
  return s;
}

const char* kCsvColumns[] = {"case", "label", "series", "capacity_kWh", "capacity_fraction",
    "temperature_factor", "usable_kWh", "hotel_W", "speed_choice", "stw_mps", "current_mps",
    "payload_kg", "depth_m", "rpm", "power_W", "sog_mps", "range_km", "endurance_h", "energy_Wh_per_km",
    "optimal_stw_mps", "optimal_range_km", "route_km", "route_energy_kWh", "margin_kWh", "margin_pct",
    "reaches_route", "optimiser_range_km", "confirmed", "full_range_km", "full_endurance_h",
    "full_energy_Wh_per_km", "full_power_W", "range_difference_pct", "status", "message"};

std::string CasesCsv(const StudyRecord& rec) {
  std::string s;
  for (const char* c : kCsvColumns) s += std::string(s.empty() ? "" : ",") + c;
  s += "\n";
  const double route_km = rec.route_length_m / 1e3;
  for (const StudyCaseRecord& r : rec.case_records) {
    const CaseConditions& c = r.conditions;
    const CruiseFigures& q = r.quick;
    const bool have = q.feasible;
    const bool full = r.full && r.full->ok;
    std::vector<std::string> cells = {std::to_string(r.index), CsvText(r.label), CsvText(r.series),
        Cell(c.capacity_J / kJPerKWh, 3), Cell(c.capacity_fraction, 4), Cell(c.temperature_factor, 4),
        Cell(c.usable_J / kJPerKWh, 3), Cell(c.hotel_W, 1), r.speed_choice,
        Cell(r.stw_mps, 4, r.stw_mps > 0), Cell(c.current_mps, 3), Cell(c.ballast.payload_kg, 1),
        Cell(c.depth_m, 1), Cell(q.rpm, 2, have), Cell(q.power_W, 1, have), Cell(q.sog_mps, 4, have),
        Cell(q.range_m / 1e3, 3, have), Cell(q.endurance_s / 3600, 3, have),
        Cell(q.energy_per_m_J * 1e3 / kJPerWh, 2, have), Cell(r.optimal.stw_mps, 4, r.optimal.ok),
        Cell(r.at_optimal.range_m / 1e3, 3, r.at_optimal.feasible), Cell(route_km, 3),
        Cell(q.route_energy_J / kJPerKWh, 3, have), Cell(q.margin_J / kJPerKWh, 3, have),
        Cell(100 * q.margin_fraction, 2, have), have ? (q.reaches_route ? "1" : "0") : "",
        Cell(r.schedule ? r.schedule->range_m / 1e3 : NAN, 3, r.schedule && r.schedule->ok),
        full ? "1" : "0", Cell(full ? r.full->range_m / 1e3 : NAN, 3, full),
        Cell(full ? r.full->endurance_s / 3600 : NAN, 3, full),
        Cell(full ? r.full->energy_per_m_J * 1e3 / kJPerWh : NAN, 2, full),
        Cell(full ? r.full->power_W : NAN, 1, full), Cell(100 * r.range_difference, 3, full), r.status,
        CsvText(r.message)};
    std::string line;
    for (const std::string& cell : cells) line += (line.empty() ? "" : ",") + cell;
    s += line + "\n";
  }
  return s;
}

// --- summary.json ----------------------------------------------------------------------

json CruiseJson(const CruiseFigures& f) {
  if (!f.feasible) return {{"feasible", false}, {"reason", f.reason}};
  return {{"feasible", true}, {"stw_mps", Num(f.stw_mps, 6)}, {"sog_mps", Num(f.sog_mps, 6)},
      {"rpm", Num(f.rpm, 3)}, {"power_W", Num(f.power_W, 2)}, {"range_km", Num(f.range_m / 1e3, 4)},
      {"endurance_h", Num(f.endurance_s / 3600, 4)},
      {"energy_Wh_per_km", Num(f.energy_per_m_J * 1e3 / kJPerWh, 3)},
      {"route_energy_kWh", Num(f.route_energy_J / kJPerKWh, 4)},
      {"margin_kWh", Num(f.margin_J / kJPerKWh, 4)}, {"margin_pct", Num(100 * f.margin_fraction, 3)},
      {"reaches_route", f.reaches_route}};
}

json CaseJson(const StudyCaseRecord& r) {
  const CaseConditions& c = r.conditions;
  json j;
  j["case"] = r.index;
  j["label"] = r.label;
  j["series"] = r.series;
  j["status"] = r.status;
  if (!r.message.empty()) j["message"] = r.message;
  j["speed_choice"] = r.speed_choice;
  j["stw_mps"] = Num(r.stw_mps, 6);
  j["conditions"] = {{"capacity_kWh", Num(c.capacity_J / kJPerKWh, 6)},
      {"capacity_fraction", c.capacity_fraction}, {"temperature_factor", c.temperature_factor},
      {"effective_capacity_kWh", Num(c.effective_capacity_J / kJPerKWh, 6)},
      {"initial_soc", c.initial_soc}, {"reserve_fraction", c.reserve_fraction},
      {"usable_kWh", Num(c.usable_J / kJPerKWh, 6)}, {"hotel_W", c.hotel_W},
      {"current_mps", c.current_mps}, {"payload_kg", c.ballast.payload_kg},
      {"fore_fill_kg", Num(c.ballast.fore_fill_kg, 3)}, {"aft_fill_kg", Num(c.ballast.aft_fill_kg, 3)},
      {"depth_m", c.depth_m}, {"confirm", r.confirm}};
  j["quick"] = CruiseJson(r.quick);
  json o = {{"ok", r.optimal.ok}};
  if (r.optimal.ok) {
    o["stw_mps"] = Num(r.optimal.stw_mps, 6);
    o["energy_Wh_per_km"] = Num(r.optimal.energy_per_m_J * 1e3 / kJPerWh, 4);
    o["range_km"] = r.at_optimal.feasible ? Num(r.at_optimal.range_m / 1e3, 4) : json(nullptr);
    o["endurance_h"] = r.at_optimal.feasible ? Num(r.at_optimal.endurance_s / 3600, 4) : json(nullptr);
    o["at_speed_limit"] = r.optimal.at_bound;
  } else {
    o["message"] = r.optimal.message;
  }
  o["searched_mps"] = {Num(r.optimal.lower_mps, 6), Num(r.optimal.upper_mps, 6)};
  j["optimal"] = o;
  if (r.schedule) {
    const ScheduleAnswer& s = *r.schedule;
    j["optimiser"] = {{"ok", s.ok}, {"solver", s.solver}, {"status", s.status}, {"message", s.message},
        {"iterations", s.iterations}, {"nodes", s.nodes}, {"mean_stw_mps", Num(s.mean_stw_mps, 6)},
        {"min_stw_mps", Num(s.min_stw_mps, 6)}, {"max_stw_mps", Num(s.max_stw_mps, 6)},
        {"range_km", Num(s.range_m / 1e3, 4)}, {"energy_kWh", Num(s.energy_J / kJPerKWh, 4)},
        {"duration_h", Num(s.duration_s / 3600, 4)}};
  }
  if (r.full) {
    const FullSimulationFigures& f = *r.full;
    json fj = {{"ok", f.ok}, {"stop_reason", f.stop_reason}};
    if (!f.message.empty()) fj["message"] = f.message;
    if (f.ok) {
      fj.update({{"window_s", {Num(f.window_start_s, 3), Num(f.window_end_s, 3)}},
          {"window_km", Num(f.window_m / 1e3, 6)},
          {"window_energy_Wh", Num(f.window_energy_J / kJPerWh, 4)},
          {"energy_Wh_per_km", Num(f.energy_per_m_J * 1e3 / kJPerWh, 4)}, {"power_W", Num(f.power_W, 3)},
          {"sog_mps", Num(f.sog_mps, 6)}, {"mean_rpm", Num(f.mean_rpm, 3)},
          {"mean_pitch_deg", Num(f.mean_pitch_rad * kDegPerRad, 4)},
          {"range_km", Num(f.range_m / 1e3, 4)}, {"endurance_h", Num(f.endurance_s / 3600, 4)},
          {"range_difference_pct", Num(100 * r.range_difference, 4)}});
    }
    fj["simulated_s"] = Num(f.simulated_s, 3);
    fj["cvode_steps"] = f.stats.steps;
    j["full_simulation"] = fj;
  }
  return j;
}

json SummaryJson(const StudyRecord& r) {
  json j;
  j["kind"] = kKind;
  j["study"] = r.study;
  if (!r.description.empty()) j["description"] = r.description;
  j["vehicle"] = r.vehicle;
  j["status"] = r.status;
  j["counts"] = {{"cases", r.cases}, {"ok", r.ok}, {"infeasible", r.infeasible}, {"failed", r.failed},
      {"confirmed", r.confirmed}};
  j["configuration"] = r.configuration;
  if (r.design_point) {
    const DesignPointSummary& d = *r.design_point;
    json series = json::array();
    for (const DesignPointCase& c : d.at_design_speed) {
      json s = {{"series", c.series}, {"case", c.case_index}};
      if (c.feasible) {
        s["range_km"] = Num(c.range_m / 1e3, 3);
        s["meets_design_range"] = c.meets_design_range;
        s["range_over_design_pct"] = Num(100 * c.range_over_design, 2);
      }
      series.push_back(s);
    }
    j["design_point"] = {
        {"stw_mps", d.stw_mps}, {"range_km", d.range_m / 1e3}, {"at_design_speed", series}};
  }
  if (r.longest_range)
    j["longest_range"] = {{"case", r.longest_range->case_index}, {"label", r.longest_range->label},
        {"range_km", Num(r.longest_range->range_m / 1e3, 3)},
        {"stw_mps", Num(r.longest_range->stw_mps, 4)}};
  j["quick_vs_full"] = {{"confirmed", r.confirmed},
      {"max_abs_range_difference_pct", Num(100 * r.max_abs_range_difference, 4)},
      {"requirement_pct", Num(100 * r.requirement, 6)}};
  json cases = json::array();
  for (const StudyCaseRecord& c : r.case_records) cases.push_back(CaseJson(c));
  j["cases"] = cases;
  return j;
}

// --- Reading ---------------------------------------------------------------------------

CruiseFigures ReadCruise(const JsonFields& q) {
  CruiseFigures f;
  f.feasible = q.Flag("feasible");
  if (!f.feasible) {
    f.reason = q.Text("reason");
    return f;
  }
  f.stw_mps = q.Number("stw_mps");
  f.sog_mps = q.Number("sog_mps");
  f.rpm = q.Number("rpm");
  f.power_W = q.Number("power_W");
  f.range_m = q.Number("range_km") * 1e3;
  f.endurance_s = q.Number("endurance_h") * 3600;
  f.energy_per_m_J = q.Number("energy_Wh_per_km") * kJPerWh / 1e3;
  f.route_energy_J = q.Number("route_energy_kWh") * kJPerKWh;
  f.margin_J = q.Number("margin_kWh") * kJPerKWh;
  f.margin_fraction = q.Number("margin_pct") / 100;
  f.reaches_route = q.Flag("reaches_route");
  return f;
}

StudyCaseRecord ReadCase(const JsonFields& j) {
  StudyCaseRecord r;
  r.index = j.Integer("case");
  r.label = j.Text("label");
  r.series = j.Text("series");
  r.status = j.Text("status");
  r.message = j.TextOr("message", "");
  r.speed_choice = j.Text("speed_choice");
  r.stw_mps = j.Number("stw_mps");
  const JsonFields c = j.Object("conditions");
  CaseConditions& k = r.conditions;
  k.capacity_J = c.Number("capacity_kWh") * kJPerKWh;
  k.capacity_fraction = c.Number("capacity_fraction");
  k.temperature_factor = c.Number("temperature_factor");
  k.effective_capacity_J = c.Number("effective_capacity_kWh") * kJPerKWh;
  k.initial_soc = c.Number("initial_soc");
  k.reserve_fraction = c.Number("reserve_fraction");
  k.usable_J = c.Number("usable_kWh") * kJPerKWh;
  k.hotel_W = c.Number("hotel_W");
  k.current_mps = c.Number("current_mps");
  k.ballast.payload_kg = c.Number("payload_kg");
  k.ballast.fore_fill_kg = c.Number("fore_fill_kg");
  k.ballast.aft_fill_kg = c.Number("aft_fill_kg");
  k.depth_m = c.Number("depth_m");
  r.confirm = c.Flag("confirm");
  r.quick = ReadCruise(j.Object("quick"));
  const JsonFields o = j.Object("optimal");
  r.optimal.ok = o.Flag("ok");
  if (r.optimal.ok) {
    r.optimal.stw_mps = o.Number("stw_mps");
    r.optimal.energy_per_m_J = o.Number("energy_Wh_per_km") * kJPerWh / 1e3;
    r.at_optimal.range_m = o.Number("range_km") * 1e3;
    r.at_optimal.endurance_s = o.Number("endurance_h") * 3600;
    r.at_optimal.feasible = std::isfinite(r.at_optimal.range_m);
    r.optimal.at_bound = o.Flag("at_speed_limit");
  } else {
    r.optimal.message = o.Text("message");
  }
  const std::vector<double> searched = o.Numbers("searched_mps");
  if (searched.size() != 2)
    throw InputError(
        o.file(), 0, o.KeyPath("searched_mps"), o.Dump("searched_mps", -1), "[lower, upper]");
  r.optimal.lower_mps = searched[0], r.optimal.upper_mps = searched[1];
  if (j.Has("optimiser")) {
    const JsonFields s = j.Object("optimiser");
    ScheduleAnswer a;
    a.ok = s.Flag("ok");
    a.solver = s.Text("solver");
    a.status = s.Text("status");
    a.message = s.Text("message");
    a.iterations = s.Integer("iterations");
    a.nodes = s.Integer("nodes");
    a.mean_stw_mps = s.Number("mean_stw_mps");
    a.min_stw_mps = s.Number("min_stw_mps");
    a.max_stw_mps = s.Number("max_stw_mps");
    a.range_m = s.Number("range_km") * 1e3;
    a.energy_J = s.Number("energy_kWh") * kJPerKWh;
    a.duration_s = s.Number("duration_h") * 3600;
    r.schedule = a;
  }
  r.range_difference = NAN;
  if (j.Has("full_simulation")) {
    const JsonFields f = j.Object("full_simulation");
    FullSimulationFigures x;
    x.ok = f.Flag("ok");
    x.stop_reason = f.Text("stop_reason");
    x.message = f.TextOr("message", "");
    if (x.ok) {
      const std::vector<double> window = f.Numbers("window_s");
      if (window.size() != 2)
        throw InputError(f.file(), 0, f.KeyPath("window_s"), f.Dump("window_s", -1), "[start, end]");
      x.window_start_s = window[0], x.window_end_s = window[1];
      x.window_m = f.Number("window_km") * 1e3;
      x.window_energy_J = f.Number("window_energy_Wh") * kJPerWh;
      x.energy_per_m_J = f.Number("energy_Wh_per_km") * kJPerWh / 1e3;
      x.power_W = f.Number("power_W");
      x.sog_mps = f.Number("sog_mps");
      x.mean_rpm = f.Number("mean_rpm");
      x.mean_pitch_rad = f.Number("mean_pitch_deg") / kDegPerRad;
      x.range_m = f.Number("range_km") * 1e3;
      x.endurance_s = f.Number("endurance_h") * 3600;
      r.range_difference = f.Number("range_difference_pct") / 100;
    }
    x.simulated_s = f.Number("simulated_s");
    x.stats.steps = static_cast<long>(f.Number("cvode_steps"));
    r.full = x;
  }
  return r;
}

// The cells of one CSV line; quoted cells may hold commas and doubled quotes.
std::vector<std::string> CsvCells(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      cells.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

std::vector<StudyCaseRow> ReadCaseRows(const fs::path& file) {
  std::ifstream in = OpenInputFile(file, "cases.csv written by simauv endurance");
  std::string header, line;
  std::getline(in, header);
  std::string expected;
  for (const char* c : kCsvColumns) expected += std::string(expected.empty() ? "" : ",") + c;
  if (header != expected)
    throw InputError(file.string(), 1, "", header.substr(0, 72), "the header " + expected);
  constexpr std::size_t kColumns = sizeof(kCsvColumns) / sizeof(kCsvColumns[0]);
  std::vector<StudyCaseRow> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const std::vector<std::string> c = CsvCells(line);
    if (c.size() != kColumns)
      throw InputError(file.string(), n, "", std::to_string(c.size()) + " cells",
          std::to_string(kColumns) + " cells");
    auto number = [&](std::size_t k) {
      if (c[k].empty()) return static_cast<double>(NAN);
      std::size_t used = 0;
      double x = NAN;
      try {
        x = std::stod(c[k], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != c[k].size())
        throw InputError(file.string(), n, kCsvColumns[k], c[k], "a number or an empty cell");
      return x;
    };
    StudyCaseRow r;
    r.index = static_cast<int>(number(0));
    r.label = c[1], r.series = c[2], r.speed_choice = c[8], r.status = c[33], r.message = c[34];
    double* fields[] = {
        &r.capacity_kWh, &r.capacity_fraction, &r.temperature_factor, &r.usable_kWh, &r.hotel_W};
    for (std::size_t k = 0; k < 5; ++k) *fields[k] = number(3 + k);
    double* more[] = {&r.stw_mps, &r.current_mps, &r.payload_kg, &r.depth_m, &r.rpm, &r.power_W,
        &r.sog_mps, &r.range_km, &r.endurance_h, &r.energy_Wh_per_km, &r.optimal_stw_mps,
        &r.optimal_range_km, &r.route_km, &r.route_energy_kWh, &r.margin_kWh, &r.margin_pct,
        &r.reaches_route, &r.optimiser_range_km};
    for (std::size_t k = 0; k < 18; ++k) *more[k] = number(9 + k);
    r.confirmed = number(27) == 1;
    double* full[] = {&r.full_range_km, &r.full_endurance_h, &r.full_energy_Wh_per_km, &r.full_power_W,
        &r.range_difference_pct};
    for (std::size_t k = 0; k < 5; ++k) *full[k] = number(28 + k);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

std::string StudySummaryJson(const StudyRecord& record) { return SummaryJson(record).dump(2); }

std::string ConfigurationShown(const StudyRecord& record) {
  json shown = record.configuration;
  if (shown.contains("cases"))
    shown["cases"] = fmt::format("{} cases: see summary.json", shown["cases"].size());
  return shown.dump(2);
}

void WriteStudyRun(const fs::path& dir, const StudyRecord& record) {
  WriteFileAtomically(dir / "cases.csv", CasesCsv(record));
  WriteFileAtomically(dir / "summary.json", StudySummaryJson(record) + "\n");
}

StudyRecord ReadStudyRun(const fs::path& dir) {
  const JsonFields j = JsonFields::Read(dir / "summary.json");
  const std::string kind = j.Text("kind");
  if (kind != kKind)
    throw InputError(j.file(), 0, "kind", kind, "\"endurance\" (the summary of simauv endurance)");
  StudyRecord r;
  r.study = j.Text("study");
  r.description = j.TextOr("description", "");
  r.vehicle = j.Text("vehicle");
  r.status = j.Text("status");
  const JsonFields n = j.Object("counts");
  r.cases = n.Integer("cases");
  r.ok = n.Integer("ok");
  r.infeasible = n.Integer("infeasible");
  r.failed = n.Integer("failed");
  r.confirmed = n.Integer("confirmed");
  const JsonFields config = j.Object("configuration");
  r.quick_model = config.Text("quick_model");
  r.route_length_m = config.Number("route_length_km") * 1e3;
  r.configuration = json::parse(j.Dump("configuration"));
  if (j.Has("design_point")) {
    const JsonFields d = j.Object("design_point");
    DesignPointSummary s;
    s.stw_mps = d.Number("stw_mps");
    s.range_m = d.Number("range_km") * 1e3;
    for (const JsonFields& c : d.Objects("at_design_speed")) {
      DesignPointCase x;
      x.series = c.Text("series");
      x.case_index = c.Integer("case");
      x.feasible = c.Has("range_km");
      if (x.feasible) {
        x.range_m = c.Number("range_km") * 1e3;
        x.meets_design_range = c.Flag("meets_design_range");
        x.range_over_design = c.Number("range_over_design_pct") / 100;
      }
      s.at_design_speed.push_back(x);
    }
    r.design_point = s;
  }
  if (j.Has("longest_range")) {
    const JsonFields l = j.Object("longest_range");
    r.longest_range = LongestRange{
        l.Integer("case"), l.Text("label"), l.Number("range_km") * 1e3, l.Number("stw_mps")};
  }
  const JsonFields q = j.Object("quick_vs_full");
  r.max_abs_range_difference = q.Number("max_abs_range_difference_pct") / 100;
  r.requirement = q.Number("requirement_pct") / 100;
  for (const JsonFields& c : j.Objects("cases")) r.case_records.push_back(ReadCase(c));
  r.case_rows = ReadCaseRows(dir / "cases.csv");
  if (r.case_rows.size() != r.case_records.size())
    throw InputError((dir / "cases.csv").string(), 0, "", std::to_string(r.case_rows.size()) + " rows",
        "one row per case of summary.json (" + std::to_string(r.case_records.size()) + ")");
  if (static_cast<int>(r.case_records.size()) != r.cases)
    throw InputError(j.file(), 0, "cases", std::to_string(r.case_records.size()) + " cases",
        "as many as counts.cases (" + std::to_string(r.cases) + ")");
  return r;
}

}  // namespace simauv
