// simauv endurance: a what-if study of range and endurance, case by case, in parallel.
#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <thread>

#include "cli/command.h"
#include "endurance/study_runner.h"
#include "missions/control_reader.h"
#include "missions/study_reader.h"
#include "missions/vehicle_reader.h"

namespace simauv::cli {

namespace {

namespace fs = std::filesystem;
using namespace simauv::endurance;

constexpr double kJPerKWh = 3.6e6;
constexpr double kJPerWh = 3600.0;
constexpr double kDeg = 180.0 / M_PI;
// A case is "at the design speed" within this (m/s): range values are rounded to 1e-10.
constexpr double kSameSpeed = 1e-6;

struct EnduranceArgs {
  std::string study;
  std::string out;  // default: out/<study file stem>
  bool json = false;
  int threads = 0;
};

// --- CSV -----------------------------------------------------------------------------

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
  if (s.find_first_not_of("-0.") == std::string::npos) s = fmt::format("{:.{}f}", 0.0, decimals);  // no "-0.000"
  return s;
}

const char* kCsvColumns[] = {
    "case", "label", "series", "capacity_kWh", "capacity_fraction", "temperature_factor", "usable_kWh", "hotel_W",
    "speed_choice", "speed_mps", "current_mps", "payload_kg", "depth_m", "rpm", "power_W", "ground_speed_mps",
    "range_km", "endurance_h", "energy_Wh_per_km", "optimal_speed_mps", "optimal_range_km", "route_km",
    "route_energy_kWh", "margin_kWh", "margin_pct", "reaches_route", "optimiser_range_km", "confirmed",
    "full_range_km", "full_endurance_h", "full_energy_Wh_per_km", "full_power_W", "range_difference_pct", "status",
    "message"};

std::string CasesCsv(const Study& study, const StudyResult& res) {
  std::string s;
  for (const char* c : kCsvColumns) s += std::string(s.empty() ? "" : ",") + c;
  s += "\n";
  const double route_km = study.options.route_length_m / 1e3;
  for (const CaseResult& r : res.cases) {
    const CaseConditions& c = r.conditions;
    const CruiseFigures& q = r.quick;
    const bool have = q.feasible;
    const bool full = r.full && r.full->ok;
    std::vector<std::string> cells = {
        std::to_string(r.index), CsvText(r.spec.label), CsvText(r.spec.series), Cell(c.capacity_J / kJPerKWh, 3),
        Cell(c.capacity_fraction, 4), Cell(c.temperature_factor, 4), Cell(c.usable_J / kJPerKWh, 3),
        Cell(c.hotel_W, 1), SpeedChoiceName(r.spec.speed), Cell(r.speed_mps, 4, r.speed_mps > 0),
        Cell(c.current_mps, 3), Cell(c.ballast.payload_kg, 1), Cell(c.depth_m, 1), Cell(q.rpm, 2, have),
        Cell(q.power_W, 1, have), Cell(q.ground_speed_mps, 4, have), Cell(q.range_m / 1e3, 3, have),
        Cell(q.endurance_s / 3600, 3, have), Cell(q.energy_per_m_J * 1e3 / kJPerWh, 2, have),
        Cell(r.optimal.speed_mps, 4, r.optimal.ok), Cell(r.at_optimal.range_m / 1e3, 3, r.at_optimal.feasible),
        Cell(route_km, 3), Cell(q.route_energy_J / kJPerKWh, 3, have), Cell(q.margin_J / kJPerKWh, 3, have),
        Cell(100 * q.margin_fraction, 2, have), have ? (q.reaches_route ? "1" : "0") : "",
        Cell(r.schedule ? r.schedule->range_m / 1e3 : NAN, 3, r.schedule && r.schedule->ok), full ? "1" : "0",
        Cell(full ? r.full->range_m / 1e3 : NAN, 3, full), Cell(full ? r.full->endurance_s / 3600 : NAN, 3, full),
        Cell(full ? r.full->energy_per_m_J * 1e3 / kJPerWh : NAN, 2, full), Cell(full ? r.full->power_W : NAN, 1, full),
        Cell(100 * r.range_difference, 3, full), CaseStatusName(r.status), CsvText(r.message)};
    std::string line;
    for (const std::string& cell : cells) line += (line.empty() ? "" : ",") + cell;
    // The first cell is never empty, so `line` starts with the case number.
    s += line + "\n";
  }
  return s;
}

// --- JSON ----------------------------------------------------------------------------

nlohmann::json CaseSpecJson(const CaseSpec& c) {
  nlohmann::json j;
  j["capacity_kWh"] = c.capacity_kWh >= 0 ? nlohmann::json(c.capacity_kWh) : nlohmann::json("vehicle");
  j["capacity_fraction"] = c.capacity_fraction;
  j["temperature_factor"] = c.temperature_factor;
  j["hotel_W"] = c.hotel_W >= 0 ? nlohmann::json(c.hotel_W) : nlohmann::json("vehicle");
  j["speed_mps"] = c.speed == SpeedChoice::kFixed ? nlohmann::json(c.speed_mps) : nlohmann::json(SpeedChoiceName(c.speed));
  j["current_mps"] = c.current_mps;
  j["payload_kg"] = c.payload_kg >= 0 ? nlohmann::json(c.payload_kg) : nlohmann::json("vehicle");
  j["depth_m"] = c.depth_m;
  j["confirm"] = c.confirm;
  return j;
}

nlohmann::json CruiseJson(const CruiseFigures& f) {
  if (!f.feasible) return {{"feasible", false}, {"reason", f.reason}};
  return {{"feasible", true},
          {"speed_mps", Num(f.speed_mps, 6)},
          {"ground_speed_mps", Num(f.ground_speed_mps, 6)},
          {"rpm", Num(f.rpm, 3)},
          {"power_W", Num(f.power_W, 2)},
          {"range_km", Num(f.range_m / 1e3, 4)},
          {"endurance_h", Num(f.endurance_s / 3600, 4)},
          {"energy_Wh_per_km", Num(f.energy_per_m_J * 1e3 / kJPerWh, 3)},
          {"route_energy_kWh", Num(f.route_energy_J / kJPerKWh, 4)},
          {"margin_kWh", Num(f.margin_J / kJPerKWh, 4)},
          {"margin_pct", Num(100 * f.margin_fraction, 3)},
          {"reaches_route", f.reaches_route}};
}

nlohmann::json CaseJson(const CaseResult& r) {
  const CaseConditions& c = r.conditions;
  nlohmann::json j;
  j["case"] = r.index;
  j["label"] = r.spec.label;
  j["series"] = r.spec.series;
  j["status"] = CaseStatusName(r.status);
  if (!r.message.empty()) j["message"] = r.message;
  j["speed_choice"] = SpeedChoiceName(r.spec.speed);
  j["speed_mps"] = Num(r.speed_mps, 6);
  j["conditions"] = {{"capacity_kWh", Num(c.capacity_J / kJPerKWh, 6)},
                     {"capacity_fraction", c.capacity_fraction},
                     {"temperature_factor", c.temperature_factor},
                     {"effective_capacity_kWh", Num(c.effective_capacity_J / kJPerKWh, 6)},
                     {"initial_soc", c.initial_soc},
                     {"reserve_fraction", c.reserve_fraction},
                     {"usable_kWh", Num(c.usable_J / kJPerKWh, 6)},
                     {"hotel_W", c.hotel_W},
                     {"current_mps", c.current_mps},
                     {"payload_kg", c.ballast.payload_kg},
                     {"fore_fill_kg", Num(c.ballast.fore_fill_kg, 3)},
                     {"aft_fill_kg", Num(c.ballast.aft_fill_kg, 3)},
                     {"depth_m", c.depth_m},
                     {"confirm", r.spec.confirm}};
  j["quick"] = CruiseJson(r.quick);
  nlohmann::json o = {{"ok", r.optimal.ok}};
  if (r.optimal.ok) {
    o["speed_mps"] = Num(r.optimal.speed_mps, 6);
    o["energy_Wh_per_km"] = Num(r.optimal.energy_per_m_J * 1e3 / kJPerWh, 4);
    o["range_km"] = r.at_optimal.feasible ? Num(r.at_optimal.range_m / 1e3, 4) : nlohmann::json(nullptr);
    o["endurance_h"] = r.at_optimal.feasible ? Num(r.at_optimal.endurance_s / 3600, 4) : nlohmann::json(nullptr);
    o["at_speed_limit"] = r.optimal.at_bound;
  } else {
    o["message"] = r.optimal.message;
  }
  o["searched_mps"] = {Num(r.optimal.lower_mps, 6), Num(r.optimal.upper_mps, 6)};
  j["optimal"] = o;
  if (r.schedule) {
    const ScheduleAnswer& s = *r.schedule;
    j["optimiser"] = {{"ok", s.ok}, {"solver", s.solver}, {"status", s.status}, {"message", s.message},
                      {"iterations", s.iterations}, {"nodes", s.nodes}, {"mean_speed_mps", Num(s.mean_speed_mps, 6)},
                      {"min_speed_mps", Num(s.min_speed_mps, 6)}, {"max_speed_mps", Num(s.max_speed_mps, 6)},
                      {"range_km", Num(s.range_m / 1e3, 4)}, {"energy_kWh", Num(s.energy_J / kJPerKWh, 4)},
                      {"duration_h", Num(s.duration_s / 3600, 4)}};
  }
  if (r.full) {
    const FullSimulationFigures& f = *r.full;
    nlohmann::json fj = {{"ok", f.ok}, {"stop_reason", f.stop_reason}};
    if (!f.message.empty()) fj["message"] = f.message;
    if (f.ok) {
      fj.update({{"window_s", {Num(f.window_start_s, 3), Num(f.window_end_s, 3)}},
                 {"window_km", Num(f.window_m / 1e3, 6)},
                 {"window_energy_Wh", Num(f.window_energy_J / kJPerWh, 4)},
                 {"energy_Wh_per_km", Num(f.energy_per_m_J * 1e3 / kJPerWh, 4)},
                 {"power_W", Num(f.power_W, 3)},
                 {"ground_speed_mps", Num(f.ground_speed_mps, 6)},
                 {"mean_rpm", Num(f.mean_rpm, 3)},
                 {"mean_pitch_deg", Num(f.mean_pitch_rad * kDeg, 4)},
                 {"range_km", Num(f.range_m / 1e3, 4)},
                 {"endurance_h", Num(f.endurance_s / 3600, 4)},
                 {"range_difference_pct", Num(100 * r.range_difference, 4)}});
    }
    fj["simulated_s"] = Num(f.simulated_s, 3);
    fj["cvode_steps"] = f.stats.steps;
    j["full_simulation"] = fj;
  }
  return j;
}

nlohmann::json SummaryJson(const StudyFile& sf, const Vehicle& v, const StudyResult& res) {
  const Study& study = sf.study;
  const StudyOptions& o = study.options;
  nlohmann::json j;
  j["kind"] = "endurance";
  j["study"] = o.name;
  if (!o.description.empty()) j["description"] = o.description;
  j["vehicle"] = v.name;
  j["status"] = res.failed > 0 ? "failed" : "done";
  j["counts"] = {{"cases", res.cases.size()}, {"ok", res.ok}, {"infeasible", res.infeasible},
                 {"failed", res.failed}, {"confirmed", res.confirmed}};
  nlohmann::json axes = nlohmann::json::array();
  for (const SweepAxis& a : study.axes) axes.push_back({{"name", a.name}, {"values", a.values}});
  nlohmann::json config = {
      {"study_file", fs::absolute(sf.file).lexically_normal().string()},
      {"vehicle", sf.vehicle},
      {"vehicle_folder", fs::absolute(sf.vehicle_folder).lexically_normal().string()},
      {"vehicle_defaults", {{"capacity_kWh", v.power.battery_capacity_J / kJPerKWh}, {"initial_soc", v.power.initial_soc},
                            {"hotel_W", v.power.hotel_W}, {"payload_kg", v.mass.payload_kg}}},
      {"route_length_km", o.route_length_m / 1e3},
      {"quick_model", QuickModelName(o.quick_model)},
      {"water_density_kgpm3", o.water_density_kgpm3},
      {"initial_soc", o.initial_soc >= 0 ? nlohmann::json(o.initial_soc) : nlohmann::json("vehicle")},
      {"reserve_fraction", o.reserve_fraction},
      {"speed_limits_mps", {{"min", o.speed_min_mps}, {"max", o.speed_max_mps}}},
      {"min_ground_speed_mps", o.min_ground_speed_mps},
      {"payload_ballast", PayloadBallastName(o.payload_ballast)},
      {"confirmation", {{"settle_s", o.confirmation.settle_s}, {"length_km", o.confirmation.length_m / 1e3},
                        {"output_interval_s", o.confirmation.output_interval_s},
                        {"method", "RunMission, pilot mode, heading north, speed-over-ground set point V + c; "
                                   "energy per metre over the window after settling, scaled to the usable energy"}}},
      {"base", CaseSpecJson(study.base)},
      {"axes", axes},
      {"cases", nlohmann::json::array()}};
  for (const CaseSpec& c : study.cases) {
    nlohmann::json cj = CaseSpecJson(c);
    cj["label"] = c.label;
    config["cases"].push_back(cj);
  }
  j["configuration"] = config;

  // The design point against each series: the case at the design speed.
  if (o.design_point) {
    nlohmann::json d = {{"speed_mps", o.design_point->speed_mps}, {"range_km", o.design_point->range_m / 1e3}};
    nlohmann::json series = nlohmann::json::array();
    for (const CaseResult& r : res.cases) {
      if (r.spec.speed != SpeedChoice::kFixed || std::abs(r.speed_mps - o.design_point->speed_mps) > kSameSpeed) continue;
      nlohmann::json s = {{"series", r.spec.series}, {"case", r.index}};
      if (r.quick.feasible) {
        s["range_km"] = Num(r.quick.range_m / 1e3, 3);
        s["meets_design_range"] = r.quick.range_m >= o.design_point->range_m;
        s["range_over_design_pct"] = Num(100 * (r.quick.range_m / o.design_point->range_m - 1), 2);
      }
      series.push_back(s);
    }
    d["at_design_speed"] = series;
    j["design_point"] = d;
  }
  const CaseResult* best = nullptr;
  for (const CaseResult& r : res.cases)
    if (r.quick.feasible && (!best || r.quick.range_m > best->quick.range_m)) best = &r;
  if (best)
    j["longest_range"] = {{"case", best->index}, {"label", best->spec.label}, {"range_km", Num(best->quick.range_m / 1e3, 3)},
                          {"speed_mps", Num(best->speed_mps, 4)}};
  nlohmann::json agreement = {{"confirmed", res.confirmed},
                              {"max_abs_range_difference_pct", Num(100 * res.max_abs_range_difference, 4)},
                              {"requirement_pct", 2.0}};
  j["quick_vs_full"] = agreement;
  nlohmann::json cases = nlohmann::json::array();
  for (const CaseResult& r : res.cases) cases.push_back(CaseJson(r));
  j["cases"] = cases;
  return j;
}

// --- stdout --------------------------------------------------------------------------

std::string Fixed(double x, int width, int decimals, bool applies = true) {
  if (!applies || !std::isfinite(x)) return fmt::format("{:>{}}", "-", width);
  return fmt::format("{:{}.{}f}", x, width, decimals);
}

void PrintTable(const StudyFile& sf, const Vehicle& v, const StudyResult& res) {
  const StudyOptions& o = sf.study.options;
  fmt::print("{} ({}): {} cases, quick model {}, route {:.0f} km\n", o.name, v.name, res.cases.size(),
             QuickModelName(o.quick_model), o.route_length_m / 1e3);
  std::size_t w = 5;
  for (const CaseResult& r : res.cases) w = std::max(w, r.spec.label.size());
  w = std::min<std::size_t>(w, 48);
  fmt::print("{:>4}  {:<{}} {:>7} {:>6} {:>6} {:>6} {:>7} {:>7} {:>7} {:>7} {:>6} {:>8} {:>7} {:>8} {:>6}\n", "case",
             "label", w, "usable", "hotel", "speed", "curr", "power", "range", "endur", "e", "v*", "margin", "margin",
             "full", "diff");
  fmt::print("{:>4}  {:<{}} {:>7} {:>6} {:>6} {:>6} {:>7} {:>7} {:>7} {:>7} {:>6} {:>8} {:>7} {:>8} {:>6}\n", "", "", w,
             "kWh", "W", "m/s", "m/s", "W", "km", "h", "Wh/km", "m/s", "kWh", "%", "km", "%");
  for (const CaseResult& r : res.cases) {
    const CruiseFigures& q = r.quick;
    const bool f = q.feasible, full = r.full && r.full->ok;
    std::string label = r.spec.label.size() > w ? r.spec.label.substr(0, w - 3) + "..." : r.spec.label;
    fmt::print("{:>4}  {:<{}} {} {} {} {} {} {} {} {} {} {} {} {} {}{}\n", r.index, label, w,
               Fixed(r.conditions.usable_J / kJPerKWh, 7, 1), Fixed(r.conditions.hotel_W, 6, 0),
               Fixed(r.speed_mps, 6, 3, r.speed_mps > 0), Fixed(r.conditions.current_mps, 6, 2),
               Fixed(q.power_W, 7, 0, f), Fixed(q.range_m / 1e3, 7, 1, f), Fixed(q.endurance_s / 3600, 7, 1, f),
               Fixed(q.energy_per_m_J * 1e3 / kJPerWh, 7, 1, f), Fixed(r.optimal.speed_mps, 6, 3, r.optimal.ok),
               Fixed(q.margin_J / kJPerKWh, 8, 1, f), Fixed(100 * q.margin_fraction, 7, 1, f),
               Fixed(full ? r.full->range_m / 1e3 : NAN, 8, 1, full), Fixed(100 * r.range_difference, 6, 2, full),
               r.status == CaseStatus::kOk ? "" : fmt::format("  {}: {}", CaseStatusName(r.status), r.message));
  }
  // Range against speed per series, when the study sweeps fixed speeds.
  std::vector<std::string> series;
  std::vector<double> speeds;
  std::map<std::pair<std::string, double>, const CaseResult*> cell;
  for (const CaseResult& r : res.cases) {
    if (r.spec.speed != SpeedChoice::kFixed || !r.quick.feasible) continue;
    if (std::find(series.begin(), series.end(), r.spec.series) == series.end()) series.push_back(r.spec.series);
    if (std::find(speeds.begin(), speeds.end(), r.speed_mps) == speeds.end()) speeds.push_back(r.speed_mps);
    cell[{r.spec.series, r.speed_mps}] = &r;
  }
  std::sort(speeds.begin(), speeds.end());
  // Only series swept over speed make columns.
  std::vector<std::string> swept;
  for (const std::string& s : series) {
    int n = 0;
    for (double sp : speeds) n += cell.count({s, sp}) ? 1 : 0;
    if (n >= 2) swept.push_back(s);
  }
  series = swept;
  std::vector<double> kept;
  for (double sp : speeds)
    for (const std::string& s : series)
      if (cell.count({s, sp}) && (kept.empty() || kept.back() != sp)) kept.push_back(sp);
  speeds = kept;
  if (speeds.size() >= 2 && !series.empty() && series.size() <= 8) {
    fmt::print("\nrange km (endurance h) against speed through the water:\n{:>6}", "m/s");
    for (const std::string& s : series) fmt::print("  {:>18}", s.size() > 18 ? s.substr(0, 18) : s);
    fmt::print("\n");
    for (double sp : speeds) {
      const bool design = o.design_point && std::abs(sp - o.design_point->speed_mps) < kSameSpeed;
      fmt::print("{:6.2f}", sp);
      for (const std::string& s : series) {
        auto it = cell.find({s, sp});
        if (it == cell.end()) {
          fmt::print("  {:>18}", "-");
        } else {
          fmt::print("  {:>18}", fmt::format("{:.0f} ({:.1f})", it->second->quick.range_m / 1e3,
                                             it->second->quick.endurance_s / 3600));
        }
      }
      fmt::print("{}\n", design ? "  <- design speed" : "");
    }
    if (o.design_point)
      fmt::print("design point: {:.2f} m/s, {:.0f} km\n", o.design_point->speed_mps, o.design_point->range_m / 1e3);
  }
  if (res.confirmed > 0)
    fmt::print("\nquick model against the full simulation: {} case(s) confirmed, largest range difference {:.2f} %\n",
               res.confirmed, 100 * res.max_abs_range_difference);
}

// A progress bar on stderr, redrawn in place.
class ProgressBar {
 public:
  void Draw(int done, int total) {
    constexpr int kWidth = 40;
    constexpr double kRedraw_s = 0.1;  // at most ten redraws a second, and the last
    const auto now = std::chrono::steady_clock::now();
    if (drawn_ && done < total && std::chrono::duration<double>(now - last_).count() < kRedraw_s) return;
    last_ = now;
    const double fraction = total > 0 ? static_cast<double>(done) / total : 1.0;
    const int filled = static_cast<int>(std::lround(fraction * kWidth));
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    fmt::print(stderr, "\r[{}{}] {}/{} cases  {:.1f} s", std::string(filled, '#'), std::string(kWidth - filled, '.'),
               done, total, wall);
    std::fflush(stderr);
    drawn_ = true;
  }
  void Clear() {
    if (drawn_) fmt::print(stderr, "\r{}\r", std::string(72, ' '));
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_ = start_;
  bool drawn_ = false;
};

int RunEndurance(const EnduranceArgs& a) {
  const StudyFile sf = ReadStudy(a.study);
  const Vehicle v = ReadVehicle(sf.vehicle_folder);
  const ControllerGains gains = ReadControllerGains(sf.vehicle_folder, v);
  RunOptions ro;
  ro.threads = a.threads;
  const bool tty = isatty(fileno(stderr)) != 0;
  ProgressBar bar;
  if (tty) ro.progress = [&bar](int done, int total) { bar.Draw(done, total); };
  const StudyResult res = RunStudy(v, gains, sf.study, ro);
  if (tty) bar.Clear();

  const fs::path out = a.out.empty() ? fs::path("out") / fs::path(a.study).stem() : fs::path(a.out);
  const nlohmann::json summary = SummaryJson(sf, v, res);
  WriteFileAtomically(out / "cases.csv", CasesCsv(sf.study, res));
  WriteFileAtomically(out / "summary.json", summary.dump(2) + "\n");
  if (a.json) {
    fmt::print("{}\n", summary.dump(2));
  } else {
    PrintTable(sf, v, res);
    fmt::print("\n{} cases in {:.2f} s wall on {} thread(s) ({:.1f} cases/s); wrote {} and {}\n", res.cases.size(),
               res.wall_time_s, res.threads, res.wall_time_s > 0 ? res.cases.size() / res.wall_time_s : 0.0,
               (out / "cases.csv").string(), (out / "summary.json").string());
  }
  if (res.failed > 0) {
    for (const CaseResult& r : res.cases)
      if (r.status == CaseStatus::kFailed)
        throw NumericalFailure(fmt::format("{} of {} cases failed; case {} ({}): {}", res.failed, res.cases.size(),
                                           r.index, r.spec.label, r.message));
  }
  return kDone;
}

}  // namespace

void RegisterEndurance(CLI::App& app, Action* action) {
  auto a = std::make_shared<EnduranceArgs>();
  CLI::App* sub = app.add_subcommand(
      "endurance", "What-if study of range, endurance, energy per km, optimal speed and route margin (endurance/README.md)");
  sub->add_option("study", a->study, "study YAML file (endurance/README.md §6)")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", a->out, "output folder (default: out/<study file name>)");
  sub->add_option("--threads", a->threads, "worker threads (0: all cores)")->capture_default_str()->check(CLI::Range(0, 1024));
  sub->add_flag("--json", a->json, "print the summary JSON instead of the table");
  sub->callback([a, action] { *action = [a] { return RunEndurance(*a); }; });
}

}  // namespace simauv::cli
