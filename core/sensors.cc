// The instruments: the true state in, seeded readings out.
#include "core/sensors.h"

#include <cmath>

#include "core/controller.h"
#include "core/dynamics.h"

namespace simauv {
namespace {

// The noise streams of SeededNormal, one per error source.
enum Stream : std::uint64_t {
  kDepthNoise = 1,
  kDepthRateNoise,
  kRollNoise,
  kPitchNoise,
  kHeadingNoise,
  kHeadingWalk,
  kRateNoise,                  // three: p, q, r
  kDvlNoise = kRateNoise + 3,  // three: body x, y, z
  kStwNoise = kDvlNoise + 3,
  kBeaconNoise,                  // two: north, east
  kGpsNoise = kBeaconNoise + 2,  // two
  kBiasDraw = 1000,              // DrawSensorErrors: one index per error
};

std::uint64_t SplitMix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// In (0, 1): 53 random bits, never 0.
double Uniform(std::uint64_t bits) { return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53; }

bool NonNegativeFinite(double v) { return std::isfinite(v) && v >= 0; }

}  // namespace

bool SensorSpec::IsValid(std::string* why) const {
  auto fail = [&](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  const double sigmas[] = {depth_noise_m, depth_bias_m, depth_rate_noise_mps, attitude_noise_rad,
      attitude_bias_rad, rate_noise_radps, heading_noise_rad, heading_bias_rad, heading_drift_radps,
      heading_random_walk_rad_per_sqrt_s, dvl_max_altitude_m, dvl_scale_error, dvl_misalignment_rad,
      dvl_noise_mps, dvl_water_track_noise_mps, stw_noise_mps, stw_scale_error, beacon_fix_noise_m,
      gps_noise_m, gps_max_depth_m};
  for (double s : sigmas)
    if (!NonNegativeFinite(s)) return fail("sensor error figures must be finite and >= 0");
  if (!(dvl_scale_error < 0.5 && stw_scale_error < 0.5))
    return fail("scale factor errors must be below 0.5");
  if (!(beacon_fix_interval_s > 0 && gps_fix_interval_s > 0))
    return fail("fix intervals must be positive");
  return true;
}

double SeededNormal(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  const std::uint64_t key = SplitMix64(SplitMix64(seed) ^ SplitMix64(stream * 0x632be59bd9b4e019ULL)) ^
                            SplitMix64(index + 0x2545f4914f6cdd1dULL);
  const double u1 = Uniform(SplitMix64(key)), u2 = Uniform(SplitMix64(key ^ 0xda3e39cb94b95bdbULL));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

SensorErrors DrawSensorErrors(const SensorSpec& s, std::uint64_t seed) {
  std::uint64_t k = 0;
  auto draw = [&](double sigma) { return sigma * SeededNormal(seed, kBiasDraw, k++); };
  SensorErrors e;
  e.depth_bias_m = draw(s.depth_bias_m);
  e.roll_bias_rad = draw(s.attitude_bias_rad);
  e.pitch_bias_rad = draw(s.attitude_bias_rad);
  e.heading_bias_rad = draw(s.heading_bias_rad);
  e.heading_drift_radps = draw(s.heading_drift_radps);
  e.dvl_scale_error = draw(s.dvl_scale_error);
  e.dvl_misalignment_rad = draw(s.dvl_misalignment_rad);
  e.stw_scale_error = draw(s.stw_scale_error);
  return e;
}

SensorSuite::SensorSuite(const SensorSpec& spec, const SensorErrors& errors, std::uint64_t seed,
    const FixSources& fixes, double bottom_depth_m)
    : spec_(spec), errors_(errors), seed_(seed), fixes_(fixes), bottom_depth_m_(bottom_depth_m) {
  std::string why;
  if (!spec_.IsValid(&why)) throw std::invalid_argument("sensors: " + why);
}

double SensorSuite::Noise(std::uint64_t stream, double sigma) {
  return sigma > 0 ? sigma * SeededNormal(seed_, stream, tick_) : 0.0;
}

SensorReadings SensorSuite::Read(double t, const StateVector<double>& x, const Environment& env) {
  using I = StateIndex;
  const SensorSpec& s = spec_;
  const double dt = tick_ > 0 ? t - last_t_ : 0.0;
  if (dt > 0 && s.heading_random_walk_rad_per_sqrt_s > 0)
    walk_rad_ +=
        s.heading_random_walk_rad_per_sqrt_s * std::sqrt(dt) * SeededNormal(seed_, kHeadingWalk, tick_);
  heading_error_rad_ = errors_.heading_bias_rad + errors_.heading_drift_radps * t + walk_rad_;

  const Eigen::Matrix3d R = RotationFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
  const Eigen::Vector3d e = EulerFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
  const Eigen::Vector3d v_water_B = x.segment<3>(I::kU);
  const Eigen::Vector3d v_water_N = R * v_water_B;
  const Eigen::Vector3d v_ground_N = v_water_N + env.current_N_mps;

  SensorReadings r;
  r.depth_m = x(I::kDown) + errors_.depth_bias_m + Noise(kDepthNoise, s.depth_noise_m);
  r.roll_rad = e(0) + errors_.roll_bias_rad + Noise(kRollNoise, s.attitude_noise_rad);
  r.pitch_rad = e(1) + errors_.pitch_bias_rad + Noise(kPitchNoise, s.attitude_noise_rad);
  r.heading_rad = WrapAngle(e(2) + heading_error_rad_ + Noise(kHeadingNoise, s.heading_noise_rad));
  r.p_radps = x(I::kP) + Noise(kRateNoise, s.rate_noise_radps);
  r.q_radps = x(I::kQ) + Noise(kRateNoise + 1, s.rate_noise_radps);
  r.r_radps = x(I::kR) + Noise(kRateNoise + 2, s.rate_noise_radps);

  // The DVL: over ground within bottom-lock range of the sea floor, through the water beyond;
  // (1 + scale error) x the velocity turned by the misalignment about the body z axis.
  const double altitude_m = bottom_depth_m_ - x(I::kDown);
  r.bottom_lock = s.dvl_max_altitude_m > 0 && altitude_m >= 0 && altitude_m <= s.dvl_max_altitude_m;
  const Eigen::Vector3d v_true_B =
      r.bottom_lock ? Eigen::Vector3d(R.transpose() * v_ground_N) : v_water_B;
  const double ca = std::cos(errors_.dvl_misalignment_rad), sa = std::sin(errors_.dvl_misalignment_rad);
  const Eigen::Vector3d turned(
      ca * v_true_B(0) - sa * v_true_B(1), sa * v_true_B(0) + ca * v_true_B(1), v_true_B(2));
  const double sigma_v = r.bottom_lock ? s.dvl_noise_mps : s.dvl_water_track_noise_mps;
  r.dvl_B = (1.0 + errors_.dvl_scale_error) * turned;
  for (int i = 0; i < 3; ++i) r.dvl_B(i) += Noise(kDvlNoise + i, sigma_v);
  // Depth rate: the pressure sensor's rate is too noisy to difference; the INS's vertical
  // velocity (its own blend of accelerometers, pressure and DVL).
  r.depth_rate_mps = v_ground_N(2) + Noise(kDepthRateNoise, s.depth_rate_noise_mps);
  r.stw_mps =
      (1.0 + errors_.stw_scale_error) * v_water_N.head<2>().norm() + Noise(kStwNoise, s.stw_noise_mps);

  // Fixes: the beacon's when within its slant range, GPS when the antenna is out of the water.
  const Eigen::Vector2d ne(x(I::kNorth), x(I::kEast));
  if (fixes_.beacon && t >= next_beacon_s_ - 1e-9) {
    const Eigen::Vector3d d =
        Eigen::Vector3d(x(I::kNorth), x(I::kEast), x(I::kDown)) - fixes_.beacon_ned_m;
    if (d.norm() <= fixes_.beacon_range_m) {
      r.fix_ne_m = ne + Eigen::Vector2d(Noise(kBeaconNoise, s.beacon_fix_noise_m),
                            Noise(kBeaconNoise + 1, s.beacon_fix_noise_m));
      r.fix_noise_m = s.beacon_fix_noise_m;
      next_beacon_s_ = t + s.beacon_fix_interval_s;
    }
  }
  if (!r.fix_ne_m && fixes_.gps && x(I::kDown) <= s.gps_max_depth_m && t >= next_gps_s_ - 1e-9) {
    r.fix_ne_m =
        ne + Eigen::Vector2d(Noise(kGpsNoise, s.gps_noise_m), Noise(kGpsNoise + 1, s.gps_noise_m));
    r.fix_noise_m = s.gps_noise_m;
    next_gps_s_ = t + s.gps_fix_interval_s;
  }
  last_t_ = t;
  ++tick_;
  return r;
}

}  // namespace simauv
