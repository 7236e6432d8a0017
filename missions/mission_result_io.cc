// summary.json of a simulate run: written key by key from RunSummary, read back with errors
// naming file and key.  Degrees and Wh at this boundary only.
#include "missions/mission_result_io.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/units.h"
#include "missions/input_error.h"
#include "missions/input_file.h"
#include "missions/output_files.h"
#include "missions/run_configuration.h"
#include "missions/time_series_log.h"

namespace simauv {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
constexpr char kSimulationKind[] = "simulation";
constexpr char kIntegratorMethod[] = "CVODE BDF, dense direct";

json IntegratorJson(const IntegratorStats& s, const IntegratorOptions& o) {
  return {{"method", kIntegratorMethod}, {"steps", s.steps}, {"rhs_evals", s.rhs_evals},
      {"jacobian_evals", s.jacobian_evals}, {"nonlinear_iters", s.nonlinear_iters},
      {"error_test_fails", s.error_test_fails}, {"convergence_fails", s.convergence_fails},
      {"linear_setups", s.linear_setups}, {"last_step_s", JsonNumber(s.last_step_s, 6)},
      {"relative_tolerance", o.relative_tolerance}, {"max_step_s", o.max_step_s}};
}

json PlaneExtremeJson(const PlaneExtreme& e) {
  return {{"value", JsonNumber(e.value * kDegPerRad, 3)}, {"plane", e.plane}};
}

// The extremes every run has; cross-track only where there is a track to follow.
void PutExtremes(const RunExtremes& e, bool cross_track, json* j) {
  (*j)["max_depth_m"] = JsonNumber(e.max_depth_m, 3);
  (*j)["min_depth_m"] = JsonNumber(e.min_depth_m, 3);
  (*j)["min_pitch_deg"] = JsonNumber(e.min_pitch_rad * kDegPerRad, 3);
  (*j)["max_pitch_deg"] = JsonNumber(e.max_pitch_rad * kDegPerRad, 3);
  (*j)["max_abs_pitch_deg"] = JsonNumber(e.max_abs_pitch_rad * kDegPerRad, 3);
  (*j)["max_abs_roll_deg"] = JsonNumber(e.max_abs_roll_rad * kDegPerRad, 3);
  if (cross_track) (*j)["max_abs_cross_track_m"] = JsonNumber(e.max_abs_cross_track_m, 3);
  (*j)["max_plane_rate_degps"] = PlaneExtremeJson(e.max_plane_rate_radps);
  (*j)["max_plane_angle_deg"] = PlaneExtremeJson(e.max_plane_angle_rad);
  json surfacings = json::array();
  for (const SurfacingEvent& ev : e.surfacings)
    surfacings.push_back(
        {{"start_s", JsonNumber(ev.start_s, 3)}, {"duration_s", JsonNumber(ev.duration_s, 3)},
            {"ended", ev.ended}, {"min_hull_immersion", JsonNumber(ev.min_immersion, 4)}});
  (*j)["surfacings"] = surfacings;
}

// Faults fired and the reaction (core/faults.h), and the time at each limit.
void PutFaultsAndLimits(const RunSummary& s, json* j) {
  json faults = json::array();
  for (const FaultEvent& f : s.fault_events)
    faults.push_back({{"t_s", JsonNumber(f.t_s, 3)}, {"what", f.what}, {"detail", f.detail}});
  (*j)["faults"] = faults;
  json limits = json::array();
  for (const SaturationCount& c : s.saturations)
    limits.push_back({{"what", c.what}, {"time_s", JsonNumber(c.time_s, 3)}, {"episodes", c.episodes}});
  (*j)["saturations"] = limits;
}

json DiveClimbJson(const DiveClimbAnalysis& a) {
  const DiveClimbMetrics& m = a.metrics;
  json d = {{"valid", m.valid}, {"dive_order_s", JsonNumber(a.dive_order_s)},
      {"climb_order_s", JsonNumber(a.climb_order_s)},
      {"orders", a.orders_from_run ? "from the run's depth set point" : "from the mission"},
      {"upper_m", a.upper_m}, {"lower_m", a.lower_m}};
  if (!m.valid) d["message"] = m.message;
  if (m.valid) {
    d["dive_rate_mps"] = JsonNumber(m.dive_rate_mps, 4);
    d["climb_rate_mps"] = JsonNumber(m.climb_rate_mps, 4);
    d["dive_trajectory_deg"] = JsonNumber(m.dive_trajectory_rad * kDegPerRad, 3);
    d["climb_trajectory_deg"] = JsonNumber(m.climb_trajectory_rad * kDegPerRad, 3);
    d["max_dive_pitch_deg"] = JsonNumber(m.max_dive_pitch_rad * kDegPerRad, 3);
    d["max_climb_pitch_deg"] = JsonNumber(m.max_climb_pitch_rad * kDegPerRad, 3);
    d["peak_descent_rate_mps"] = JsonNumber(m.peak_descent_rate_mps, 4);
    d["peak_ascent_rate_mps"] = JsonNumber(m.peak_ascent_rate_mps, 4);
  }
  return d;
}

json SteadyJson(const SteadyMeans& m) {
  // samples as a JSON float, as it has always been written
  json d = {
      {"from_s", m.from_s}, {"to_s", JsonNumber(m.to_s)}, {"samples", static_cast<double>(m.samples)}};
  if (m.samples > 0)
    d.update({{"sog_mps", JsonNumber(m.sog_mps, 4)}, {"stw_mps", JsonNumber(m.stw_mps, 4)},
        {"rpm", JsonNumber(m.rpm, 3)}, {"pitch_deg", JsonNumber(m.pitch_rad * kDegPerRad, 3)},
        {"electrical_power_W", JsonNumber(m.electrical_power_W, 2)}});
  return d;
}

json SummaryJson(const MissionRun& run) {
  const RunSummary& s = run.summary;
  const MissionSpec& spec = run.mission.spec;
  const RunFinalState& f = s.final_state;
  json j;
  j["kind"] = kSimulationKind;
  j["open_loop"] = false;
  j["status"] = s.ok ? "done" : "failed";
  j["stop_reason"] = s.stop_reason;
  if (!s.message.empty()) j["message"] = s.message;
  j["mission"] = spec.name;
  j["vehicle"] = run.vehicle.name;
  j["navigation_mode"] = NavigationModeName(spec.mode);
  j["duration_s"] = JsonNumber(s.duration_s, 3);
  j["duration_h"] = JsonNumber(s.duration_s / 3600, 4);
  if (s.has_samples) {
    j["distance_over_ground_m"] = JsonNumber(s.distance_over_ground_m, 2);
    j["distance_through_water_m"] = JsonNumber(s.distance_through_water_m, 2);
    j["energy_Wh"] = JsonNumber(f.energy_J / kJPerWh, 3);
    j["final_soc"] = JsonNumber(f.soc, 6);
    j["final_position"] = {{"north_m", JsonNumber(f.north_m, 2)}, {"east_m", JsonNumber(f.east_m, 2)},
        {"depth_m", JsonNumber(f.depth_m, 3)}};
    if (run.frame) {
      const GeoPoint p = run.frame->ToGeographic(f.north_m, f.east_m);
      j["final_position"]["latitude_deg"] = JsonNumber(p.latitude_deg, 7);
      j["final_position"]["longitude_deg"] = JsonNumber(p.longitude_deg, 7);
    }
    if (s.waypoints_reached >= 0) j["waypoints_reached"] = s.waypoints_reached;
    j["final_payload_kg"] = JsonNumber(f.payload_kg, 3);
    j["final_tanks_kg"] = {{"fore", JsonNumber(f.fore_kg, 3)}, {"aft", JsonNumber(f.aft_kg, 3)}};
  }
  PutExtremes(s.extremes, true, &j);
  if (s.dive_climb) j["dive_climb"] = DiveClimbJson(*s.dive_climb);
  if (s.steady) j["steady"] = SteadyJson(*s.steady);
  j["integrator"] = IntegratorJson(s.integrator, run.options);
  j["controller_ticks"] = s.controller_ticks;
  PutFaultsAndLimits(s, &j);
  if (s.navigation) {
    const NavigationOutcome& n = *s.navigation;
    json nav = {{"source", NavigationSourceName(n.source)},
        {"final_error_m", JsonNumber(n.final_error_m, 3)},
        {"final_error_north_m", JsonNumber(n.final_error_north_m, 3)},
        {"final_error_east_m", JsonNumber(n.final_error_east_m, 3)},
        {"final_error_percent_of_distance", JsonNumber(100 * n.final_error_fraction, 4)},
        {"max_error_m", JsonNumber(n.max_error_m, 3)}, {"fixes", n.fixes}};
    if (n.has_first_fix)
      nav["first_fix"] = {{"t_s", JsonNumber(n.first_fix_t_s, 3)},
          {"error_before_m", JsonNumber(n.first_fix_error_before_m, 3)},
          {"error_after_m", JsonNumber(n.first_fix_error_after_m, 3)}};
    if (n.has_recovery)
      nav["recovery"] = {{"miss_m", JsonNumber(n.recovery_miss_m, 3)},
          {"capture_radius_m", JsonNumber(n.capture_radius_m, 3)}, {"captured", n.captured}};
    j["navigation"] = nav;
  }
  if (run.loop_check.run) {
    // The loops linearised at the start before the flight (design/closed_loop.h): warnings only.
    const LoopCheck& c = run.loop_check;
    j["loop_check"] = {{"stw_mps", JsonNumber(c.stw_mps, 4)}, {"depth_m", JsonNumber(c.depth_m, 3)},
        {"warnings", c.warnings}, {"notes", c.notes}};
    if (!c.failure.empty()) j["loop_check"]["failure"] = c.failure;
  }
  j["wall_time_s"] = JsonNumber(s.wall_time_s, 4);
  j["real_time_factor"] = JsonNumber(s.RealTimeFactor(), 1);
  j["cpu_time_s"] = JsonNumber(run.cpu_time_s, 4);
  j["config"] = MissionConfigurationJson(run);
  j["total_wall_time_s"] = JsonNumber(run.total_wall_time_s, 4);
  return j;
}

json SummaryJson(const PilotFlight& flight) {
  const RunSummary& s = flight.result.summary;
  const TrimResult& trim = flight.result.trim;
  json j;
  j["kind"] = kSimulationKind;
  j["open_loop"] = true;
  j["status"] = flight.result.status == PilotStatus::kDone          ? "done"
                : flight.result.status == PilotStatus::kTrimFailure ? "trim_failure"
                                                                    : "integrator_failure";
  if (!s.ok) j["message"] = s.message;
  j["vehicle"] = flight.vehicle.name;
  j["mode"] = "pilot";
  j["duration_s"] = JsonNumber(s.duration_s, 3);
  j["distance_over_ground_m"] = JsonNumber(s.distance_over_ground_m, 2);
  j["distance_through_water_m"] = JsonNumber(s.distance_through_water_m, 2);
  j["energy_Wh"] = JsonNumber(s.final_state.energy_J / kJPerWh, 3);
  j["final_soc"] = JsonNumber(s.final_state.soc, 6);
  PutExtremes(s.extremes, false, &j);
  j["initial_trim"] = {{"stw_mps", JsonNumber(trim.stw_mps, 4)}, {"rpm", JsonNumber(trim.rpm, 3)},
      {"pitch_deg", JsonNumber(trim.pitch_rad * kDegPerRad, 4)}};
  j["integrator"] = IntegratorJson(s.integrator, IntegratorOptions{});
  j["wall_time_s"] = JsonNumber(s.wall_time_s, 4);
  j["real_time_factor"] = JsonNumber(s.RealTimeFactor(), 1);
  j["config"] = PilotConfigurationJson(flight.inputs);
  return j;
}

// --- Reading -----------------------------------------------------------------------------

// Typed access to one summary.json: every miss names the file and the dotted key.
class JsonFields {
 public:
  JsonFields(std::string file, const json& root) : file_(std::move(file)), root_(root) {}

