// A case confirmed by the full closed-loop mission simulation, shortened and scaled.
#include "endurance/confirmation.h"

#include <cmath>
#include <stdexcept>

#include "core/mission.h"
#include "core/state.h"
#include "core/units.h"

namespace simauv::endurance {

namespace {

// Extra mission time beyond settle + length / (V + c): the loop may hold a little less.
constexpr double kTimeAllowance = 1.25;
constexpr double kTimeMargin_s = 120.0;

}  // namespace

FullSimulationFigures ConfirmByMission(const Vehicle& vehicle, const ControllerGains& gains,
    const Environment& env, const CaseBallast& ballast, double speed_mps, double current_mps,
    double depth_m, double usable_J, const ConfirmOptions& options,
    const IntegratorOptions& integrator) {
  using I = StateIndex;
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("confirmation: " + why);
  FullSimulationFigures f;
  const double sog = speed_mps + current_mps;
  if (!(sog > 0)) {
    f.message = "the vehicle makes no way over ground";
    return f;
  }
  MissionSpec spec;
  spec.name = "endurance confirmation";
  spec.start_depth_m = depth_m;
  spec.start_heading_rad = 0.0;
  spec.start_speed_mps = speed_mps;
  spec.environment = env;
  spec.environment.current_N_mps = Vec3(current_mps, 0.0, 0.0);
  spec.mode = NavigationMode::kPilot;
  TimedSetPoints sp;
  sp.t_s = 0;
  sp.set_points.depth_m = depth_m;
  sp.set_points.heading_rad = 0.0;
  sp.set_points.speed_control = true;
  sp.set_points.speed_mps = sog;
  spec.schedule = {sp};
  BallastCommand b;
  b.t_s = 0;
  b.fore_kg = ballast.fore_fill_kg;
  b.aft_kg = ballast.aft_fill_kg;
  spec.ballast = {b};
  spec.payload.initial_kg = ballast.payload_kg;
  spec.payload.rate_kg_per_m = 0;
  spec.payload.compensate = false;
  spec.output_interval_s = options.output_interval_s;
  spec.stop.max_time_s = options.settle_s + kTimeAllowance * options.length_m / sog + kTimeMargin_s;
  spec.stop.at_last_waypoint = false;
  spec.stop.soc_reserve = 0.0;

  const MissionResult r = RunMission(vehicle, gains, spec, integrator);
  f.stop_reason = r.stop_reason;
  f.stats = r.stats;
  f.wall_time_s = r.wall_time_s;
  if (!r.samples.empty()) f.simulated_s = r.samples.back().t_s;
  if (!r.ok) {
    f.message =
        "the mission failed (" + r.stop_reason + ")" + (r.message.empty() ? "" : ": " + r.message);
    return f;
  }
  // The window: the first sample at or after settle_s, to the first that has covered length_m.
  std::size_t k0 = 0;
  while (k0 < r.samples.size() && r.samples[k0].t_s < options.settle_s - 1e-9) ++k0;
  if (k0 >= r.samples.size()) {
    f.message = "the mission ended (" + r.stop_reason + ") before the settling time";
    return f;
  }
  const MissionSample& s0 = r.samples[k0];
  std::size_t k1 = k0 + 1;
  while (
      k1 < r.samples.size() && r.samples[k1].distance_ground_m - s0.distance_ground_m < options.length_m)
    ++k1;
  if (k1 >= r.samples.size()) {
    f.message = "the mission ended (" + r.stop_reason + ") before the measured length was flown";
    return f;
  }
  const MissionSample& s1 = r.samples[k1];
  f.window_start_s = s0.t_s;
  f.window_end_s = s1.t_s;
  f.window_m = s1.distance_ground_m - s0.distance_ground_m;
  f.window_energy_J = s1.x(I::kEnergy) - s0.x(I::kEnergy);
  const double dt = s1.t_s - s0.t_s;
  if (!(f.window_m > 0) || !(dt > 0) || !(f.window_energy_J > 0)) {
    f.message = "no distance, time or energy in the measurement window";
    return f;
  }
  double rpm = 0, pitch = 0;
  for (std::size_t k = k0; k <= k1; ++k) {
    const auto& x = r.samples[k].x;
    rpm += RpmFromRps(x(I::kPropN));
    pitch += EulerFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz))(1);
  }
  const double count = static_cast<double>(k1 - k0 + 1);
  f.mean_rpm = rpm / count;
  f.mean_pitch_rad = pitch / count;
  f.energy_per_m_J = f.window_energy_J / f.window_m;
  f.power_W = f.window_energy_J / dt;
  f.ground_speed_mps = f.window_m / dt;
  f.range_m = usable_J / f.energy_per_m_J;
  f.endurance_s = usable_J / f.power_W;
  f.ok = true;
  return f;
}

}  // namespace simauv::endurance
