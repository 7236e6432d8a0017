// The optimize command's outputs: schedule.csv and summary.json, written and read back.
#include "missions/schedule_io.h"

#include <fmt/core.h>

#include <cmath>

#include "core/units.h"
#include "missions/csv_table.h"
#include "missions/input_error.h"
#include "missions/json_fields.h"
#include "missions/output_files.h"

namespace simauv {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace simauv::optimize;
constexpr const char* kKind = "schedule";
constexpr const char* kCsvHeader =
    "distance_m,time_s,leg,stw_mps,sog_mps,rpm,power_W,energy_Wh,soc,depth_m,heading_deg,outbound,"
    "midpoint";

json Num(double x, int decimals = -1) { return JsonNumber(x, decimals); }

std::string ScheduleCsv(const ScheduleRecord& r) {
  std::string csv = std::string(kCsvHeader) + "\n";
  for (const ScheduleNode& n : r.nodes) {
    csv += fmt::format(
        "{:.3f},{:.3f},{},{:.6f},{:.6f},{:.4f},{:.4f},{:.6f},{:.8f},{:.2f},{:.3f},{},{}\n", n.distance_m,
        n.time_s, n.leg + 1, n.stw_mps, n.sog_mps, n.rpm, n.power_W, n.energy_J / kJPerWh, n.soc,
        n.depth_m, n.heading_rad * kDegPerRad, n.outbound ? 1 : 0, n.midpoint ? 1 : 0);
  }
  return csv;
}

json ConstantJson(const ConstantSpeedPlan& c) {
  return {{"feasible", c.feasible}, {"stw_mps", Num(c.stw_mps, 6)}, {"rpm", Num(c.rpm_first, 3)},
      {"range_m", Num(c.range_m, 3)}, {"energy_Wh", Num(c.energy_J / kJPerWh, 4)},
      {"duration_s", Num(c.duration_s, 3)}, {"message", c.message}};
}

json FlightJson(const FlightCheck& f) {
  return {{"ok", f.ok}, {"method", f.method}, {"message", f.message},
      {"distance_m", Num(f.distance_m, 3)},
      {"predicted_energy_Wh", Num(f.predicted_energy_J / kJPerWh, 4)},
      {"simulated_energy_Wh", Num(f.simulated_energy_J / kJPerWh, 4)},
      {"predicted_electrical_Wh", Num(f.predicted_electrical_J / kJPerWh, 4)},
      {"simulated_electrical_Wh", Num(f.simulated_electrical_J / kJPerWh, 4)},
      {"predicted_duration_s", Num(f.predicted_duration_s, 3)},
      {"simulated_duration_s", Num(f.simulated_duration_s, 3)}, {"energy_error", Num(f.energy_error, 6)},
      {"duration_error", Num(f.duration_error, 6)}, {"max_pitch_deg", Num(f.max_pitch_deg, 3)},
      {"depth_error_m", Num(f.depth_error_m, 3)}, {"integrator_steps", f.integrator_steps},
      {"wall_time_s", Num(f.wall_time_s, 3)}};
}

json SummaryJson(const ScheduleRecord& r) {
  const SolverReport& s = r.solver_report;
  const bool answer = r.has_answer;
  auto figure = [answer](double x, int decimals) { return answer ? Num(x, decimals) : json(nullptr); };
  json j;
  j["kind"] = kKind;
  j["problem"] = r.problem_file;
  j["name"] = r.name;
  j["vehicle"] = r.vehicle;
  j["objective"] = r.objective;
  j["solver"] = r.solver;
  j["status"] = r.status;
  j["message"] = r.message;
  j["iterations"] = s.iterations;
  j["solve_wall_s"] = Num(s.solve_wall_s, 4);
  j["solver_status"] = s.status;
  j["hessian"] = s.hessian;
  j["scheme"] = s.scheme;
  j["nodes"] = s.nodes;
  j["variables"] = s.variables;
  j["constraints"] = s.constraints;
  j["max_constraint_violation"] = Num(s.max_constraint_violation);
  j["has_answer"] = answer;
  j["range_m"] = figure(r.range_m, 3);
  j["end_distance_m"] = figure(r.end_distance_m, 3);
  j["energy_Wh"] = figure(r.energy_J / kJPerWh, 4);
  j["electrical_energy_Wh"] = figure(r.electrical_energy_J / kJPerWh, 4);
  j["duration_s"] = figure(r.duration_s, 3);
  j["final_soc"] = figure(r.final_soc, 6);
  j["budget_Wh"] = Num(r.budget_J / kJPerWh, 4);
  const DefectReport& d = r.defect;
  j["max_defect"] = d.computed ? Num(d.max_defect) : json(nullptr);
  j["defect"] = {{"max_energy_defect_Wh", Num(d.max_energy_defect_J / kJPerWh)},
      {"max_time_defect_s", Num(d.max_time_defect_s)},
      {"end_energy_drift_Wh", Num(d.end_energy_drift_J / kJPerWh)},
      {"end_time_drift_s", Num(d.end_time_drift_s)},
      {"max_torque_violation_Nm", Num(d.max_torque_violation_Nm)},
      {"max_power_violation_W", Num(d.max_power_violation_W)}, {"substeps", d.substeps}};
  j["constant_speed"] = ConstantJson(r.constant);
  if (!r.gain_measure.empty()) j["gain_over_constant"] = {{r.gain_measure, Num(r.gain_fraction, 6)}};
  if (r.infeasibility) {
    const Infeasibility& f = *r.infeasibility;
    j["infeasibility"] = {{"reason", f.reason}, {"message", f.message},
        {"needed_Wh", Num(f.needed_J / kJPerWh, 3)}, {"available_Wh", Num(f.available_J / kJPerWh, 3)},
        {"farthest_m", Num(f.farthest_m, 3)}, {"farthest_stw_mps", Num(f.farthest_stw_mps, 4)},
        {"farthest_duration_s", Num(f.farthest_duration_s, 3)}};
  }
  if (r.flight) j["flight_check"] = FlightJson(*r.flight);
  j["notes"] = r.notes;
  json legs = json::array();
  for (const SegmentSummary& g : r.segments) {
    legs.push_back({{"leg", g.leg + 1}, {"outbound", g.outbound}, {"from_m", Num(g.from_m, 3)},
        {"to_m", Num(g.to_m, 3)}, {"stw_mps", Num(g.stw_mps, 5)}, {"stw_min_mps", Num(g.stw_min_mps, 5)},
        {"stw_max_mps", Num(g.stw_max_mps, 5)}, {"sog_mps", Num(g.sog_mps, 5)}, {"rpm", Num(g.rpm, 3)},
        {"power_W", Num(g.power_W, 3)}, {"duration_s", Num(g.duration_s, 3)},
        {"energy_Wh", Num(g.energy_J / kJPerWh, 4)}});
  }
  j["segments"] = legs;
  j["configuration"] = r.configuration;
  return j;
}

// --- Reading ---------------------------------------------------------------------------

FlightCheck ReadFlight(const JsonFields& f) {
  FlightCheck c;
  c.ok = f.Flag("ok");
  c.method = f.Text("method");
  c.message = f.Text("message");
  c.distance_m = f.Number("distance_m");
  c.predicted_energy_J = f.Number("predicted_energy_Wh") * kJPerWh;
  c.simulated_energy_J = f.Number("simulated_energy_Wh") * kJPerWh;
  c.predicted_electrical_J = f.Number("predicted_electrical_Wh") * kJPerWh;
  c.simulated_electrical_J = f.Number("simulated_electrical_Wh") * kJPerWh;
  c.predicted_duration_s = f.Number("predicted_duration_s");
  c.simulated_duration_s = f.Number("simulated_duration_s");
  c.energy_error = f.Number("energy_error");
  c.duration_error = f.Number("duration_error");
  c.max_pitch_deg = f.Number("max_pitch_deg");
  c.depth_error_m = f.Number("depth_error_m");
  c.integrator_steps = static_cast<long>(f.Number("integrator_steps"));
  c.wall_time_s = f.Number("wall_time_s");
  return c;
}

std::vector<ScheduleNode> ReadNodes(const fs::path& file) {
  const CsvTable t = ReadCsvTable(file);
  const std::string header = [&] {
    std::string h;
    for (const std::string& c : t.columns) h += (h.empty() ? "" : ",") + c;
    return h;
  }();
  if (header != kCsvHeader)
    throw InputError(t.file, 1, "", header, std::string("the header ") + kCsvHeader);
  std::vector<ScheduleNode> nodes;
  for (const std::vector<double>& row : t.rows) {
    ScheduleNode n;
    n.distance_m = row[0];
    n.time_s = row[1];
    n.leg = static_cast<int>(std::lround(row[2])) - 1;
    n.stw_mps = row[3];
    n.sog_mps = row[4];
    n.rpm = row[5];
    n.power_W = row[6];
    n.energy_J = row[7] * kJPerWh;
    n.soc = row[8];
    n.depth_m = row[9];
    n.heading_rad = row[10] / kDegPerRad;
    n.outbound = row[11] != 0;
    n.midpoint = row[12] != 0;
    nodes.push_back(n);
  }
  return nodes;
}

}  // namespace