  const json* Find(const std::string& key) const {
    const json* j = &root_;
    std::size_t from = 0;
    while (true) {
      const std::size_t dot = key.find('.', from);
      const std::string part =
          key.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
      if (!j->is_object() || !j->contains(part)) return nullptr;
      j = &(*j)[part];
      if (dot == std::string::npos) return j;
      from = dot + 1;
    }
  }
  const json& Require(const std::string& key, const char* expected) const {
    const json* j = Find(key);
    if (!j) throw InputError(file_, 0, key, "", expected);
    return *j;
  }
  // A number; JSON null (how NaN is written) reads as NaN.
  double Number(const std::string& key) const {
    const json& j = Require(key, "a number");
    if (j.is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!j.is_number()) throw InputError(file_, 0, key, Text(j), "a number");
    return j.get<double>();
  }
  double NumberOr(const std::string& key, double fallback) const {
    return Find(key) ? Number(key) : fallback;
  }
  long Integer(const std::string& key) const {
    const json& j = Require(key, "an integer");
    if (!j.is_number_integer()) throw InputError(file_, 0, key, Text(j), "an integer");
    return j.get<long>();
  }
  std::string String(const std::string& key) const {
    const json& j = Require(key, "a string");
    if (!j.is_string()) throw InputError(file_, 0, key, Text(j), "a string");
    return j.get<std::string>();
  }
  std::string StringOr(const std::string& key, const std::string& fallback) const {
    return Find(key) ? String(key) : fallback;
  }
  bool Bool(const std::string& key) const {
    const json& j = Require(key, "true or false");
    if (!j.is_boolean()) throw InputError(file_, 0, key, Text(j), "true or false");
    return j.get<bool>();
  }
  const std::string& file() const { return file_; }

