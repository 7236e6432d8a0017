// A case confirmed by the full closed-loop mission simulation, shortened and scaled.
#include "endurance/confirmation.h"

#include <cmath>
#include <stdexcept>

#include "core/flight_check.h"

namespace simauv::endurance {

namespace {

// Extra mission time beyond settle + length / (V + c): the loop may hold a little less.
constexpr double kTimeAllowance = 1.25;
constexpr double kTimeMargin_s = 120.0;

}  // namespace

FullSimulationFigures ConfirmByMission(const Vehicle& vehicle, const ControllerGains& gains,
    const Environment& env, const CaseBallast& ballast, double stw_mps, double current_mps,
    double depth_m, double usable_J, const ConfirmOptions& options,
    const IntegratorOptions& integrator) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("confirmation: " + why);
  FullSimulationFigures f;
  const double sog = stw_mps + current_mps;
  if (!(sog > 0)) {
    f.message = "the vehicle makes no way over ground";
    return f;
  }
  // One leg of core/flight_check.h's plan: flown in still water at the through-water speed
  // that makes V + c over ground, the current added to the ground distance.
  FlightLeg leg;
  leg.start_stw_mps = stw_mps;
  FlightStep step;
  step.depth_m = depth_m;
  step.sog_mps = sog;
  leg.steps = {step};
  leg.current_along_mps = current_mps;
  leg.heading_rad = 0.0;
  leg.payload_kg = ballast.payload_kg;
  leg.fore_fill_kg = ballast.fore_fill_kg;
  leg.aft_fill_kg = ballast.aft_fill_kg;
  leg.planned_depth_m = depth_m;
  leg.duration_s = options.settle_s + kTimeAllowance * options.length_m / sog + kTimeMargin_s;
  FlightPlan plan;
  plan.name = "endurance confirmation";
  plan.legs = {leg};
  plan.output_interval_s = options.output_interval_s;
  plan.settle_s = options.settle_s;
  plan.window_m = options.length_m;

  const Flight flight = FlyPlan(vehicle, gains, env, plan, integrator);
  f.stop_reason = flight.stop_reason;
  f.stats = flight.stats;
  f.wall_time_s = flight.wall_time_s;
  if (!flight.samples.empty()) f.simulated_s = flight.samples.back().t_s;
  if (!flight.ok) {
    f.message = "the mission failed (" + flight.stop_reason + ")" +
                (flight.message.empty() ? "" : ": " + flight.message);
    return f;
  }
  const FlightWindow& w = flight.window;
  if (!w.ok) {
    f.message = "the mission ended (" + flight.stop_reason + ") " + w.message;
    return f;
  }
  f.window_start_s = w.start_s;
  f.window_end_s = w.end_s;
  f.window_m = w.distance_m;
  f.window_energy_J = w.energy_J;
  const double dt = w.end_s - w.start_s;
  if (!(f.window_m > 0) || !(dt > 0) || !(f.window_energy_J > 0)) {
    f.message = "no distance, time or energy in the measurement window";
    return f;
  }
  f.mean_rpm = w.mean_rpm;
  f.mean_pitch_rad = w.mean_pitch_rad;
  f.energy_per_m_J = f.window_energy_J / f.window_m;
  f.power_W = f.window_energy_J / dt;
  f.sog_mps = f.window_m / dt;
  f.range_m = usable_J / f.energy_per_m_J;
  f.endurance_s = usable_J / f.power_W;
  f.ok = true;
  return f;
}

}  // namespace simauv::endurance
