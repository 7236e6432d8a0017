// The schedule record of a solved problem: the plan's result with its names and the
// configuration as run (kept apart from schedule_io.cc, which needs no optimize code).
#include <cmath>

#include "core/units.h"
#include "missions/output_files.h"
#include "missions/schedule_io.h"

namespace simauv {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace simauv::optimize;

json ProblemJson(const SpeedProblem& p, const DischargeModel& d) {
  json legs = json::array();
  for (const Leg& l : p.legs) {
    json j = {{"name", l.name}, {"length_m", l.open ? json(nullptr) : JsonNumber(l.length_m, 3)},
        {"open", l.open}, {"heading_deg", JsonNumber(l.heading_rad * kDegPerRad, 4)},
        {"depth_m", l.depth_m}, {"current_along_mps", l.current_along_mps},
        {"current_cross_mps", l.current_cross_mps}, {"hotel_W", l.hotel_W}, {"payload_kg", l.payload_kg},
        {"stw_min_mps", l.stw_min_mps}, {"stw_max_mps", l.stw_max_mps},
        {"arrive_after_s", JsonNumber(l.arrive_after_s)}, {"arrive_by_s", JsonNumber(l.arrive_by_s)}};
    if (!l.profile.empty())
      j["current_profile"] = {{"distance_m", l.profile.distance_m}, {"along_mps", l.profile.along_mps},
          {"cross_mps", l.profile.cross_mps}};
    legs.push_back(j);
  }
  const BatterySpec& b = p.battery;
  json battery = {{"model", BatteryModelName(b.model)},
      {"rated_capacity_Wh", JsonNumber(d.rated_capacity_J / kJPerWh, 3)},
      {"derating_factor", JsonNumber(d.derating_factor, 6)},
      {"capacity_Wh", JsonNumber(d.capacity_J / kJPerWh, 3)},
      {"initial_soc", JsonNumber(d.initial_soc, 6)}, {"reserve_fraction", b.reserve_fraction},
      {"budget_Wh", JsonNumber(d.budget_J / kJPerWh, 3)},
      {"power_ceiling_W", JsonNumber(d.power_ceiling_W)}};
  if (b.model == BatteryModel::kPeukert) {
    battery["peukert_exponent"] = b.peukert_exponent;
    battery["reference_power_W"] = b.reference_power_W;
  }
  if (b.model == BatteryModel::kOcvResistance) {
    battery["open_circuit_V"] = b.open_circuit_V;
    battery["resistance_ohm"] = b.resistance_ohm;
    battery["power_ceiling_fraction"] = b.power_ceiling_fraction;
  }
  if (b.derating.enabled)
    battery["temperature_derating"] = {{"water_temperature_C", b.derating.water_temperature_C},
        {"temperature_C", b.derating.temperature_C}, {"capacity_factor", b.derating.capacity_factor}};
  return {{"name", p.name}, {"objective", ObjectiveName(p.objective)},
      {"water_density_kgpm3", p.water_density_kgpm3}, {"stw_min_mps", p.stw_min_mps},
      {"stw_max_mps", p.stw_max_mps}, {"min_sog_mps", p.min_sog_mps},
      {"time_limit_s", JsonNumber(p.time_limit_s)}, {"return_payload_kg", p.return_payload_kg},
      {"start", {{"distance_m", p.start.distance_m}, {"soc", p.start.soc}, {"time_s", p.start.time_s}}},
      {"battery", battery}, {"legs", legs}};
}

const char* GainMeasure(Objective objective) {
  switch (objective) {
    case Objective::kMaxRange:
      return "range_fraction";
    case Objective::kMinTime:
      return "time_fraction";
    default:
      return "energy_fraction";
  }
}

}  // namespace

ScheduleRecord MakeScheduleRecord(const SpeedProblemFile& file, const fs::path& vehicle_folder,
    const std::string& vehicle_name, const PlanOptions& options, const PlanResult& result) {
  const Schedule& s = result.schedule;
  const OptimizeOptions& o = options.optimize;
  ScheduleRecord r;
  r.problem_file = file.file.string();
  r.name = file.problem.name;
  r.vehicle = vehicle_name;
  r.objective = ObjectiveName(file.problem.objective);
  r.solver = SolverName(o.solver);
  r.status = PlanStatusName(s.status);
  r.message = s.message;
  r.has_answer = s.HasAnswer();
  r.solver_report = s.solver;
  r.range_m = s.range_m;
  r.end_distance_m = s.end_distance_m;
  r.energy_J = s.energy_J;
  r.electrical_energy_J = s.electrical_energy_J;
  r.duration_s = s.duration_s;
  r.final_soc = s.final_soc;
  r.budget_J = s.budget_J;
  r.defect = s.defect;
  r.constant = s.constant;
  if (result.gain.computed) {
    r.gain_measure = GainMeasure(result.gain.objective);
    r.gain_fraction = result.gain.fraction;
  }
  if (s.status == PlanStatus::kInfeasible) r.infeasibility = s.infeasibility;
  r.flight = result.flight;
  r.notes = s.notes;
  r.segments = result.segments;
  r.nodes = s.nodes;
  const bool exact = o.ipopt.hessian == HessianMode::kExact;
  r.configuration = {{"problem", ProblemJson(file.problem, result.battery)},
      {"vehicle_folder", vehicle_folder.string()},
      {"options",
          {{"solver", SolverName(o.solver)}, {"nodes", o.collocation.nodes},
              {"scheme", SchemeName(o.collocation.scheme)},
              {"hessian", exact ? "exact" : "limited-memory"},
              {"ipopt", {{"tol", o.ipopt.tol}, {"acceptable_tol", o.ipopt.acceptable_tol},
                            {"constr_viol_tol", o.ipopt.constr_viol_tol}, {"max_iter", o.ipopt.max_iter},
                            {"max_cpu_time_s", o.ipopt.max_cpu_time_s}}},
              {"nlopt",
                  {{"pieces_per_segment", o.nlopt.pieces_per_segment}, {"xtol_rel", o.nlopt.xtol_rel},
                      {"ftol_rel", o.nlopt.ftol_rel}, {"maxeval", o.nlopt.maxeval}}},
              {"fly", options.fly == FlightCheckChoice::kController},
              {"fly_open_loop", options.fly == FlightCheckChoice::kOpenLoop}}}};
  return r;
}

}  // namespace simauv