 private:
  static std::string Text(const json& j) {
    const std::string s = j.dump();
    return s.size() > 72 ? s.substr(0, 69) + "..." : s;
  }
  std::string file_;
  const json& root_;
};

json ParseFile(const fs::path& file) {
  std::ifstream in = OpenInputFile(file, "a readable summary.json");
  try {
    return json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(file.string(), 0, "", e.what(), "valid JSON");
  }
}

PlaneExtreme ReadPlaneExtreme(const JsonFields& f, const std::string& key) {
  return {f.Number(key + ".value") / kDegPerRad, f.String(key + ".plane")};
}

RunExtremes ReadExtremes(const JsonFields& f, bool open_loop) {
  RunExtremes e;
  e.max_depth_m = f.Number("max_depth_m");
  e.min_depth_m = f.Number("min_depth_m");
  e.min_pitch_rad = f.Number("min_pitch_deg") / kDegPerRad;
  e.max_pitch_rad = f.Number("max_pitch_deg") / kDegPerRad;
  e.max_abs_pitch_rad = f.Number("max_abs_pitch_deg") / kDegPerRad;
  e.max_abs_roll_rad = f.Number("max_abs_roll_deg") / kDegPerRad;
  if (!open_loop) e.max_abs_cross_track_m = f.Number("max_abs_cross_track_m");
  e.max_plane_rate_radps = ReadPlaneExtreme(f, "max_plane_rate_degps");
  e.max_plane_angle_rad = ReadPlaneExtreme(f, "max_plane_angle_deg");
  // Absent in summaries written before the sea surface was modelled.
  if (const json* a = f.Find("surfacings")) {
    if (!a->is_array())
      throw InputError(f.file(), 0, "surfacings", a->dump(), "an array of surfacing events");
    for (std::size_t i = 0; i < a->size(); ++i) {
      // Keyed by its place in the array, so a miss names "surfacings[i].start_s".
      const std::string name = "surfacings[" + std::to_string(i) + "]";
      const json one = {{name, (*a)[i]}};
      const JsonFields g(f.file(), one);
      const std::string k = name + ".";
      SurfacingEvent ev;
      ev.start_s = g.Number(k + "start_s");
      ev.duration_s = g.Number(k + "duration_s");
      ev.ended = g.Bool(k + "ended");
      ev.min_immersion = g.Number(k + "min_hull_immersion");
      e.surfacings.push_back(ev);
    }
  }
  return e;
}

// Absent in summaries written before faults were modelled.
void ReadFaultsAndLimits(const JsonFields& f, RunSummary* r) {
  for (const char* key : {"faults", "saturations"}) {
    const json* a = f.Find(key);
    if (!a) continue;
    if (!a->is_array()) throw InputError(f.file(), 0, key, a->dump(), "an array");
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string name = std::string(key) + "[" + std::to_string(i) + "]";
      const json one = {{name, (*a)[i]}};
      const JsonFields g(f.file(), one);
      const std::string k = name + ".";
      if (std::string(key) == "faults")
        r->fault_events.push_back({g.Number(k + "t_s"), g.String(k + "what"), g.String(k + "detail")});
      else
        r->saturations.push_back(
            {g.String(k + "what"), g.Number(k + "time_s"), static_cast<int>(g.Integer(k + "episodes"))});
    }
  }
}

