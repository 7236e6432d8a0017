// simauv optimize: the speed schedule with the most range or the least energy for a battery.
#include <fmt/core.h>

#include <unistd.h>

#include <cstdio>
#include <memory>
#include <optional>

#include "cli/command.h"
#include "cli/flag_checks.h"
#include "cli/optimize_print.h"
#include "cli/simulate_print.h"
#include "missions/control_reader.h"
#include "missions/input_error.h"
#include "missions/problem_reader.h"
#include "missions/schedule_io.h"
#include "missions/study_risk_io.h"
#include "missions/vehicle_reader.h"
#include "endurance/chance_plan.h"
#include "cli/risk_print.h"
#include "optimize/nlopt_solver.h"
#include "optimize/plan.h"
#include "optimize/planning_problem.h"

namespace simauv::cli {

namespace {

namespace fs = std::filesystem;
using namespace simauv::optimize;

struct OptimizeArgs {
  std::string problem;
  std::string solver = "ipopt";
  int nodes = 200;
  std::string scheme = "hermite-simpson";
  std::string hessian = "exact";
  int pieces = 1;
  std::string out;  // default: out/<problem file stem>
  bool json = false;
  bool fly = false;            // with the vehicle's own controller (control.yaml)
  bool fly_open_loop = false;  // the open-loop pilot instead
  ResourceFlags limits;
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

int RunOptimize(const OptimizeArgs& a) {
  if (a.solver == "ipopt") CheckResourceLimits(EstimateCollocation(a.nodes), a.limits.Limits());
  const SpeedProblemFile file = ReadSpeedProblem(a.problem);
  const fs::path folder = VehicleFolder(file);
  const Vehicle vehicle = ReadVehicle(folder);
  PlanOptions p;
  OptimizeOptions& o = p.optimize;
  o.solver = a.solver == "nlopt" ? SolverKind::kNlopt : SolverKind::kIpopt;
  o.collocation.nodes = a.nodes;
  o.collocation.scheme = a.scheme == "trapezoidal" ? Scheme::kTrapezoidal : Scheme::kHermiteSimpson;
  o.ipopt.hessian = a.hessian == "limited-memory" ? HessianMode::kLimitedMemory : HessianMode::kExact;
  o.nlopt.pieces_per_segment = a.pieces;
  if (o.solver == SolverKind::kNlopt) {  // SLSQP's QP steps grow as the pieces cubed
    const NloptSize n = ReducedNloptSize(BuildPlanningProblem(vehicle, file.problem), o.nlopt);
    CheckResourceLimits(EstimateSlsqp(n.variables, n.constraints), a.limits.Limits());
  }
  p.fly = a.fly_open_loop ? FlightCheckChoice::kOpenLoop
          : a.fly         ? FlightCheckChoice::kController
                          : FlightCheckChoice::kNone;
  // Reads (and validates) control.yaml: a missing or bad one is an InputError, exit 2.
  if (a.fly) p.gains = ReadControllerGains(folder, vehicle);

  const fs::path out = a.out.empty() ? fs::path("out") / fs::path(a.problem).stem() : fs::path(a.out);
  RunFolder run_folder(out);
  // The flight check's progress on a terminal (it takes seconds to minutes).
  ProgressBar bar;
  const bool tty = p.fly != FlightCheckChoice::kNone && isatty(fileno(stderr)) != 0;
  if (tty) p.flight_progress = [&bar](double fraction) { bar.Draw(fraction); };
  // A chance constraint (issue 16): the backoff iteration, its answer the last schedule.
  std::optional<endurance::ChancePlanResult> chance;
  if (file.chance) chance = endurance::PlanWithChanceConstraint(vehicle, file.problem, p, *file.chance);
  const PlanResult r = chance ? chance->plan : PlanSchedule(vehicle, file.problem, p);
  if (tty) bar.Clear();
  const ScheduleRecord record = MakeScheduleRecord(file, folder, vehicle.name, p, r);
  WriteScheduleRun(run_folder.staging(), record);
  if (chance) WriteChanceRun(run_folder.staging(), *file.chance, *chance);
  run_folder.Commit();

  if (a.json) {
    fmt::print("{}\n", ScheduleSummaryJson(record));
  } else {
    PrintPlan(r, file.problem.name, vehicle.name, file.problem.objective, o.solver);
    fmt::print("wrote {} and {}\n", (out / "schedule.csv").string(), (out / "summary.json").string());
  }
  if (chance && !a.json) PrintChance(*file.chance, *chance);
  const Schedule& s = r.schedule;
  if (s.status == PlanStatus::kSolverFailure)
    throw NumericalFailure(fmt::format("{}: {} ({} iterations, status {})", SolverName(o.solver),
        s.message, s.solver.iterations, s.solver.status));
  return kDone;
}

}  // namespace

void RegisterOptimize(CLI::App& app, Action* action) {
  auto a = std::make_shared<OptimizeArgs>();
  CLI::App* sub = app.add_subcommand(
      "optimize", "Speed schedule with the most range or the least energy (optimize/README.md)");
  sub->add_option("problem", a->problem, "problem YAML file (optimize/README.md §8)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option(
         "--solver", a->solver, "ipopt (collocation) or nlopt (piecewise-constant speeds, SLSQP)")
      ->capture_default_str()
      ->check(CLI::IsMember({"ipopt", "nlopt"}));
  sub->add_option("--nodes", a->nodes, "collocation nodes (ipopt)")
      ->capture_default_str()
      ->check(InRange({3, 1000000, "a node count", "", false, true}));
  sub->add_option("--scheme", a->scheme, "trapezoidal or hermite-simpson (ipopt)")
      ->capture_default_str()
      ->check(CLI::IsMember({"trapezoidal", "hermite-simpson"}));
  sub->add_option("--hessian", a->hessian, "exact or limited-memory (ipopt)")
      ->capture_default_str()
      ->check(CLI::IsMember({"exact", "limited-memory"}));
  sub->add_option("--pieces", a->pieces, "constant-speed pieces per leg (nlopt)")
      ->capture_default_str()
      ->check(InRange({1, 1000, "a piece count", "", false, true}));
  sub->add_option("--out", a->out, "output folder (default: out/<problem file name>)");
  sub->add_flag("--json", a->json, "print the summary JSON instead of the readable summary");
  sub->add_flag("--fly", a->fly,
      "fly the schedule through the 6-DOF model with the vehicle's own controller (control.yaml) and "
      "compare");
  sub->add_flag("--fly-open-loop", a->fly_open_loop,
         "as --fly, by the open-loop pilot (trim rpm and planes) instead")
      ->excludes("--fly");
  AddResourceFlags(sub, &a->limits);
  AddStepLimitFlag(sub, &a->limits);
  sub->callback([a, action] { *action = [a] { return RunOptimize(*a); }; });
}

}  // namespace simauv::cli
