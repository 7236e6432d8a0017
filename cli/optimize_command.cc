// simauv optimize: the speed schedule with the most range or the least energy for a battery.
#include <fmt/core.h>

#include <cctype>
#include <cmath>
#include <memory>

#include "cli/command.h"
#include "missions/input_error.h"
#include "missions/control_reader.h"
#include "missions/problem_reader.h"
#include "missions/vehicle_reader.h"
#include "optimize/flight_check.h"
#include "optimize/speed_optimizer.h"

namespace simauv::cli {

namespace {

namespace fs = std::filesystem;
using namespace simauv::optimize;

constexpr double kWh = 3600.0;
constexpr double kDeg = 180.0 / M_PI;

struct OptimizeArgs {
  std::string problem;
  std::string solver = "ipopt";
  int nodes = 200;
  std::string scheme = "hermite-simpson";
  std::string hessian = "exact";
  int pieces = 1;
  std::string out;  // default: out/<problem file stem>
  bool json = false;
  bool fly = false;           // with the vehicle's own controller (control.yaml)
  bool fly_open_loop = false;  // the open-loop pilot instead
};

// The vehicle a problem names: a folder relative to the problem file, else ResolveVehicle.
fs::path VehicleFolder(const SpeedProblemFile& f) {
  const fs::path relative = f.file.parent_path() / f.vehicle;
  if (!f.vehicle.empty() && fs::is_directory(relative)) return relative;
  try {
    return ResolveVehicle(f.vehicle);
  } catch (const InputError& e) {
    throw InputError(f.file.string(), 0, "vehicle", f.vehicle,
                     "a folder relative to the problem file, " + e.expected());
  }
}

std::string ScheduleCsv(const Schedule& s) {
  std::string csv =
      "distance_m,time_s,leg,stw_mps,sog_mps,rpm,power_W,energy_Wh,soc,depth_m,heading_deg,outbound,midpoint\n";
  for (const ScheduleNode& n : s.nodes) {
    csv += fmt::format("{:.3f},{:.3f},{},{:.6f},{:.6f},{:.4f},{:.4f},{:.6f},{:.8f},{:.2f},{:.3f},{},{}\n", n.distance_m,
                       n.time_s, n.leg + 1, n.stw_mps, n.sog_mps, n.rpm, n.power_W, n.energy_J / kWh, n.soc, n.depth_m,
                       n.heading_rad * kDeg, n.outbound ? 1 : 0, n.midpoint ? 1 : 0);
  }
  return csv;
}

// Distance-weighted figures of one segment of the schedule.
struct SegmentSummary {
  int leg = 0, segment = 0;
  bool outbound = true;
  double from_m = 0, to_m = 0, time_s = 0, energy_J = 0, stw = 0, sog = 0, rpm = 0, power = 0;
  double stw_min = 1e9, stw_max = 0;
};

std::vector<SegmentSummary> Segments(const Schedule& s) {
  std::vector<SegmentSummary> out;
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    const ScheduleNode& n = s.nodes[i];
    if (out.empty() || out.back().segment != n.segment) {
      SegmentSummary g;
      g.leg = n.leg, g.segment = n.segment, g.outbound = n.outbound, g.from_m = n.distance_m;
      g.time_s = n.time_s, g.energy_J = n.energy_J;
      out.push_back(g);
    }
    SegmentSummary& g = out.back();
    g.stw_min = std::min(g.stw_min, n.stw_mps);
    g.stw_max = std::max(g.stw_max, n.stw_mps);
    if (i + 1 < s.nodes.size() && s.nodes[i + 1].segment == n.segment) {
      const ScheduleNode& m = s.nodes[i + 1];
      const double ds = m.distance_m - n.distance_m;
      g.stw += 0.5 * (n.stw_mps + m.stw_mps) * ds;
      g.sog += 0.5 * (n.sog_mps + m.sog_mps) * ds;
      g.rpm += 0.5 * (n.rpm + m.rpm) * ds;
      g.power += 0.5 * (n.power_W + m.power_W) * ds;
    } else {
      g.to_m = n.distance_m;
      g.time_s = n.time_s - g.time_s;
      g.energy_J = n.energy_J - g.energy_J;
      const double L = g.to_m - g.from_m;
      if (L > 0) g.stw /= L, g.sog /= L, g.rpm /= L, g.power /= L;
    }
  }
  return out;
}

nlohmann::json ProblemJson(const SpeedProblem& p, const PlanningProblem& plan) {
  nlohmann::json legs = nlohmann::json::array();
  for (const Leg& l : p.legs) {
    nlohmann::json j = {{"name", l.name},
                        {"length_m", l.open ? nlohmann::json(nullptr) : Num(l.length_m, 3)},
                        {"open", l.open},
                        {"heading_deg", Num(l.heading_rad * kDeg, 4)},
                        {"depth_m", l.depth_m},
                        {"current_along_mps", l.current_along_mps},
                        {"current_cross_mps", l.current_cross_mps},
                        {"hotel_W", l.hotel_W},
                        {"payload_kg", l.payload_kg},
                        {"speed_min_mps", l.speed_min_mps},
                        {"speed_max_mps", l.speed_max_mps},
                        {"arrive_after_s", Num(l.arrive_after_s)},
                        {"arrive_by_s", Num(l.arrive_by_s)}};
    if (!l.profile.empty())
      j["current_profile"] = {{"distance_m", l.profile.distance_m},
                              {"along_mps", l.profile.along_mps},
                              {"cross_mps", l.profile.cross_mps}};
    legs.push_back(j);
  }
  const BatterySpec& b = p.battery;
  const DischargeModel& d = plan.battery;
  nlohmann::json battery = {{"model", BatteryModelName(b.model)},
                            {"rated_capacity_Wh", Num(d.rated_capacity_J / kWh, 3)},
                            {"derating_factor", Num(d.derating_factor, 6)},
                            {"capacity_Wh", Num(d.capacity_J / kWh, 3)},
                            {"initial_soc", Num(d.initial_soc, 6)},
                            {"reserve_fraction", b.reserve_fraction},
                            {"budget_Wh", Num(d.budget_J / kWh, 3)},
                            {"power_ceiling_W", Num(d.power_ceiling_W)}};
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
                                       {"temperature_C", b.derating.temperature_C},
                                       {"capacity_factor", b.derating.capacity_factor}};
  return {{"name", p.name},
          {"objective", ObjectiveName(p.objective)},
          {"water_density_kgpm3", p.water_density_kgpm3},
          {"speed_min_mps", p.speed_min_mps},
          {"speed_max_mps", p.speed_max_mps},
          {"min_ground_speed_mps", p.min_ground_speed_mps},
          {"time_limit_s", Num(p.time_limit_s)},
          {"return_payload_kg", p.return_payload_kg},
          {"start", {{"distance_m", p.start.distance_m}, {"soc", p.start.soc}, {"time_s", p.start.time_s}}},
          {"battery", battery},
          {"legs", legs}};
}