DiveClimbAnalysis ReadDiveClimb(const JsonFields& f) {
  DiveClimbAnalysis a;
  DiveClimbMetrics& m = a.metrics;
  m.valid = f.Bool("dive_climb.valid");
  a.dive_order_s = f.Number("dive_climb.dive_order_s");
  a.climb_order_s = f.Number("dive_climb.climb_order_s");
  a.orders_from_run = f.String("dive_climb.orders") != "from the mission";
  a.upper_m = f.Number("dive_climb.upper_m");
  a.lower_m = f.Number("dive_climb.lower_m");
  if (!m.valid) {
    m.message = f.String("dive_climb.message");
    return a;
  }
  m.dive_rate_mps = f.Number("dive_climb.dive_rate_mps");
  m.climb_rate_mps = f.Number("dive_climb.climb_rate_mps");
  m.dive_trajectory_rad = f.Number("dive_climb.dive_trajectory_deg") / kDegPerRad;
  m.climb_trajectory_rad = f.Number("dive_climb.climb_trajectory_deg") / kDegPerRad;
  m.max_dive_pitch_rad = f.Number("dive_climb.max_dive_pitch_deg") / kDegPerRad;
  m.max_climb_pitch_rad = f.Number("dive_climb.max_climb_pitch_deg") / kDegPerRad;
  m.peak_descent_rate_mps = f.Number("dive_climb.peak_descent_rate_mps");
  m.peak_ascent_rate_mps = f.Number("dive_climb.peak_ascent_rate_mps");
  return a;
}