std::string ScheduleSummaryJson(const ScheduleRecord& record) { return SummaryJson(record).dump(2); }

void WriteScheduleRun(const fs::path& dir, const ScheduleRecord& record) {
  WriteFileAtomically(dir / "schedule.csv", ScheduleCsv(record));
  WriteFileAtomically(dir / "summary.json", ScheduleSummaryJson(record) + "\n");
}

ScheduleRecord ReadScheduleRun(const fs::path& dir) {
  const JsonFields j = JsonFields::Read(dir / "summary.json");
  const std::string kind = j.Text("kind");
  if (kind != kKind)
    throw InputError(j.file(), 0, "kind", kind, "\"schedule\" (the summary of simauv optimize)");
  ScheduleRecord r;
  r.problem_file = j.Text("problem");
  r.name = j.Text("name");
  r.vehicle = j.Text("vehicle");
  r.objective = j.Text("objective");
  r.solver = j.Text("solver");
  r.status = j.Text("status");
  r.message = j.Text("message");
  SolverReport& s = r.solver_report;
  s.solver = r.solver;
  s.iterations = j.Integer("iterations");
  if (j.Has("solve_time_s"))
    throw InputError(j.file(), 0, "solve_time_s", "(present)",
        "'solve_wall_s': the key was renamed (a wall-clock time; written by simauv before session "
        "6: run optimize again)");
  s.solve_wall_s = j.Number("solve_wall_s");
  s.status = j.Text("solver_status");
  s.hessian = j.Text("hessian");
  s.scheme = j.Text("scheme");
  s.nodes = j.Integer("nodes");
  s.variables = j.Integer("variables");
  s.constraints = j.Integer("constraints");
  s.max_constraint_violation = j.Number("max_constraint_violation");
  r.has_answer = j.Flag("has_answer");
  r.range_m = j.Number("range_m");
  r.end_distance_m = j.Number("end_distance_m");
  r.energy_J = j.Number("energy_Wh") * kJPerWh;
  r.electrical_energy_J = j.Number("electrical_energy_Wh") * kJPerWh;
  r.duration_s = j.Number("duration_s");
  r.final_soc = j.Number("final_soc");
  r.budget_J = j.Number("budget_Wh") * kJPerWh;
  DefectReport& d = r.defect;
  d.max_defect = j.Number("max_defect");
  d.computed = std::isfinite(d.max_defect);
  const JsonFields dj = j.Object("defect");
  d.max_energy_defect_J = dj.Number("max_energy_defect_Wh") * kJPerWh;
  d.max_time_defect_s = dj.Number("max_time_defect_s");
  d.end_energy_drift_J = dj.Number("end_energy_drift_Wh") * kJPerWh;
  d.end_time_drift_s = dj.Number("end_time_drift_s");
  d.max_torque_violation_Nm = dj.Number("max_torque_violation_Nm");
  d.max_power_violation_W = dj.Number("max_power_violation_W");
  d.substeps = dj.Integer("substeps");
  const JsonFields cj = j.Object("constant_speed");
  ConstantSpeedPlan& c = r.constant;
  c.feasible = cj.Flag("feasible");
  c.stw_mps = cj.Number("stw_mps");
  c.rpm_first = cj.Number("rpm");
  c.range_m = cj.Number("range_m");
  c.energy_J = cj.Number("energy_Wh") * kJPerWh;
  c.duration_s = cj.Number("duration_s");
  c.message = cj.Text("message");
  if (j.Has("gain_over_constant")) {
    const JsonFields g = j.Object("gain_over_constant");
    for (const char* measure : {"range_fraction", "time_fraction", "energy_fraction"})
      if (g.Has(measure)) r.gain_measure = measure, r.gain_fraction = g.Number(measure);
    if (r.gain_measure.empty())
      throw InputError(j.file(), 0, "gain_over_constant.range_fraction", "",
          "range_fraction, time_fraction or energy_fraction");
  }
  if (j.Has("infeasibility")) {
    const JsonFields f = j.Object("infeasibility");
    Infeasibility x;
    x.reason = f.Text("reason");
    x.message = f.Text("message");
    x.needed_J = f.Number("needed_Wh") * kJPerWh;
    x.available_J = f.Number("available_Wh") * kJPerWh;
    x.farthest_m = f.Number("farthest_m");
    x.farthest_stw_mps = f.Number("farthest_stw_mps");
    x.farthest_duration_s = f.Number("farthest_duration_s");
    r.infeasibility = x;
  }
  if (j.Has("flight_check")) r.flight = ReadFlight(j.Object("flight_check"));
  r.notes = j.Texts("notes");
  for (const JsonFields& g : j.Objects("segments")) {
    SegmentSummary s;
    s.leg = g.Integer("leg") - 1;
    s.outbound = g.Flag("outbound");
    s.from_m = g.Number("from_m");
    s.to_m = g.Number("to_m");
    s.stw_mps = g.Number("stw_mps");
    s.stw_min_mps = g.Number("stw_min_mps");
    s.stw_max_mps = g.Number("stw_max_mps");
    s.sog_mps = g.Number("sog_mps");
    s.rpm = g.Number("rpm");
    s.power_W = g.Number("power_W");
    s.duration_s = g.Number("duration_s");
    s.energy_J = g.Number("energy_Wh") * kJPerWh;
    r.segments.push_back(s);
  }
  r.configuration = nlohmann::json::parse(j.Dump("configuration"));
  r.nodes = ReadNodes(dir / "schedule.csv");
  return r;
}

}  // namespace simauv