nlohmann::json ConstantJson(const ConstantSpeedPlan& c) {
  return {{"feasible", c.feasible},        {"speed_mps", Num(c.speed_mps, 6)},   {"rpm", Num(c.rpm_first, 3)},
          {"range_m", Num(c.range_m, 3)},  {"energy_Wh", Num(c.energy_J / kWh, 4)},
          {"duration_s", Num(c.duration_s, 3)}, {"message", c.message}};
}

nlohmann::json FlightJson(const FlightCheck& f) {
  return {{"ok", f.ok},
          {"method", f.method},
          {"message", f.message},
          {"distance_m", Num(f.distance_m, 3)},
          {"predicted_energy_Wh", Num(f.predicted_energy_J / kWh, 4)},
          {"simulated_energy_Wh", Num(f.simulated_energy_J / kWh, 4)},
          {"predicted_electrical_Wh", Num(f.predicted_electrical_J / kWh, 4)},
          {"simulated_electrical_Wh", Num(f.simulated_electrical_J / kWh, 4)},
          {"predicted_duration_s", Num(f.predicted_duration_s, 3)},
          {"simulated_duration_s", Num(f.simulated_duration_s, 3)},
          {"energy_error", Num(f.energy_error, 6)},
          {"duration_error", Num(f.duration_error, 6)},
          {"max_pitch_deg", Num(f.max_pitch_deg, 3)},
          {"depth_error_m", Num(f.depth_error_m, 3)},
          {"integrator_steps", f.integrator_steps},
          {"wall_time_s", Num(f.wall_time_s, 3)}};
}