SteadyMeans ReadSteady(const JsonFields& f) {
  SteadyMeans m;
  m.from_s = f.Number("steady.from_s");
  m.to_s = f.Number("steady.to_s");
  if (std::isnan(m.to_s)) m.to_s = std::numeric_limits<double>::infinity();  // written as null
  m.samples = static_cast<int>(f.Number("steady.samples"));
  if (m.samples == 0) return m;
  m.sog_mps = f.Number("steady.sog_mps");
  m.stw_mps = f.Number("steady.stw_mps");
  m.rpm = f.Number("steady.rpm");
  m.pitch_rad = f.Number("steady.pitch_deg") / kDegPerRad;
  m.electrical_power_W = f.Number("steady.electrical_power_W");
  return m;
}

IntegratorStats ReadIntegrator(const JsonFields& f) {
  IntegratorStats s;
  s.steps = f.Integer("integrator.steps");
  s.rhs_evals = f.Integer("integrator.rhs_evals");
  s.jacobian_evals = f.Integer("integrator.jacobian_evals");
  s.nonlinear_iters = f.Integer("integrator.nonlinear_iters");
  s.error_test_fails = f.Integer("integrator.error_test_fails");
  s.convergence_fails = f.Integer("integrator.convergence_fails");
  s.linear_setups = f.Integer("integrator.linear_setups");
  s.last_step_s = f.Number("integrator.last_step_s");
  return s;
}

}  // namespace

std::string SummaryJsonText(const MissionRun& run) { return SummaryJson(run).dump(2) + "\n"; }
std::string SummaryJsonText(const PilotFlight& flight) { return SummaryJson(flight).dump(2) + "\n"; }

void WriteRunFolder(const fs::path& out, const MissionRun& run) {
  WriteFileAtomically(out / "timeseries.csv", TimeSeriesCsv(run.vehicle, run.mission.spec.environment,
                                                  run.result, run.frame ? &*run.frame : nullptr));
  WriteFileAtomically(out / "summary.json", SummaryJsonText(run));
}

void WriteRunFolder(const fs::path& out, const PilotFlight& flight) {
  const Environment env = [&] {
    Environment e;
    e.current_N_mps = Vec3(flight.inputs.current_north_mps, flight.inputs.current_east_mps, 0);
    return e;
  }();
  WriteFileAtomically(
      out / "timeseries.csv", TimeSeriesCsv(flight.vehicle, env, flight.result.simulation));
  WriteFileAtomically(out / "summary.json", SummaryJsonText(flight));
}

