// simauv simulate: a mission file flown closed loop, or an open-loop (pilot) time history
// from commanded rpm and planes.
#include <fmt/core.h>
#include <unistd.h>

#include <cstdio>
#include <functional>

#include "cli/command.h"
#include "cli/flag_checks.h"
#include "cli/simulate_print.h"
#include "missions/mission_result_io.h"
#include "missions/simulation_run.h"
#include "missions/stop_request.h"

namespace simauv::cli {

namespace {

namespace fs = std::filesystem;

struct SimulateArgs {
  std::string mission;
  PilotInputs pilot;
  bool hold_trim = false;
  std::string out;  // default: out/<mission file stem>, or out/simulate in open loop
  bool json = false;
  bool no_loop_check = false;
  ResourceFlags limits;
};

// Exit code of a finished run: 0 done, 3 numerical failure (said on stderr).
int FinishedCode(bool ok, const std::string& why) {
  if (ok) return kDone;
  fmt::print(stderr, "simauv: numerical failure: {}\n", why);
  return kNumericalFailure;
}

int RunOpenLoop(SimulateArgs a) {
  a.pilot.vehicle_folder = ResolveVehicle(a.pilot.vehicle);
  CheckResourceLimits(EstimateTimeSeries(a.pilot.duration_s, a.pilot.interval_s,
                          fmt::format("simulate: {:g} s sampled every {:g} s (--duration, --interval)",
                              a.pilot.duration_s, a.pilot.interval_s)),
      a.limits.Limits());
  const fs::path out(a.out.empty() ? "out/simulate" : a.out);
  RunFolder folder(out);
  const PilotFlight flight = FlyPilotInputs(a.pilot);
  const PilotResult& r = flight.result;
  if (r.status == PilotStatus::kTrimFailure) return FinishedCode(false, r.message);
  WriteRunFolder(folder.staging(), flight);
  folder.Commit();
  if (a.json) fmt::print("{}", SummaryJsonText(flight));
  else PrintPilotFlight(flight, out);
  return FinishedCode(r.status == PilotStatus::kDone, r.message);
}

int RunMissionFile(const SimulateArgs& a) {
  const bool tty = isatty(fileno(stderr)) != 0;
  ProgressBar bar;
  // Called every few thousand controller ticks: where a SIGINT or SIGTERM stops the run.
  const std::function<void(double)> progress = [&bar, tty](double f) {
    ThrowIfStopRequested();
    if (tty) bar.Draw(f);
  };
  const fs::path out(a.out.empty() ? fs::path("out") / fs::path(a.mission).stem() : fs::path(a.out));
  {
    const MissionFile mf = ReadMission(a.mission);  // read again by FlyMissionFile: small
    const MissionSpec& spec = mf.spec;
    CheckResourceLimits(EstimateTimeSeries(spec.stop.max_time_s, spec.output_interval_s,
                            fmt::format("{}: {:g} s sampled every {:g} s (stop, output.interval_s)",
                                a.mission, spec.stop.max_time_s, spec.output_interval_s)),
        a.limits.Limits());
  }
  RunFolder folder(out);
  // The loops linearised at the start (about a second): a warning before the flight, not a refusal.
  LoopCheck check;
  if (!a.no_loop_check) check = CheckMissionLoops(a.mission);
  PrintLoopCheck(check);
  MissionRun run = FlyMissionFile(a.mission, progress);
  run.loop_check = check;
  if (tty) bar.Clear();
  WriteRunFolder(folder.staging(), run);
  folder.Commit();
  if (a.json) fmt::print("{}", SummaryJsonText(run));
  else PrintMissionRun(run, out);
  const RunSummary& s = run.summary;
  return FinishedCode(s.ok, s.stop_reason + (s.message.empty() ? "" : ": " + s.message));
}

int Run(const SimulateArgs& a) {
  if (!a.mission.empty()) return RunMissionFile(a);
  if (a.pilot.pilot_file.empty() && !a.hold_trim)
    throw std::invalid_argument(
        "simulate needs a mission file (simauv simulate MISSION.yaml) or an open-loop run: --pilot "
        "FILE.csv, "
        "or --hold-trim to hold the initial trim");
  return RunOpenLoop(a);
}

}  // namespace

void RegisterSimulate(CLI::App& app, Action* action) {
  auto a = std::make_shared<SimulateArgs>();
  PilotInputs& p = a->pilot;
  CLI::App* sub = app.add_subcommand("simulate",
      "Fly a mission file closed loop (simauv simulate MISSION.yaml), or a time history of the vehicle "
      "under "
      "commanded rpm and planes (open-loop pilot mode: --pilot FILE.csv or --hold-trim)");
  CLI::Option* mission = sub->add_option("mission", a->mission, "mission YAML file (missions/README.md)")
                             ->check(CLI::ExistingFile);
  std::vector<CLI::Option*> open_loop = {
      sub->add_option("--vehicle", p.vehicle, "open loop: vehicle folder or built-in name")
          ->capture_default_str(),
      sub->add_option("--pilot", p.pilot_file,
          "open loop: pilot CSV: t_s, rpm, [rudder_deg, sternplane_deg, bowplane_deg, roll_deg], "
          "[<plane>_deg]"),
      sub->add_flag("--hold-trim", a->hold_trim,
          "open loop without a pilot file: hold the initial trim's command"),
      sub->add_option("--duration", p.duration_s, "open loop: simulated time, s")
          ->capture_default_str()
          ->check(InRange({1e-3, 1e7, "a simulated time", "s"})),
      sub->add_option("--interval", p.interval_s, "open loop: output interval, s")
          ->capture_default_str()
          ->check(InRange({1e-3, 3600.0, "an output interval", "s"})),
      sub->add_option(
             "--start-speed", p.start_stw_mps, "open loop: initial trimmed speed through the water, m/s")
          ->capture_default_str()
          ->check(InRange(StwRange())),
      sub->add_option("--depth", p.depth_m, "open loop: initial depth, m")
          ->capture_default_str()
          ->check(InRange(DepthRange())),
      sub->add_option("--heading", p.heading_deg, "open loop: initial heading, deg")
          ->capture_default_str()
          ->check(InRange({-360.0, 360.0, "a heading", "deg"})),
      sub->add_option("--mode", p.mode, "open loop: control mode 1, 2 or 3 (mixing of virtual commands)")
          ->capture_default_str()
          ->check(InRange(ModeRange())),
      sub->add_option("--current-north", p.current_north_mps, "open loop: current towards north, m/s")
          ->capture_default_str()
          ->check(InRange(CurrentRange())),
      sub->add_option("--current-east", p.current_east_mps, "open loop: current towards east, m/s")
          ->capture_default_str()
          ->check(InRange(CurrentRange()))};
  for (CLI::Option* o : open_loop) mission->excludes(o);
  sub->get_option("--pilot")->excludes("--hold-trim");
  sub->add_flag("--no-loop-check", a->no_loop_check,
      "do not linearise the control loops at the mission's start before flying (design/README.md §4)");
  sub->add_option(
      "--out", a->out, "output folder (default: out/<mission file name>, or out/simulate in open loop)");
  sub->add_flag("--json", a->json, "print the summary JSON");
  AddResourceFlags(sub, &a->limits);
  sub->callback([a, action] { *action = [a] { return Run(*a); }; });
}

}  // namespace simauv::cli