int RunOptimize(const OptimizeArgs& a) {
  const SpeedProblemFile file = ReadSpeedProblem(a.problem);
  const fs::path folder = VehicleFolder(file);
  const Vehicle vehicle = ReadVehicle(folder);
  OptimizeOptions o;
  o.solver = a.solver == "nlopt" ? SolverKind::kNlopt : SolverKind::kIpopt;
  o.collocation.nodes = a.nodes;
  o.collocation.scheme = a.scheme == "trapezoidal" ? Scheme::kTrapezoidal : Scheme::kHermiteSimpson;
  o.ipopt.hessian = a.hessian == "limited-memory" ? HessianMode::kLimitedMemory : HessianMode::kExact;
  o.nlopt.pieces_per_segment = a.pieces;
  const Schedule s = OptimizeSpeedSchedule(vehicle, file.problem, o);
  const PlanningProblem plan = BuildPlanningProblem(vehicle, file.problem);

  std::unique_ptr<FlightCheck> flight;
  if ((a.fly || a.fly_open_loop) && s.HasAnswer()) {
    if (a.fly_open_loop) {
      flight = std::make_unique<FlightCheck>(FlyScheduleOpenLoop(vehicle, plan.env, plan.battery, s));
    } else {
      // Reads (and validates) control.yaml: a missing or bad one is an InputError, exit 2.
      const ControllerGains gains = ReadControllerGains(folder, vehicle);
      flight = std::make_unique<FlightCheck>(FlyScheduleWithController(vehicle, gains, plan.env, plan.battery, s));
    }
  }

  nlohmann::json j;
  j["problem"] = file.file.string();
  j["name"] = file.problem.name;
  j["vehicle"] = vehicle.name;
  j["objective"] = ObjectiveName(file.problem.objective);
  j["solver"] = SolverName(o.solver);
  j["status"] = PlanStatusName(s.status);
  j["message"] = s.message;
  j["iterations"] = s.solver.iterations;
  j["solve_time_s"] = Num(s.solver.solve_time_s, 4);
  j["solver_status"] = s.solver.status;
  j["hessian"] = s.solver.hessian;
  j["scheme"] = s.solver.scheme;
  j["nodes"] = s.solver.nodes;
  j["variables"] = s.solver.variables;
  j["constraints"] = s.solver.constraints;
  j["max_constraint_violation"] = Num(s.solver.max_constraint_violation);
  const bool answer = s.HasAnswer();
  j["range_m"] = answer ? Num(s.range_m, 3) : nlohmann::json(nullptr);
  j["end_distance_m"] = answer ? Num(s.end_distance_m, 3) : nlohmann::json(nullptr);
  j["energy_Wh"] = answer ? Num(s.energy_J / kWh, 4) : nlohmann::json(nullptr);
  j["electrical_energy_Wh"] = answer ? Num(s.electrical_energy_J / kWh, 4) : nlohmann::json(nullptr);
  j["duration_s"] = answer ? Num(s.duration_s, 3) : nlohmann::json(nullptr);
  j["final_soc"] = answer ? Num(s.final_soc, 6) : nlohmann::json(nullptr);
  j["budget_Wh"] = Num(s.budget_J / kWh, 4);
  j["max_defect"] = s.defect.computed ? Num(s.defect.max_defect) : nlohmann::json(nullptr);
  j["defect"] = {{"max_energy_defect_Wh", Num(s.defect.max_energy_defect_J / kWh)},
                 {"max_time_defect_s", Num(s.defect.max_time_defect_s)},
                 {"end_energy_drift_Wh", Num(s.defect.end_energy_drift_J / kWh)},
                 {"end_time_drift_s", Num(s.defect.end_time_drift_s)},
                 {"max_torque_violation_Nm", Num(s.defect.max_torque_violation_Nm)},
                 {"max_power_violation_W", Num(s.defect.max_power_violation_W)},
                 {"substeps", s.defect.substeps}};
  j["constant_speed"] = ConstantJson(s.constant);
  if (answer && s.constant.feasible) {
    switch (file.problem.objective) {
      case Objective::kMaxRange:
        j["gain_over_constant"] = {{"range_fraction", Num(s.range_m / s.constant.range_m - 1, 6)}};
        break;
      case Objective::kMinTime:
        j["gain_over_constant"] = {{"time_fraction", Num(1 - s.duration_s / s.constant.duration_s, 6)}};
        break;
      default:
        j["gain_over_constant"] = {{"energy_fraction", Num(1 - s.energy_J / s.constant.energy_J, 6)}};
    }
  }
  if (s.status == PlanStatus::kInfeasible) {
    const Infeasibility& f = s.infeasibility;
    j["infeasibility"] = {{"reason", f.reason},
                          {"message", f.message},
                          {"needed_Wh", Num(f.needed_J / kWh, 3)},
                          {"available_Wh", Num(f.available_J / kWh, 3)},
                          {"farthest_m", Num(f.farthest_m, 3)},
                          {"farthest_speed_mps", Num(f.farthest_speed_mps, 4)},
                          {"farthest_duration_s", Num(f.farthest_duration_s, 3)}};
  }
  if (flight) j["flight_check"] = FlightJson(*flight);
  j["notes"] = s.notes;
  nlohmann::json legs = nlohmann::json::array();
  for (const SegmentSummary& g : Segments(s)) {
    legs.push_back({{"leg", g.leg + 1},
                    {"outbound", g.outbound},
                    {"from_m", Num(g.from_m, 3)},
                    {"to_m", Num(g.to_m, 3)},
                    {"stw_mps", Num(g.stw, 5)},
                    {"stw_min_mps", Num(g.stw_min, 5)},
                    {"stw_max_mps", Num(g.stw_max, 5)},
                    {"sog_mps", Num(g.sog, 5)},
                    {"rpm", Num(g.rpm, 3)},
                    {"power_W", Num(g.power, 3)},
                    {"duration_s", Num(g.time_s, 3)},
                    {"energy_Wh", Num(g.energy_J / kWh, 4)}});
  }
  j["segments"] = legs;
  j["configuration"] = {{"problem", ProblemJson(file.problem, plan)},
                        {"vehicle_folder", folder.string()},
                        {"options",
                         {{"solver", SolverName(o.solver)},
                          {"nodes", o.collocation.nodes},
                          {"scheme", SchemeName(o.collocation.scheme)},
                          {"hessian", a.hessian},
                          {"ipopt", {{"tol", o.ipopt.tol}, {"acceptable_tol", o.ipopt.acceptable_tol},
                                     {"constr_viol_tol", o.ipopt.constr_viol_tol}, {"max_iter", o.ipopt.max_iter},
                                     {"max_cpu_time_s", o.ipopt.max_cpu_time_s}}},
                          {"nlopt", {{"pieces_per_segment", o.nlopt.pieces_per_segment}, {"xtol_rel", o.nlopt.xtol_rel},
                                     {"ftol_rel", o.nlopt.ftol_rel}, {"maxeval", o.nlopt.maxeval}}},
                          {"fly", a.fly},
                          {"fly_open_loop", a.fly_open_loop}}}};

  const fs::path out = a.out.empty() ? fs::path("out") / fs::path(a.problem).stem() : fs::path(a.out);
  WriteFileAtomically(out / "schedule.csv", ScheduleCsv(s));
  WriteFileAtomically(out / "summary.json", j.dump(2) + "\n");

  if (a.json) {
    fmt::print("{}\n", j.dump(2));
  } else {
    const std::string how = s.solver.nodes == 0 ? ""
                            : fmt::format(" ({}, {} {}{})", s.solver.scheme, s.solver.nodes,
                                          o.solver == SolverKind::kIpopt ? "nodes" : "pieces",
                                          s.solver.hessian.empty() ? "" : ", " + s.solver.hessian + " Hessian");
    fmt::print("{}: {} on {}, {}{}\n", file.problem.name.empty() ? "speed schedule" : file.problem.name,
               ObjectiveName(file.problem.objective), vehicle.name, SolverName(o.solver), how);
    // The solver's own words only when they add to the status ("optimal: Ipopt: optimal" does not).
    const std::string status = PlanStatusName(s.status);
    auto lower = [](std::string t) {
      for (char& ch : t) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      return t;
    };
    const bool says_the_same = lower(s.message).rfind(lower(SolverName(o.solver)) + ": " + status, 0) == 0;
    fmt::print("status: {}{}\n", status, s.message.empty() ? "" : says_the_same ? s.message.substr(s.message.find(status) + status.size()) : ": " + s.message);
    if (answer) {
      fmt::print("{} iterations, {:.3f} s; {:.1f} km in {:.2f} h, {:.2f} kWh of the {:.2f} kWh budget, final SOC {:.1f} %\n",
                 s.solver.iterations, s.solver.solve_time_s, s.range_m / 1000, s.duration_s / 3600,
                 s.energy_J / 3.6e6, s.budget_J / 3.6e6, 100 * s.final_soc);
      fmt::print("{:>4} {:>5} {:>9} {:>9} {:>7} {:>7} {:>7} {:>7} {:>8} {:>8}\n", "leg", "way", "from km", "to km",
                 "stw m/s", "sog m/s", "rpm", "kW", "h", "kWh");
      for (const SegmentSummary& g : Segments(s))
        fmt::print("{:>4} {:>5} {:9.2f} {:9.2f} {:7.3f} {:7.3f} {:7.1f} {:7.3f} {:8.2f} {:8.3f}\n", g.leg + 1,
                   g.outbound ? "out" : "home", g.from_m / 1000, g.to_m / 1000, g.stw, g.sog, g.rpm, g.power / 1000,
                   g.time_s / 3600, g.energy_J / 3.6e6);
      const ConstantSpeedPlan& c = s.constant;
      if (c.feasible) {
        fmt::print("best constant speed {:.3f} m/s: {:.1f} km in {:.2f} h, {:.2f} kWh", c.speed_mps, c.range_m / 1000,
                   c.duration_s / 3600, c.energy_J / 3.6e6);
        // Below the solver's tolerance a difference is no gain (and no loss).
        auto pct = [](double f) { return std::abs(f) < 1e-6 ? 0.0 : 100 * f; };
        if (file.problem.objective == Objective::kMaxRange)
          fmt::print(" (the schedule goes {:.3f} % farther)\n", pct(s.range_m / c.range_m - 1));
        else if (file.problem.objective == Objective::kMinTime)
          fmt::print(" (the schedule is {:.3f} % quicker)\n", pct(1 - s.duration_s / c.duration_s));
        else
          fmt::print(" (the schedule uses {:.3f} % less energy)\n", pct(1 - s.energy_J / c.energy_J));
      } else {
        fmt::print("no single constant speed is feasible: {}\n", c.message);
      }
      if (s.defect.computed)
        fmt::print("re-integration between nodes: max defect {:.2e} (energy {:.3g} Wh, time {:.3g} s); motor torque limit "
                   "exceeded by {:.3g} N m, power ceiling by {:.3g} W\n",
                   s.defect.max_defect, s.defect.max_energy_defect_J / kWh, s.defect.max_time_defect_s,
                   s.defect.max_torque_violation_Nm, s.defect.max_power_violation_W);
      for (const std::string& n : s.notes) fmt::print("note: {}\n", n);
      if (flight && flight->ok) {
        fmt::print("6-DOF {}: energy {:.3f} kWh simulated vs {:.3f} predicted ({:+.2f} %), time {:.2f} h vs {:.2f} h "
                   "({:+.2f} %); max pitch {:.2f} deg, largest depth error {:.1f} m\n",
                   flight->method, flight->simulated_energy_J / 3.6e6, flight->predicted_energy_J / 3.6e6,
                   100 * flight->energy_error, flight->simulated_duration_s / 3600, flight->predicted_duration_s / 3600,
                   100 * flight->duration_error, flight->max_pitch_deg, flight->depth_error_m);
        if (flight->simulated_energy_J > s.budget_J && s.budget_J > 0)
          fmt::print("note: flown, the schedule needs {:.2f} kWh more than the {:.2f} kWh budget: it would eat into the "
                     "reserve; plan with a reserve of at least that much more, or a smaller budget\n",
                     (flight->simulated_energy_J - s.budget_J) / 3.6e6, s.budget_J / 3.6e6);
      } else if (flight) {
        fmt::print("6-DOF check failed: {}\n", flight->message);
      }
    }
    if (!answer) {
      if (!s.nodes.empty()) {
        fmt::print("the plan to the farthest point:\n{:>4} {:>5} {:>9} {:>9} {:>7} {:>7} {:>7} {:>7} {:>8} {:>8}\n", "leg",
                   "way", "from km", "to km", "stw m/s", "sog m/s", "rpm", "kW", "h", "kWh");
        for (const SegmentSummary& g : Segments(s))
          fmt::print("{:>4} {:>5} {:9.2f} {:9.2f} {:7.3f} {:7.3f} {:7.1f} {:7.3f} {:8.2f} {:8.3f}\n", g.leg + 1,
                     g.outbound ? "out" : "home", g.from_m / 1000, g.to_m / 1000, g.stw, g.sog, g.rpm, g.power / 1000,
                     g.time_s / 3600, g.energy_J / 3.6e6);
      }
      for (const std::string& n : s.notes) fmt::print("note: {}\n", n);
    }
    fmt::print("wrote {} and {}\n", (out / "schedule.csv").string(), (out / "summary.json").string());
  }
  if (s.status == PlanStatus::kSolverFailure)
    throw NumericalFailure(fmt::format("{}: {} ({} iterations, status {})", SolverName(o.solver), s.message,
                                       s.solver.iterations, s.solver.status));
  return kDone;
}

}  // namespace

