// The navigation solution: the instruments read on the true state, the filter on the readings.
#include "core/navigation.h"

#include <cmath>
#include <stdexcept>

namespace simauv {

const char* NavigationSourceName(NavigationSource s) {
  return s == NavigationSource::kTruth ? "truth" : "estimated";
}

bool NavigationSolutionSpec::IsValid(std::string* why) const {
  auto fail = [&](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  if (!sensors.IsValid(why)) return false;
  if (!(bottom_depth_m > 0)) return fail("the sea floor's depth must be positive (or infinite)");
  if (!(start_position_sigma_m > 0 && std::isfinite(start_position_sigma_m)))
    return fail("the start position's sigma must be positive");
  if (fixes.beacon && !(fixes.beacon_range_m > 0)) return fail("a beacon needs a positive range");
  if (source == NavigationSource::kEstimated) {
    if (fixes.beacon && !(sensors.beacon_fix_noise_m > 0))
      return fail("a beacon fix needs a positive noise figure (sensors.yaml beacon fix_noise_m)");
    if (fixes.gps && !(sensors.gps_noise_m > 0))
      return fail("a GPS fix needs a positive noise figure (sensors.yaml gps noise_m)");
  }
  if (recovery && !(recovery->capture_radius_m > 0)) return fail("the capture radius must be positive");
  return true;
}

NavigationFilterOptions FilterOptionsFor(const SensorSpec& s, double start_position_sigma_m) {
  NavigationFilterOptions o;
  o.initial_position_m = start_position_sigma_m;
  o.initial_heading_bias_rad = s.heading_bias_rad;
  o.initial_scale_error = s.dvl_scale_error;
  // The larger of the two tracks' noise: the filter does not switch its tuning.
  o.velocity_noise_mps = std::max({s.dvl_noise_mps, s.dvl_water_track_noise_mps, 1e-4});
  o.heading_walk_rad_per_sqrt_s = s.heading_random_walk_rad_per_sqrt_s;
  o.heading_drift_radps = s.heading_drift_radps;
  return o;
}

namespace {
SensorErrors ErrorsOf(const NavigationSolutionSpec& spec) {
  return spec.errors ? *spec.errors : DrawSensorErrors(spec.sensors, spec.seed);
}
}  // namespace

Navigator::Navigator(const NavigationSolutionSpec& spec, double start_north_m, double start_east_m)
    : sensors_(spec.sensors, ErrorsOf(spec), spec.seed, spec.fixes, spec.bottom_depth_m),
      filter_(FilterOptionsFor(spec.sensors, spec.start_position_sigma_m), start_north_m, start_east_m) {
}

Measurements Navigator::Tick(
    double t, double dt_s, const StateVector<double>& x, const Environment& env) {
  const SensorReadings r = sensors_.Read(t, x, env);
  filter_.Predict(dt_s, r.dvl_B, r.roll_rad, r.pitch_rad, r.heading_rad);
  if (r.fix_ne_m) {
    const Eigen::Vector2d truth(x(StateIndex::kNorth), x(StateIndex::kEast));
    const double before = (Eigen::Vector2d(filter_.north_m(), filter_.east_m()) - truth).norm();
    filter_.UpdateFix(*r.fix_ne_m, r.fix_noise_m);
    if (fixes_++ == 0) {
      first_fix_t_s_ = t;
      first_fix_before_m_ = before;
      first_fix_after_m_ = (Eigen::Vector2d(filter_.north_m(), filter_.east_m()) - truth).norm();
    }
  }
  Measurements m;
  m.depth_m = r.depth_m;
  m.depth_rate_mps = r.depth_rate_mps;
  m.roll_rad = r.roll_rad;
  m.pitch_rad = r.pitch_rad;
  // The controller holds the heading the filter believes (bias taken out).
  m.heading_rad = WrapAngle(r.heading_rad - filter_.heading_bias_rad());
  m.p_radps = r.p_radps;
  m.q_radps = r.q_radps;
  m.r_radps = r.r_radps;
  m.sog_mps = filter_.velocity_ne_mps().norm();
  m.stw_mps = r.stw_mps;
  return m;
}

}  // namespace simauv