StoredSimulation ReadSimulationSummary(const fs::path& file) {
  const json root = ParseFile(file);
  const JsonFields f(file.string(), root);
  if (!root.is_object())
    throw InputError(file.string(), 0, "", "not a JSON object", "the summary.json of simauv simulate");
  StoredSimulation s;
  if (!f.Find("kind"))
    throw InputError(file.string(), 0, "kind", "",
        "'simulation' (every summary.json of simauv simulate declares its kind; older ones: run again)");
  s.kind = f.String("kind");
  if (s.kind != kSimulationKind)
    throw InputError(
        file.string(), 0, "kind", s.kind, std::string("'") + kSimulationKind + "' (simauv simulate)");
  s.open_loop = f.Bool("open_loop");
  s.status = f.String("status");
  s.vehicle = f.String("vehicle");
  RunSummary& r = s.summary;
  r.message = f.StringOr("message", "");
  r.duration_s = f.Number("duration_s");
  r.has_samples = f.Find("distance_over_ground_m") != nullptr;
  if (r.has_samples) {
    r.distance_over_ground_m = f.Number("distance_over_ground_m");
    r.distance_through_water_m = f.Number("distance_through_water_m");
    r.final_state.energy_J = f.Number("energy_Wh") * kJPerWh;
    r.final_state.soc = f.Number("final_soc");
  }
  r.extremes = ReadExtremes(f, s.open_loop);
  r.integrator = ReadIntegrator(f);
  s.integrator_method = f.String("integrator.method");
  r.wall_time_s = f.Number("wall_time_s");
  if (s.open_loop) {
    s.name = "pilot";
    r.ok = s.status == "done";
    r.stop_reason = f.StringOr("stop_reason", r.ok ? "time" : s.status);
    s.initial_trim = StoredTrim{f.Number("initial_trim.stw_mps"), f.Number("initial_trim.rpm"),
        f.Number("initial_trim.pitch_deg") / kDegPerRad};
  } else {
    s.name = f.String("mission");
    s.navigation_mode = f.String("navigation_mode");
    r.ok = s.status == "done";
    r.stop_reason = f.String("stop_reason");
    if (r.has_samples) {
      r.final_state.north_m = f.Number("final_position.north_m");
      r.final_state.east_m = f.Number("final_position.east_m");
      r.final_state.depth_m = f.Number("final_position.depth_m");
      if (f.Find("final_position.latitude_deg"))
        s.final_position_geo =
            GeoPoint{f.Number("final_position.latitude_deg"), f.Number("final_position.longitude_deg")};
      r.waypoints_reached =
          f.Find("waypoints_reached") ? static_cast<int>(f.Integer("waypoints_reached")) : -1;
      r.final_state.payload_kg = f.Number("final_payload_kg");
      r.final_state.fore_kg = f.Number("final_tanks_kg.fore");
      r.final_state.aft_kg = f.Number("final_tanks_kg.aft");
    }
    if (f.Find("dive_climb")) r.dive_climb = ReadDiveClimb(f);
    if (f.Find("steady")) r.steady = ReadSteady(f);
    r.controller_ticks = f.Integer("controller_ticks");
    ReadFaultsAndLimits(f, &r);
    s.cpu_time_s = f.Number("cpu_time_s");
    s.total_wall_time_s = f.Number("total_wall_time_s");
  }
  const json& config = f.Require("config", "the run's configuration");
  if (!config.is_object()) throw InputError(file.string(), 0, "config", "", "an object");
  s.configuration_text = config.dump(2);
  if (const json* wps = f.Find("config.mission.waypoints")) {
    if (!wps->is_array())
      throw InputError(file.string(), 0, "config.mission.waypoints", "", "a list of waypoints");
    for (std::size_t k = 0; k < wps->size(); ++k) {
      const JsonFields w(file.string(), (*wps)[k]);
      const std::string at = fmt::format("config.mission.waypoints[{}]", k);
      auto number = [&](const char* name) {
        const json* v = w.Find(name);
        if (!v || !v->is_number())
          throw InputError(file.string(), 0, at + "." + name, v ? v->dump() : "", "a number");
        return v->get<double>();
      };
      s.waypoints_ne_m.emplace_back(number("north_m"), number("east_m"));
    }
  }
  return s;
}

std::optional<std::string> ReadSummaryKind(const fs::path& file) {
  const json root = ParseFile(file);
  if (!root.is_object() || !root.contains("kind") || !root["kind"].is_string()) return std::nullopt;
  return root["kind"].get<std::string>();
}

}  // namespace simauv
