// simauv identify: refit a vehicle from trials logs and steady-run tables, search for the
// effects the model lacks, write the report and the corrected vehicle folder.
#include <fmt/core.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "cli/command.h"
#include "cli/flag_checks.h"
#include "cli/identify_inputs.h"
#include "identify/identification.h"
#include "missions/control_reader.h"
#include "missions/identification_io.h"
#include "missions/input_error.h"
#include "missions/vehicle_reader.h"

namespace simauv::cli {

namespace {

namespace fs = std::filesystem;
using namespace simauv::identify;

struct IdentifyArgs {
  std::string vehicle = "theseus";
  std::vector<std::string> logs;
  std::string log_map;
  std::string steady;
  std::string fit;
  std::vector<std::string> priors;
  std::string out = "out/identify";
  bool json = false;
  bool robust = false;
  bool no_effects = false;
  double segment_s = 30;
  double rk4_step_s = 0.5;
  int mode = 1;
  // --make-synthetic
  std::string make_synthetic;
  std::string truth;
  unsigned long seed = 1;
  double duration_s = 300;
  double interval_s = 0.5;
  ResourceFlags limits;
};

int RunIdentify(const IdentifyArgs& a) {
  if (!a.make_synthetic.empty()) {
    fmt::print("{}",
        WriteSyntheticLog({a.vehicle, a.make_synthetic, a.truth, a.seed, a.duration_s, a.interval_s}));
    return kDone;
  }
  if (a.logs.empty() && a.steady.empty())
    throw InputError("simauv identify", 0, "", "no data", "--log FILE and/or --steady FILE");
  std::uintmax_t log_bytes = 0;
  for (const std::string& log : a.logs) {
    std::error_code ec;
    const std::uintmax_t n = fs::file_size(log, ec);
    if (!ec) log_bytes += n;  // a missing log is the reader's error
  }
  const fs::path folder = ResolveVehicle(a.vehicle);
  const Vehicle v = ReadVehicle(folder);
  const ControllerGains gains = ReadControllerGains(folder, v);
  IdentifyOptions o;
  o.vehicle = a.vehicle;
  o.vehicle_folder = folder.string();
  o.logs = a.logs;
  o.steady = a.steady;
  o.fit = a.fit;
  o.priors = a.priors;
  o.defs = FitDefs(a.fit, a.priors, v, gains);
  o.log.segment_s = a.segment_s;
  o.log.rk4_step_s = a.rk4_step_s;
  o.log.robust = a.robust;
  if (a.no_effects) o.effects.max_effects = 0;
  const bool terminal = isatty(fileno(stderr)) != 0;
  if (terminal)  // one progress line, redrawn in place
    o.effects.progress = [](const std::string& line) {
      fmt::print(stderr, "\r{:<96.96}", line);
      std::fflush(stderr);
    };
  o.mode = a.mode;
  // The fit's Jacobian grows with the parameters: --fit's and one an effect the search may add.
  const int parameters = static_cast<int>(o.defs.size()) + o.effects.max_effects;
  CheckResourceLimits(EstimateLogs(log_bytes, parameters, !a.log_map.empty(),
                          fmt::format("identify: {:.3g} MB of --log files", log_bytes / 1e6)),
      a.limits.Limits());
  const fs::path out(a.out);
  RunFolder run_folder(out);
  std::string found;
  const std::vector<LoggedRun> runs = ReadLoggedRuns(a.logs, a.log_map, v, a.mode, &found);
  if (!a.json) fmt::print("{}", found);
  const std::vector<SteadyRun> rows = ReadSteadyRows(a.steady);
  const Identification id = Identify(v, gains, runs, rows, o);
  if (terminal) fmt::print(stderr, "\r{:96}\r", "");
  WriteIdentification(run_folder.staging(), id, runs, out);
  run_folder.Commit();
  if (a.json) {
    fmt::print("{}", IdentificationJson(id, out));
  } else {
    fmt::print("{}", IdentificationMarkdown(id));
    fmt::print("wrote {}, {}, {}, {}/\n", (out / "report.md").string(), (out / "report.json").string(),
        (out / "predictions.csv").string(), (out / "vehicle").string());
  }
  if (!id.ok) throw NumericalFailure(id.failure);
  if (!id.converged) {
    fmt::print(stderr, "simauv identify: done, but a fit did not converge (see report.md, Warnings)\n");
    return kDoneNotConverged;
  }
  return kDone;
}

}  // namespace

void RegisterIdentify(CLI::App& app, Action* action) {
  auto a = std::make_shared<IdentifyArgs>();
  CLI::App* sub = app.add_subcommand(
      "identify", "Refit a vehicle from trials logs and steady runs; find the effects it lacks");
  sub->add_option("--vehicle", a->vehicle, "vehicle folder or built-in name")->capture_default_str();
  sub->add_option(
      "--log", a->logs, "time-series log: simauv CSV, or any CSV/alog with --log-map (repeatable)");
  sub->add_option("--log-map", a->log_map, "mapping file for every --log (missions/mapped_log.h)");
  sub->add_option("--steady", a->steady, "steady-run table CSV");
  sub->add_option(
      "--fit", a->fit, "comma-separated parameter names to refit (Xuu,pitch_ratio,cg_x,...)");
  sub->add_option("--prior", a->priors, "Gaussian prior NAME=MEAN:SIGMA in file units (repeatable)");
  sub->add_option("--out", a->out, "output folder")->capture_default_str();
  sub->add_flag("--json", a->json, "print the JSON report");
  AddResourceFlags(sub, &a->limits);
  sub->add_flag("--robust", a->robust, "Huber loss on the log residuals (IRLS)");
  sub->add_flag("--no-effects", a->no_effects, "refit only; no effect search");
  sub->add_option("--segment-s", a->segment_s, "log segment length, s")
      ->capture_default_str()
      ->check(InRange({1.0, 3600.0, "a segment length", "s"}));
  sub->add_option("--rk4-step-s", a->rk4_step_s, "RK4 step, s")
      ->capture_default_str()
      ->check(InRange({0.01, 10.0, "an RK4 step", "s"}));
  sub->add_option("--mode", a->mode, "control mode 1-3 for virtual plane commands in logs")
      ->capture_default_str()
      ->check(InRange(ModeRange()));
  sub->add_option("--make-synthetic", a->make_synthetic, "write a synthetic log to this CSV and stop");
  sub->add_option(
      "--truth", a->truth, "with --make-synthetic: NAME=VALUE,... effects of the truth vehicle");
  sub->add_option("--seed", a->seed, "with --make-synthetic: noise seed")
      ->capture_default_str()
      ->check(InRange({0, 4294967295.0, "a seed", "", false, true}));
  sub->add_option("--duration", a->duration_s, "with --make-synthetic: seconds per run")
      ->capture_default_str()
      ->check(InRange({20.0, 20000.0, "a run length", "s"}));
  sub->add_option("--interval", a->interval_s, "with --make-synthetic: sample interval, s")
      ->capture_default_str()
      ->check(InRange({0.05, 10.0, "a sample interval", "s"}));
  sub->callback([a, action] { *action = [a] { return RunIdentify(*a); }; });
}

}  // namespace simauv::cli