void RegisterOptimize(CLI::App& app, Action* action) {
  auto a = std::make_shared<OptimizeArgs>();
  CLI::App* sub = app.add_subcommand("optimize", "Speed schedule with the most range or the least energy (optimize/README.md)");
  sub->add_option("problem", a->problem, "problem YAML file (optimize/README.md §8)")->required()->check(CLI::ExistingFile);
  sub->add_option("--solver", a->solver, "ipopt (collocation) or nlopt (piecewise-constant speeds, SLSQP)")
      ->capture_default_str()
      ->check(CLI::IsMember({"ipopt", "nlopt"}));
  sub->add_option("--nodes", a->nodes, "collocation nodes (ipopt)")->capture_default_str()->check(CLI::Range(3, 1000000));
  sub->add_option("--scheme", a->scheme, "trapezoidal or hermite-simpson (ipopt)")
      ->capture_default_str()
      ->check(CLI::IsMember({"trapezoidal", "hermite-simpson"}));
  sub->add_option("--hessian", a->hessian, "exact or limited-memory (ipopt)")
      ->capture_default_str()
      ->check(CLI::IsMember({"exact", "limited-memory"}));
  sub->add_option("--pieces", a->pieces, "constant-speed pieces per leg (nlopt)")->capture_default_str()->check(CLI::Range(1, 1000));
  sub->add_option("--out", a->out, "output folder (default: out/<problem file name>)");
  sub->add_flag("--json", a->json, "print the summary JSON instead of the readable summary");
  sub->add_flag("--fly", a->fly,
                "fly the schedule through the 6-DOF model with the vehicle's own controller (control.yaml) and compare");
  sub->add_flag("--fly-open-loop", a->fly_open_loop, "as --fly, by the open-loop pilot (trim rpm and planes) instead")
      ->excludes("--fly");
  sub->callback([a, action] { *action = [a] { return RunOptimize(*a); }; });
}

}  // namespace simauv::cli
