// Reading the inputs of a simulate run, flying it and summarising it.
#include "missions/simulation_run.h"

#include <chrono>
#include <ctime>
#include <numbers>

#include "core/units.h"
#include "design/closed_loop.h"
#include "missions/control_reader.h"
#include "missions/pilot_reader.h"
#include "missions/vehicle_reader.h"

namespace simauv {

MissionRun FlyMissionFile(
    const std::filesystem::path& mission_file, const std::function<void(double)>& progress) {
  return FlyMissionFile(mission_file, nullptr, nullptr, progress);
}

MissionRun FlyMissionFile(const std::filesystem::path& mission_file, const Vehicle* vehicle,
    const ControllerGains* vehicle_gains, const std::function<void(double)>& progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  MissionFile mf = ReadMission(mission_file);
  Vehicle v = vehicle ? *vehicle : ReadVehicle(mf.vehicle_folder);
  ControllerGains gains = vehicle_gains ? *vehicle_gains : ReadControllerGains(mf.vehicle_folder, v);
  mf.controller.ApplyTo(&gains);
  const IntegratorOptions options = mf.integrator;
  MissionRun run{std::move(mf), std::move(v), gains, options, std::nullopt, {}, {}, 0, 0, {}};
  if (run.mission.origin) run.frame.emplace(*run.mission.origin);
  const std::clock_t cpu0 = std::clock();
  run.result = RunMission(run.vehicle, run.gains, run.mission.spec, run.options, progress);
  run.cpu_time_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  run.summary = SummarizeMission(run.vehicle, run.mission.spec, run.result,
      ManoeuvreRequests{run.mission.dive_climb, run.mission.steady});
  run.total_wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return run;
}

LoopCheck CheckMissionLoops(const std::filesystem::path& mission_file, double min_damping) {
  const auto wall0 = std::chrono::steady_clock::now();
  const MissionFile mf = ReadMission(mission_file);
  const Vehicle v = ReadVehicle(mf.vehicle_folder);
  ControllerGains gains = ReadControllerGains(mf.vehicle_folder, v);
  mf.controller.ApplyTo(&gains);
  LoopCheck c;
  c.run = true;
  c.stw_mps = mf.spec.start_stw_mps;
  c.depth_m = mf.spec.start_depth_m;
  design::OperatingPoint p;
  p.stw_mps = c.stw_mps;
  p.depth_m = c.depth_m;
  p.min_damping = min_damping;
  p.settle_s = 300;       // Newton finds the fixed point from there (the figures agree with 900 s)
  p.margin_points = 400;  // a warning's precision: crossings interpolated between 400 frequencies
  std::string why;
  if (!p.IsValid(&why)) {
    c.failure = "not linearised: " + why;
  } else {
    try {
      const design::Linearisation lin = design::Linearise(v, gains, p);
      c.warnings = lin.warnings;
      c.notes = lin.notes;
    } catch (const std::exception& e) {
      c.failure = e.what();
    }
  }
  c.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return c;
}

PilotFlight FlyPilotInputs(const PilotInputs& in) {
  PilotFlight f{in, ReadVehicle(in.vehicle_folder), {}};
  PilotRun run;
  run.start_stw_mps = in.start_stw_mps;
  run.depth_m = in.depth_m;
  run.heading_rad = in.heading_deg / kDegPerRad;
  run.control_mode = in.mode - 1;
  run.environment.current_N_mps = Vec3(in.current_north_mps, in.current_east_mps, 0);
  run.duration_s = in.duration_s;
  run.output_interval_s = in.interval_s;
  if (!in.pilot_file.empty())
    run.schedule = ReadPilotSchedule(in.pilot_file, f.vehicle, run.control_mode);
  f.result = FlyPilot(f.vehicle, run);
  return f;
}

}  // namespace simauv
